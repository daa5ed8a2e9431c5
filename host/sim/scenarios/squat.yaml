# squat (§6.4.3, Test 2): the COM goes down 12 cm and up in a 6 s sinusoid.
name: squat
section: "§6.4.3, Test 2"
thesis: "COM xy RMSE 0.03 mm, COM z 0.34 mm"
summary: >
  FloatingTsid on our simulator; tasks COM xy, COM z, posture. z_d = z0 - 0.06 (1 - cos(2 pi t / 6)).
experiment: squat
plant: ours
robot: humanoid23.urdf
floating: true
runs:
  - {name: squat}
metrics:
  - {key: squat.com_xy_rmse_mm, thesis: 0.03, max: 0.06}
  - {key: squat.com_z_rmse_mm, thesis: 0.34, max: 0.349}
