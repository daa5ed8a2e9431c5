# A valid controller configuration: the corpus's config cases are this with one fault each.
robot:
  urdf: ../../../host/model/robots/humanoid23.urdf
rt:
  rate_hz: 1000
  priority: 0
  lock_memory: flase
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
  - {name: r_forearm, frame: r_forearm, taxels: ../taxels/good-forearm.txt, bus: vcan0, addresses: [2], threshold: 10}
control:
  solver: tsid
  posture: {kp: 100, kd: 20}
  tasks:
    - {name: r_hand, type: frame, frame: r_hand, priority: 2, axes: [x, y, z], kp: 100, kd: 20}
safety:
  motor_watchdog_ms: 200
  torque_limit: 60
