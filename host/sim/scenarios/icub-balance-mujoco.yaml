# icub-balance-mujoco (§6.4.2, Test 1) on the real iCub v2.7 in MuJoCo: its floating twin on the
# ground, a box under each sole (the corners of iCub's stance file). `skinwbc-scenario icub-balance-mujoco`.
name: icub-balance-mujoco
section: "§6.4.2, Test 1"
thesis: "COM RMSE about 0.03 mm"
summary: >
  icub-balance's test with MuJoCo as the plant: FloatingTsid at 1 kHz on MuJoCo's floating iCub
  twin (icub/iCubGazeboV2_7_floating.xml, its URDF's joint damping kept), standing as its stance
  file says; tasks COM xy, posture. The COM swings 4 cm side to side, then 3 cm back and forth.
experiment: balance
plant: mujoco
robot: icub/iCubGazeboV2_7.urdf
floating: true
results: icub-balance-mujoco      # build/results/icub-balance-mujoco.json
duration_s: 0
options: {com_kp: 10, com_kd: 5, posture_kp: 10, posture_kd: 5}
runs:
  - {name: side_swing, axis: y, qp: true}
  - {name: back_forth, axis: x, qp: true}
# Bounds from our baselines (baselines/icub-balance-mujoco.yaml). The errors are 20-30x ours on
# our simulator (icub-balance): MuJoCo's twin keeps the URDF's joint damping (1 N m s/rad on most
# joints), which the controller's model has not; without it Test 3 on this twin gives 0.018 mm.
metrics:
  - {key: side_swing.com_rmse_mm, thesis: 0.03, max: 2.1}
  - {key: back_forth.com_rmse_mm, thesis: 0.03, max: 0.65}
  - {key: side_swing.qp_fallbacks, max: 0}
  - {key: back_forth.qp_fallbacks, max: 0}
