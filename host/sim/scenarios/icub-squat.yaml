# icub-squat (§6.4.3, Test 2) on the real iCub v2.7: the COM goes down 12 cm and up in a 6 s sinusoid.
name: icub-squat
section: "§6.4.3, Test 2"
thesis: "COM xy RMSE 0.03 mm, COM z 0.34 mm"
summary: >
  squat.yaml's test on iCub v2.7's URDF (floating, 38 DoFs) on our simulator, standing as its
  stance file says, with the QP; tasks COM xy, COM z, posture. z_d = z0 - 0.06 (1 - cos(2 pi t / 6)).
experiment: squat
plant: ours
robot: icub/iCubGazeboV2_7.urdf
floating: true
results: icub-squat               # build/results/icub-squat.json
runs:
  - {name: squat, qp: true}
metrics:                          # bounds from our baselines (baselines/icub-squat.yaml)
  - {key: squat.com_xy_rmse_mm, thesis: 0.03, max: 0.066}
  - {key: squat.com_z_rmse_mm, thesis: 0.34, max: 0.264}
  - {key: squat.qp_fallbacks, max: 0}
