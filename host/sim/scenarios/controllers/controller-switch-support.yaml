# Scenario switch-support (chapter 6, Test 4, §6.4.5) on MuJoCo's floating robot standing on the
# ground (skinwbc-motor-sim --plant mujoco --scene stand): FloatingTsid with its inequalities
# (unilateral sole corners, friction, torque limits: the equality split tips the robot over when a
# foot unloads, docs/results.md). The COM moves over the left foot; at 4 s the right foot is
# released (its force to zero in 2 s), at 6 s engaged again (back to a support's share in 2 s);
# at 9 s the COM returns. The base comes from the joints, the left sole held at the world origin's
# left (leg odometry).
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
    inequalities: true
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
  script:
    - {at_s: 0.5, task: com_xy, offset: [0, 0.06], filter_s: 1.5}   # over the left sole (1 cm inside its centre line)
    - {at_s: 4.0, contact: r_sole, release_s: 2.0}
    - {at_s: 6.0, contact: r_sole, engage_s: 2.0}
    - {at_s: 9.0, task: com_xy, offset: [0, 0], filter_s: 1.5}
safety:
  motor_watchdog_ms: 500   # the motor boards zero their torques when commands stop this long (longer than a cycle may wait)
  stale_board_ms: 1000
  safe_mode: stand
  torque_limit: 100
  torque_rate_limit: 20000
dds:
  domain: 0
  rate_hz: 50
