# balance (§6.4.2, Test 1): static balance while the COM swings, on the floating humanoid.
name: balance
section: "§6.4.2, Test 1"
thesis: "COM RMSE about 0.03 mm"
summary: >
  FloatingTsid at 1 kHz on our simulator (spring-damper sole corners, 10 kHz); tasks COM xy, posture.
  The COM swings 4 cm side to side, then 3 cm back and forth (feet side by side).
experiment: balance
plant: ours
robot: humanoid23.urdf
floating: true
duration_s: 0                     # the test's own length
options: {com_kp: 10, com_kd: 5, posture_kp: 10, posture_kd: 5}
runs:
  - {name: side_swing, axis: y}
  - {name: back_forth, axis: x}
metrics:
  - {key: side_swing.com_rmse_mm, thesis: 0.03, max: 0.06}
  - {key: back_forth.com_rmse_mm, thesis: 0.03, max: 0.06}
