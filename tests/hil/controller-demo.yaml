# make demo's controller: the bench robot at 100 Hz (UML is slow). The motor boards have their own bus
# (vcan1), as iCub has one bus per body part; the skin board 2 (the right forearm patch) and the F/T
# board 5 (right upper arm) are on vcan0 and free-running. Everything is published on DDS.
robot:
  urdf: ../../host/model/robots/humanoid23.urdf
rt:
  rate_hz: 100
  priority: 80          # SCHED_FIFO in the guest (a warning and on, where not permitted)
  lock_memory: true
  mode: sync
buses:
  - interface: vcan0
    boards:
      - {address: 2, type: skin}
      - {address: 5, type: ft}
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
ft_sensors:
  - {name: r_arm, frame: r_upper_arm_ft, bus: vcan0, address: 5}
skin:
  - {name: r_forearm, frame: r_forearm, taxels: r_forearm.taxels, bus: vcan0, addresses: [2], threshold: 10}
control:
  solver: tsid
  posture: {kp: 100, kd: 20}
  tasks:
    - {name: r_hand, type: frame, frame: r_hand, priority: 2, axes: [x, y, z], kp: 100, kd: 20}
    - {name: l_hand, type: frame, frame: l_hand, priority: 1, axes: [x, y, z], kp: 100, kd: 20}
safety:
  stale_ft_ms: 500      # wall time in UML (3 ms on a real robot)
  stale_board_ms: 500   # wall time; UML runs the lock step at ~100 Hz, with pauses
  safe_mode: gravity_damping
  torque_limit: 60
  torque_rate_limit: 20000
