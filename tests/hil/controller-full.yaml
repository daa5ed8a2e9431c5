# The HIL bench's whole robot: F/T board 5 (right upper arm), skin board 2 (right forearm, 7 modules),
# the 8 motor boards of the 23-DoF humanoid (base fixed); the controller is the SYNC master and
# publishes everything on DDS. Used by scenario-controller-dds.sh and the unit tests.
robot:
  urdf: ../../host/model/robots/humanoid23.urdf
rt:
  rate_hz: 1000
  priority: 80          # SCHED_FIFO in the guest: DDS tools starting up must not starve the loop
  lock_memory: true
  mode: sync
  sync_timeout_ms: 400  # UML: a busy guest (DDS tools starting) stalls a step for tens of ms
buses:
  - interface: vcan0
    boards:
      - {address: 2, type: skin}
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
skin:
  - {name: r_forearm, frame: r_forearm, taxels: ../../host/model/robots/humanoid23_r_forearm.taxels, bus: vcan0, addresses: [2], threshold: 10}
control:
  solver: tsid
  posture: {kp: 100, kd: 20}
  tasks:
    - {name: r_hand, type: frame, frame: r_hand, priority: 2, axes: [x, y, z], kp: 100, kd: 20}
    - {name: l_hand, type: frame, frame: l_hand, priority: 1, axes: [x, y, z], kp: 100, kd: 20}
safety:
  motor_watchdog_ms: 500   # the motor boards zero their torques when commands stop this long (longer than a cycle may wait)
  stale_ft_ms: 500      # wall time: a DDS tool starting in UML (one CPU) stalls it (3 ms on a real robot)
  stale_board_ms: 500   # wall time; UML runs the lock step at ~50-100 Hz, with pauses
  safe_mode: gravity_damping
  torque_limit: 60
  torque_rate_limit: 20000
dds:
  domain: 0
  rate_hz: 50
