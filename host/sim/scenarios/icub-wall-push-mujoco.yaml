# icub-wall-push-mujoco (§6.4.4, Test 3) on the real iCub v2.7 in MuJoCo: its floating twin
# (icub/iCubGazeboV2_7_floating.xml) on the ground, a box under each sole (the corners of iCub's
# stance file), the left hand at a frictionless wall. `skinwbc-scenario icub-wall-push-mujoco`.
name: icub-wall-push-mujoco
section: "§6.4.4, Test 3"
thesis: "force RMSE 0.01 N, COM 0.6 mm"
summary: >
  FloatingTsid at 1 kHz on MuJoCo's floating iCub twin, standing as its stance file says, the
  left arm out to a frictionless wall (iCub's left is -y in its base's axes). Tasks, top first:
  the hand's force along y (20 N through a 1 s minimum-jerk filter), the COM's xy (3 cm towards
  the wall and back), the posture.
experiment: wall-push
plant: mujoco
robot: icub/iCubGazeboV2_7.urdf
floating: true
results: icub-wall-push-mujoco    # build/results/icub-wall-push-mujoco.json
duration_s: 9
references: {push_N: 20}
runs:
  - {name: equality, qp: false}
  - {name: qp, qp: true}
# Bounds from our baselines (baselines/icub-wall-push-mujoco.yaml). The errors are 20-40x the
# humanoid's on MuJoCo (wall-push): iCub's twin keeps the URDF's joint damping (1 N m s/rad on most
# joints), which the controller's model has not. With it stripped from the twin the same runs
# gave 0.0048 / 0.0013 N and 0.018 mm. Unlike on our simulator, the equality law stands here
# (MuJoCo's soft soles).
metrics:
  - {key: qp.qp_fallbacks, max: 0, label: the QP solved every step}
  - {key: equality.force_rmse_N, thesis: 0.01, max: 0.3}
  - {key: equality.com_rmse_mm, thesis: 0.6, max: 1.6}
  - {key: qp.force_rmse_N, thesis: 0.01, max: 0.3}
  - {key: qp.com_rmse_mm, thesis: 0.6, max: 1.6}
# Over vcan: MuJoCo's floating iCub as its 11 motor boards (addresses 1-11, 3 joints each in the
# model's order), skinwbc-controller on the shipped config (the robot's can0 renamed the bench's
# vcan0), the base from the joints (leg odometry), the script in its control.script. 5 s: the push
# and the COM's shift towards the wall (ctest's time; `make results` runs the same).
hil:
  motors: {addresses: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11], watchdog_ms: 500}
  metrics:                        # over vcan: bounds from our baselines (baselines/icub-wall-push-mujoco.yaml)
    - {key: nominal.force_rmse_N, thesis: 0.01, max: 0.53}         # 2x (lock step: the same to the last digit, run after run)
    - {key: nominal.com_rmse_mm, thesis: 0.6, max: 11.7}
    - {key: nominal.final_force_error_N, max: 0.3, label: 20 N asked}
    - {key: nominal.base_drop_mm, max: 3.38, label: the robot stands}
  runs:
    - name: nominal
      plant: --scene wall-push --motor-cutoff-hz 0
      controller: controllers/controller-icub-wall-push.yaml
      controller_args: --interface vcan0
      script: scenario-wall-push.sh 5
