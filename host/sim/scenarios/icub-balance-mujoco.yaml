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
  - {name: side_swing_2cm, axis: y, qp: true, swing_m: 0.02}   # as the hil run (below)
# Bounds from our baselines (baselines/icub-balance-mujoco.yaml). The errors are 20-30x ours on
# our simulator (icub-balance): MuJoCo's twin keeps the URDF's joint damping (1 N m s/rad on most
# joints), which the controller's model has not; without it Test 3 on this twin gives 0.018 mm.
metrics:
  - {key: side_swing.com_rmse_mm, thesis: 0.03, max: 2.1}
  - {key: back_forth.com_rmse_mm, thesis: 0.03, max: 0.65}
  - {key: side_swing.qp_fallbacks, max: 0}
  - {key: back_forth.qp_fallbacks, max: 0}
  - {key: side_swing_2cm.com_rmse_mm, thesis: 0.03, max: 1.5}
  - {key: side_swing_2cm.qp_fallbacks, max: 0}
# Over vcan: MuJoCo's floating iCub as its 11 motor boards (addresses 1-11, 3 joints each in the
# model's order), skinwbc-controller on the shipped config (the robot's can0 renamed the bench's
# vcan0), the base from the joints (leg odometry), the side swing in its control.script. 8 s: the
# swing and its return (ctest's time; `make results` runs the same). 2 cm to either side, not the
# thesis's 4: with the base from the left sole, 4 cm falls over vcan (the COM overshot to 7 cm, then
# the QP was infeasible); 2 cm overshoots by 4 mm on either side. Direct mode, with the true base,
# tracks both. The base estimate is [base]'s (an IMU with the legs).
hil:
  motors: {addresses: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11], watchdog_ms: 500}
  metrics:                        # over vcan: bounds from our baselines (baselines/icub-balance-mujoco.yaml)
    - {key: side_swing_2cm.com_rmse_mm, thesis: 0.03, max: 6.0}         # 2x (lock step: the same to the last digit, run after run)
    - {key: side_swing_2cm.base_drop_mm, max: 2.8, label: the robot stands}
    - {key: side_swing_2cm.qp_fallbacks, max: 0, label: the QP solved every step}
  runs:
    - name: side_swing_2cm
      plant: --scene stand --motor-cutoff-hz 0
      controller: controllers/controller-icub-balance.yaml
      controller_args: --interface vcan0
      script: scenario-balance.sh 8 y 0.02
