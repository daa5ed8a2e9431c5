# iCub v2.7 balancing on both soles (chapter 6, Test 1, §6.4.2): FloatingTsid with its QP, both
# soles 6D supports on the corners of iCub's collision boxes, the COM's xy swung 2 cm to either side
# and back by control.script (Test 1's side swing at half the thesis's 4 cm, as sim::balance_swing:
# icub-balance-mujoco's side_swing_2cm; 4 cm falls with the base from the left sole). The base comes from the joints with the left sole held where
# sim::standing_posture puts it (leg odometry; no IMU yet). The same schema as humanoid23's
# configs: only the robot's own names and sizes differ (tests/unit/runtime/controller_loop_test.cpp).
robot:
  urdf: ../../../model/robots/icub/iCubGazeboV2_7.urdf
  floating_base: true
rt:
  rate_hz: 1000
  priority: 80
  lock_memory: true
  mode: sync
  sync_timeout_ms: 400
buses:
  - interface: can0
    boards:
      - {address: 1, type: motor}   # 11 motor boards, 3 joints each in the model's order (32 joints)
      - {address: 2, type: motor}
      - {address: 3, type: motor}
      - {address: 4, type: motor}
      - {address: 5, type: motor}
      - {address: 6, type: motor}
      - {address: 7, type: motor}
      - {address: 8, type: motor}
      - {address: 9, type: motor}
      - {address: 10, type: motor}
      - {address: 11, type: motor}
control:
  posture: {kp: 10, kd: 5}
  tasks:
    - {name: com_xy, type: com, axes: [x, y], priority: 2, kp: 10, kd: 5}
  floating:
    anchor_position: [0, -0.0701, 0]  # where standing_posture puts l_sole (iCub's left is -y); the anchor: the first support
    anchor_yaw: 3.141592653589793   # the soles face the root link's -x: the world in the root link's axes, as the simulator's
    inequalities: true
    contacts:
      - name: l_sole
        frame: l_sole
        axes: [x, y, z, rx, ry, rz]
        mode: support
        corners: [[0.10, 0.031, 0], [0.10, -0.031, 0], [-0.05, 0.031, 0], [-0.05, -0.031, 0]]   # l_foot's collision box (the stance file's)
        mu: 0.8
      - name: r_sole
        frame: r_sole
        axes: [x, y, z, rx, ry, rz]
        mode: support
        corners: [[0.10, 0.031, 0], [0.10, -0.031, 0], [-0.05, 0.031, 0], [-0.05, -0.031, 0]]
        mu: 0.8
  script:
    - {at_s: 0.5, task: com_xy, offset: [0, 0.02], filter_s: 1.5}
    - {at_s: 3.5, task: com_xy, offset: [0, -0.02], filter_s: 1.5}
    - {at_s: 6.5, task: com_xy, offset: [0, 0], filter_s: 1.5}
safety:
  motor_watchdog_ms: 500   # the motor boards zero their torques when commands stop this long
  stale_board_ms: 1000
  safe_mode: stand   # the floating controller on, its references frozen
  torque_limit: 100
  torque_rate_limit: 20000
dds:
  domain: 0
  rate_hz: 50
