# switch-support-mujoco (§6.4.5, Test 4) on MuJoCo's ground, and over vcan with skinwbc-controller:
# the COM over the left foot, the right foot released at 4 s (its force to zero in 2 s) and engaged
# again at 6 s. switch-support.yaml is the same test on our own simulator.
name: switch-support-mujoco
section: "§6.4.5, Test 4"
thesis: "force RMSE 0.01 N, COM 3 mm, no discontinuity"
summary: >
  FloatingTsid with its inequalities on MuJoCo's floating twin standing on the ground (scene stand).
  Tasks: the right sole's wrench while it is force-controlled, COM xy, posture.
experiment: switch-support
plant: mujoco
robot: humanoid23.urdf
floating: true
results: switch-support-mujoco
duration_s: 12
runs:
  - {name: switch, qp: true}
# MuJoCo's soft contact does not give the sole the force FloatingTsid asks as our spring-dampers do:
# 2.1 N RMSE over the 100 N ramps, against the thesis's 0.01 N (docs/results.md). That bound is
# MuJoCo's; every bound is within 3x of our baseline (baselines/switch-support-mujoco.yaml).
metrics:
  - {key: switch.qp_fallbacks, max: 0, label: the QP solved every step}
  - {key: switch.com_rmse_mm, thesis: 3, max: 0.0865}
  - {key: switch.force_rmse_N, thesis: 0.01, max: 4, label: "MuJoCo's soft contact"}
  - {key: switch.max_torque_jump_Nm, max: 0.108, label: no discontinuity at the switches}
  - {key: switch.released_from_N, max: -50, label: a support's share before the release}
  - {key: switch.engaged_to_N, max: -50, label: and after the engage}
hil:
  metrics:                        # over vcan: bounds from our baselines (baselines/switch-support-mujoco.yaml)
    - {key: nominal.com_rmse_mm, thesis: 3, max: 8.5}
    - {key: nominal.force_at_release_N, min: 33, label: a support's share before the release}
    - {key: nominal.force_released_N, max: 5.6, label: "released, it carries almost nothing"}
    - {key: nominal.force_engaged_N, min: 33, label: engaged again}
    - {key: nominal.base_drop_mm, max: 16, label: the robot stands}
    - {key: nominal.qp_fallbacks, max: 0, label: the QP solved every step}
  runs:
    - name: nominal
      plant: --scene stand --motor-cutoff-hz 0
      controller: controllers/controller-switch-support.yaml
      script: scenario-switch-support.sh 12
      timeout_s: 450
