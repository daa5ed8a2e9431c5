# switch-support (§6.4.5, Test 4): the COM moves over the left foot, the right foot is released
# (its wrench to zero in 2 s), then engaged again and becomes a support.
name: switch-support
section: "§6.4.5, Test 4"
thesis: "force RMSE 0.01 N, COM 3 mm, no discontinuity"
summary: >
  FloatingTsid with its inequalities (unilateral sole corners, friction, torque limits) on our
  simulator; tasks the right foot's wrench, COM xy, posture.
experiment: switch-support
plant: ours
robot: humanoid23.urdf
floating: true
runs:
  - {name: switch, qp: true}      # the equality split pulls on the unloading foot and tips the robot (docs/results.md)
metrics:
  - {key: switch.qp_fallbacks, max: 0, label: the QP solved every step}
  - {key: switch.force_rmse_N, thesis: 0.01, max: 0.02}
  - {key: switch.com_rmse_mm, thesis: 3, max: 0.101}
  - {key: switch.max_torque_jump_Nm, max: 0.596, label: no discontinuity at the switches}
