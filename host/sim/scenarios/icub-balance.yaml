# icub-balance (§6.4.2, Test 1) on the real iCub v2.7: static balance while the COM swings.
name: icub-balance
section: "§6.4.2, Test 1"
thesis: "COM RMSE about 0.03 mm"
summary: >
  balance.yaml's test on iCub v2.7's URDF (floating, 38 DoFs): FloatingTsid at 1 kHz on our
  simulator (spring-damper sole corners, 10 kHz); tasks COM xy, posture. The stance (posture, soles
  and their corners) is iCub's stance file beside its URDF (icub/iCubGazeboV2_7.stance.yaml). The
  COM swings 4 cm side to side, then 3 cm back and forth. With the QP (unilateral soles, friction
  cones): without it, the equality law's split asks the unloading sole to pull once the COM is
  3.9 cm towards the other (iCub's soles are 14 cm apart), and the robot tips over at 2.5 s.
experiment: balance
plant: ours
robot: icub/iCubGazeboV2_7.urdf
floating: true
results: icub-balance             # build/results/icub-balance.json
duration_s: 0
options: {com_kp: 10, com_kd: 5, posture_kp: 10, posture_kd: 5}
runs:
  - {name: side_swing, axis: y, qp: true}
  - {name: back_forth, axis: x, qp: true}
metrics:                          # bounds from our baselines (baselines/icub-balance.yaml)
  - {key: side_swing.com_rmse_mm, thesis: 0.03, max: 0.06}
  - {key: back_forth.com_rmse_mm, thesis: 0.03, max: 0.045}
  - {key: side_swing.qp_fallbacks, max: 0}
  - {key: back_forth.qp_fallbacks, max: 0}
