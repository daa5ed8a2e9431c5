# make demo's controller: as controller-bench.yaml at 100 Hz (UML is slow), with the motor boards on
# their own bus (vcan1), as iCub has one bus per body part; the skin and F/T boards stay on vcan0.
robot:
  urdf: ../../host/model/robots/humanoid23.urdf
rt:
  rate_hz: 100
  priority: 0
  lock_memory: false
  mode: sync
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
  solver: tsid
  posture: {kp: 100, kd: 20}
  tasks:
    - {name: r_hand, type: frame, frame: r_hand, priority: 2, axes: [x, y, z], kp: 100, kd: 20}
    - {name: l_hand, type: frame, frame: l_hand, priority: 1, axes: [x, y, z], kp: 100, kd: 20}
safety:
  stale_board_ms: 200   # wall time; UML runs the lock step at ~100 Hz, with pauses
  safe_mode: gravity_damping
  torque_limit: 60
  torque_rate_limit: 20000
