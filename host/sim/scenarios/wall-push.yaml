# wall-push (§6.4.4, chapter 6's Test 3): the floating humanoid's right hand pushes 20 N on a wall by
# partial force control while the COM shifts 3 cm towards it and back. Direct:
# `skinwbc-scenario wall-push`; over vcan: `skinwbc-scenario wall-push --mode hil` (`make demo` runs it too).
name: wall-push
section: "§6.4.4, Test 3"
thesis: "force RMSE 0.01 N, COM 0.6 mm"
summary: >
  FloatingTsid at 1 kHz on MuJoCo's floating twin, standing on the ground, a frictionless wall at
  its right hand. Tasks, top first: the hand's force along y, the COM's xy, the posture.
experiment: wall-push
plant: mujoco
robot: humanoid23.urdf
floating: true
results: wall-push-mujoco         # build/results/wall-push-mujoco.json
duration_s: 9
references: {push_N: 20}          # the force through a 1 s minimum-jerk filter; the COM 3 cm over 1.5 s
runs:
  - {name: equality, qp: false}
  - {name: qp, qp: true}          # with the inequalities (friction cones, torque limits): none active here
metrics:
  - {key: qp.qp_fallbacks, max: 0, label: the QP solved every step}
  - {key: equality.force_rmse_N, thesis: 0.01, max: 0.02}
  - {key: equality.com_rmse_mm, thesis: 0.6, max: 0.0816}
  - {key: qp.force_rmse_N, thesis: 0.01, max: 0.02}
  - {key: qp.com_rmse_mm, thesis: 0.6, max: 0.0816}
# Over vcan: MuJoCo's floating robot as the 8 motor boards, skinwbc-controller with the base from
# the joints (leg odometry), the script in control.script (host/sim/scenarios/controllers/controller-wall-push.yaml).
hil:
  metrics:                        # over vcan: bounds from our baselines (baselines/wall-push.yaml)
    - {key: nominal.force_rmse_N, thesis: 0.01, max: 0.094}
    - {key: nominal.com_rmse_mm, thesis: 0.6, max: 7.4}
    - {key: nominal.final_force_error_N, max: 0.065, label: 20 N asked}
    - {key: nominal.base_drop_mm, max: 4.1, label: the robot stands}
    - {key: lossy.force_rmse_N, max: 0.094}
    - {key: lossy.com_rmse_mm, max: 7}
    - {key: lossy.final_force_error_N, max: 0.054}          # one instant: 0.009-0.035 N in six runs
    - {key: lossy.base_drop_mm, max: 4.5}                 # 1.509 mm in six runs (with a 20 ms SYNC timeout: 3.04 and 5.59 mm in CI runs)
    - {key: lossy.frames_dropped, min: 730, label: frames were lost}
    - {key: sim-master.force_rmse_N, max: 0.099}
    - {key: sim-master.com_rmse_mm, max: 7.3}
    # sim-master's final force error (one instant: 0.0076 N in each of 4 runs, but 0.002-0.039 N over 5
    # lossy runs, where the loss perturbs the run) is not asserted; its force RMSE is.
    - {key: sim-master.base_drop_mm, max: 3.8}
  runs:
    - name: nominal
      plant: --scene wall-push --motor-cutoff-hz 0
      controller: controllers/controller-wall-push.yaml
      script: scenario-wall-push.sh 9
    - name: lossy                  # fault: the motor boards lose 5 % of the frames they receive
      plant: --scene wall-push --motor-cutoff-hz 0 --drop 0.05
      controller: controllers/controller-wall-push.yaml
      controller_args: --sync-timeout-ms 60  # a lost SYNC costs this; the machine's slow answers must not (20 ms: 32 % of cycles timed out in a CI run)
      script: scenario-wall-push.sh 5   # the push and the COM's shift: the fault runs are short (ctest's time)
    - name: sim-master             # the simulator as the lock step's clock
      plant: --scene wall-push --motor-cutoff-hz 0 --sync-master
      controller: controllers/controller-wall-push.yaml
      controller_args: --mode follow
      script: scenario-wall-push.sh 5   # the push and the COM's shift: the fault runs are short (ctest's time)
