# make demo's controller: scenario wall-push (chapter 6, Test 3) as host/sim/scenarios/controllers/controller-wall-push.yaml,
# with the motor boards on their own bus (vcan1), as iCub has one bus per body part; the skin
# boards that make demo flashes stay on vcan0. make demo runs it with --mode follow: the simulator is
# the SYNC master.
robot:
  urdf: ../../host/model/robots/humanoid23.urdf
  floating_base: true
rt:
  rate_hz: 1000
  priority: 80
  lock_memory: true
  mode: sync
  sync_timeout_ms: 400
buses:
  - interface: vcan1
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
    anchor_position: [0, 0.07, 0]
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
    - {at_s: 0.5, contact: r_hand, force: [-20], filter_s: 1.0}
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
  rate_hz: 20
