# icub-wall-push (§6.4.4, Test 3) on the real iCub v2.7: a hand pushes a wall while the COM moves.
name: icub-wall-push
section: "§6.4.4, Test 3"
thesis: "force RMSE 0.01 N, COM 0.6 mm"
summary: >
  Test 3 on iCub v2.7's URDF (floating, 38 DoFs) on our simulator (spring-damper sole corners,
  10 kHz), standing as its stance file says, the left arm out (iCub's left is -y in its base's axes,
  where Test 3's wall is). Tasks, top first: the hand's force along y (20 N through a 1 s
  minimum-jerk filter), the COM's xy (3 cm towards the wall and back), the posture.
experiment: wall-push
plant: ours
robot: icub/iCubGazeboV2_7.urdf
floating: true
results: icub-wall-push           # build/results/icub-wall-push.json
references: {push_N: 20}
runs:                             # with the QP: the equality law's split asks a sole to pull, and iCub falls (as in icub-balance)
  - {name: qp, qp: true}
metrics:                          # bounds from our baselines (baselines/icub-wall-push.yaml)
  - {key: qp.qp_fallbacks, max: 0, label: the QP solved every step}
  - {key: qp.force_rmse_N, thesis: 0.01, max: 0.0064}
  - {key: qp.com_rmse_mm, thesis: 0.6, max: 0.041}
