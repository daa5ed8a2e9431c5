# The HIL bench controller with an F/T sensor: controller-bench.yaml plus the posix F/T board 5 in
# lock step; its silence for stale_ft_ms puts the controller in safe mode.
robot:
  urdf: ../../host/model/robots/humanoid23.urdf
rt:
  rate_hz: 1000
  priority: 0
  lock_memory: false
  mode: sync
  sync_timeout_ms: 100  # UML: the lock step waits for the boards this long at most
buses:
  - interface: vcan0
    boards:
      - {address: 5, type: ft}
      - {address: 6, type: motor}
      - {address: 7, type: motor}
      - {address: 8, type: motor}
      - {address: 9, type: motor}
      - {address: 10, type: motor}
      - {address: 11, type: motor}
      - {address: 12, type: motor}
      - {address: 13, type: motor}
ft_sensors:
  - {name: r_arm, frame: r_upper_arm_ft, bus: vcan0, address: 5}
control:
  solver: tsid
  posture: {kp: 100, kd: 20}
  tasks:
    - {name: r_hand, type: frame, frame: r_hand, priority: 2, axes: [x, y, z], kp: 100, kd: 20}
    - {name: l_hand, type: frame, frame: l_hand, priority: 1, axes: [x, y, z], kp: 100, kd: 20}
safety:
  motor_watchdog_ms: 200   # the motor boards zero their torques when commands stop this long (longer than a cycle may wait)
  stale_ft_ms: 200      # wall time in UML's lock step (3 ms on a real robot)
  stale_board_ms: 200   # wall time; UML runs the lock step at ~100 Hz, with pauses
  safe_mode: gravity_damping
  torque_limit: 60
  torque_rate_limit: 20000
