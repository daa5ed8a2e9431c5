# table-5-3 (§5.4.1, Test 1): multi-task position/force control with three solvers on the same tasks.
name: table-5-3
section: "§5.4.1, Table 5.3"
thesis: "TSID 0.46 N 0.3 mm 0.7 mm 10.4 deg 298 us; WBCF 0.46 0.1 0.9 10.4 681 us; UF 0.46 139.7 145.2 6.2 316 us"
summary: >
  The 23-DoF humanoid with its base fixed, on our simulator (0.1 ms steps). Tasks, top first: F (the
  right hand's 3-DoF force on a wall, 10 N), T2 (the left hand on a 5 cm circle), T1 (the neck base
  along x, 3 cm at 0.25 Hz), P (posture). K_p = 10, K_d = 5, min-jerk references.
experiment: table-5-3
plant: ours
robot: humanoid23.urdf
duration_s: 10
runs:
  - {name: tsid, solver: tsid}
  - {name: uf, solver: uf}
  - {name: wbcf, solver: wbcf}
# Bounds within 3x of our baselines (baselines/table-5-3.yaml; the thesis's figures printed beside
# them), and its findings: TSID and WBCF track T2 and T1 far better than UF, which leaves the
# posture more room (docs/results.md).
metrics:
  - {key: tsid.err_F_N, thesis: 0.46, max: 0.00334}
  - {key: tsid.err_T2_mm, thesis: 0.3, max: 0.152}
  - {key: tsid.err_T1_mm, thesis: 0.7, max: 0.12}
  - {key: tsid.err_P_deg, thesis: 10.4, max: 20.8}
  - {key: wbcf.err_F_N, thesis: 0.46, max: 0.0037}
  - {key: wbcf.err_T2_mm, thesis: 0.1, max: 0.158}
  - {key: wbcf.err_T1_mm, thesis: 0.9, max: 0.147}
  - {key: wbcf.err_P_deg, thesis: 10.4, max: 20.8}
  - {key: uf.err_F_N, thesis: 0.46, max: 0.00287}
  - {key: uf.err_T2_mm, thesis: 139.7, max: 1.32}
  - {key: uf.err_T1_mm, thesis: 145.2, max: 63.6}
  - {key: tsid.err_T2_mm, below: uf.err_T2_mm, label: TSID beats UF}
  - {key: tsid.err_T1_mm, below: uf.err_T1_mm, label: TSID beats UF}
  - {key: uf.err_P_deg, thesis: 6.2, below: tsid.err_P_deg, label: UF leaves the posture more room}
