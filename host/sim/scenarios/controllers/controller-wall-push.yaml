# Scenario wall-push (chapter 6, Test 3, §6.4.4) over vcan: MuJoCo's floating robot standing on the
# ground (skinwbc-motor-sim --plant mujoco --scene wall-push) as the 8 motor boards. FloatingTsid:
# both soles support, the right hand pushes 20 N on the wall at its right by partial force control
# (6.29), the COM shifts 3 cm towards the wall and back. The base comes from the joints with the
# left sole held at the world origin (leg odometry). The script is WallPushReference's
# (host/sim/floating_scenarios.hpp); tests/hil/scenario-wall-push.sh scores the run.
robot:
  urdf: ../../../model/robots/humanoid23.urdf
  floating_base: true
rt:
  rate_hz: 1000
  priority: 80
  lock_memory: true
  mode: sync
  sync_timeout_ms: 400  # MuJoCo in UML: tens of ms a step at worst
buses:
  - interface: vcan0
    boards:
      - {address: 6, type: motor}
      - {address: 7, type: motor}
      - {address: 8, type: motor}
      - {address: 9, type: motor}
      - {address: 10, type: motor}
      - {address: 11, type: motor}
      - {address: 12, type: motor}
      - {address: 13, type: motor}
control:
  posture: {kp: 10, kd: 5}
  tasks:
    - {name: com_xy, type: com, axes: [x, y], priority: 2, kp: 10, kd: 5}
  floating:
    anchor: l_sole
    anchor_position: [0, 0.07, 0]  # where standing_posture puts it (the world origin between the feet)
    contacts:
      - name: l_sole
        frame: l_sole
        axes: [x, y, z, rx, ry, rz]
        mode: support
        corners: [[0.1, 0.05, 0], [0.1, -0.05, 0], [-0.1, 0.05, 0], [-0.1, -0.05, 0]]
        mu: 0.8
      - name: r_sole
        frame: r_sole
        axes: [x, y, z, rx, ry, rz]
        mode: support
        corners: [[0.1, 0.05, 0], [0.1, -0.05, 0], [-0.1, 0.05, 0], [-0.1, -0.05, 0]]
        mu: 0.8
      - {name: r_hand, frame: r_hand, axes: [y], mode: force}
  script:
    - {at_s: 0.5, contact: r_hand, force: [-20], filter_s: 1.0}   # the robot on the wall: -y
    - {at_s: 3.0, task: com_xy, offset: [0, -0.03], filter_s: 1.5}
    - {at_s: 6.0, task: com_xy, offset: [0, 0], filter_s: 1.5}
safety:
  motor_watchdog_ms: 500   # the motor boards zero their torques when commands stop this long (longer than a cycle may wait)
  stale_board_ms: 1000
  safe_mode: stand   # the floating controller on, its references frozen (gravity_damping lets a humanoid fall)
  torque_limit: 100
  torque_rate_limit: 20000
dds:
  domain: 0
  rate_hz: 50
