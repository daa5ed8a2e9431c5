# forearm-force (§4.3.2): the forearm pushes on an object about 9 cm from the end-effector, with the
# skin locating the contact and with the end-effector assumed. Direct: `skinwbc-scenario forearm-force`;
# over vcan: `skinwbc-scenario forearm-force --mode hil --run skin` (docs/scenarios.md).
name: forearm-force
section: "§4.3.2"
thesis: "feedforward 1.7 N with skin, 4 N without; parallel 1.1 N / 1.5 cm with skin, 1.4 N / 2.3 cm without"
summary: >
  The humanoid (base fixed) in MuJoCo; the right shoulder pitch and roll and the elbow push on a
  rope (feedforward, (4.4)), a rigid bar or a tripod's irregular head (parallel, (4.10); Fig. 4.7)
  touching the forearm's skin 10 cm from the elbow; the other joints hold the posture. 40 Hz motors, the skin's taxels from MuJoCo's contacts.
experiment: forearm-force
plant: mujoco
robot: humanoid23.urdf
results: forearm-force            # build/results/forearm-force.json (.csv, -*.svg)
duration_s: 0                     # 0: 6 s feedforward, 16 s (two cycles) parallel
references:
  feedforward_force_N: 5          # |f_d| along the forearm's -x (§4.3.2.1)
  parallel_force_N: 3             # f_N (§4.3.2.2)
  amplitude_m: 0.05               # the end-effector 5 cm back (-x) and forth
  period_s: 8
options: {k_f: 0.5, k_i: 0.02, motor_cutoff_hz: 40}
runs:
  - {name: feedforward_skin, law: feedforward, skin: true, scene: forearm-rope}
  - {name: feedforward_no_skin, law: feedforward, skin: false, scene: forearm-rope}
  - {name: skin, law: parallel, skin: true, scene: forearm-bar}
  - {name: no_skin, law: parallel, skin: false, scene: forearm-bar}
  - {name: skin_tripod, law: parallel, skin: true, scene: forearm-tripod}
  - {name: no_skin_tripod, law: parallel, skin: false, scene: forearm-tripod}
# Bounds within 3x of our baselines (baselines/forearm-force.yaml; the thesis's figures printed
# beside them), and the skin's value: lower errors with it than without.
metrics:
  - {key: feedforward_skin.force_error_N, thesis: 1.7, max: 0.0909}
  - {key: feedforward_no_skin.force_error_N, thesis: 4, max: 8}
  - {key: skin.force_error_N, thesis: 1.1, max: 2.2}
  - {key: skin.position_error_cm, thesis: 1.5, max: 1.93}
  - {key: no_skin.force_error_N, thesis: 1.4, max: 2.8}
  - {key: no_skin.position_error_cm, thesis: 2.3, max: 2.51}
  - {key: skin_tripod.force_error_N, thesis: 1.1, max: 2.2}
  - {key: skin_tripod.position_error_cm, thesis: 1.5, max: 2.11}
  - {key: no_skin_tripod.force_error_N, thesis: 1.4, max: 2.8}
  - {key: no_skin_tripod.position_error_cm, thesis: 2.3, max: 2.82}
  - {key: feedforward_skin.force_error_N, below: feedforward_no_skin.force_error_N, label: the skin's value}
  - {key: skin.force_error_N, below: no_skin.force_error_N, label: the skin's value}
  - {key: skin.position_error_cm, below: no_skin.position_error_cm, label: the skin's value}
  - {key: skin_tripod.force_error_N, below: no_skin_tripod.force_error_N, label: the skin's value}
  - {key: skin_tripod.position_error_cm, below: no_skin_tripod.position_error_cm, label: the skin's value}
  - {key: skin_tripod.localisation_error_mm, max: 15, label: the skin finds the contact}
  - {key: feedforward_skin.localisation_error_mm, max: 3.08, label: the skin finds the contact}
# Over vcan: MuJoCo's robot as the 8 motor boards (skinwbc-motor-sim --plant mujoco), its skin and
# F/T physics through the posix boards' own firmware, skinwbc-controller in lock step. The script
# scores the run from the simulator's truth and runs direct mode over the same time.
hil:
  metrics:                        # over vcan: bounds from our baselines (baselines/forearm-force.yaml)
    # (feedforward runs have no position task: their position error is not asserted)
    - {key: skin.force_error_N, thesis: 1.7, max: 0.18}
    - {key: no_skin.force_error_N, thesis: 4, max: 8}
    - {key: skin_reset.force_error_N, max: 0.48, label: the skin board reset mid-run}
    - {key: parallel.force_error_N, thesis: 1.1, max: 4}
    - {key: parallel.position_error_cm, thesis: 1.5, max: 4}
  runs:
    - name: skin
      plant: --scene forearm-rope
      boards: [{kind: ft, address: 5, serial: 200}, {kind: skin, address: 2, serial: 100, triangles: 0x007F}]
      controller: controllers/controller-forearm-force.yaml
      script: scenario-forearm-force.sh skin 3 feedforward
      timeout_s: 300
    - name: no_skin
      plant: --scene forearm-rope
      boards: [{kind: ft, address: 5, serial: 200}, {kind: skin, address: 2, serial: 100, triangles: 0x007F}]
      controller: controllers/controller-forearm-force-no-skin.yaml
      script: scenario-forearm-force.sh no_skin 3 feedforward
      timeout_s: 300
    - name: skin_reset             # fault: the skin board killed 1 s into the law and started again
      plant: --scene forearm-rope
      boards: [{kind: ft, address: 5, serial: 200}, {kind: skin, address: 2, serial: 100, triangles: 0x007F}]
      controller: controllers/controller-forearm-force.yaml
      script: scenario-forearm-force.sh skin 3 feedforward skin-reset
      timeout_s: 300
    - name: parallel               # (4.10) with the skin on the bar, f_d along the contact normal
      plant: --scene forearm-bar
      boards: [{kind: ft, address: 5, serial: 200}, {kind: skin, address: 2, serial: 100, triangles: 0x007F}]
      controller: controllers/controller-forearm-force-parallel.yaml
      script: scenario-forearm-force.sh skin 6 parallel-normal   # 6 s of the 8 s cycle (ctest's time; direct mode runs 16 s)
      timeout_s: 400
