# Scenario forearm-force over vcan, the contact assumed at the end-effector (see controller-forearm-force.yaml).
robot:
  urdf: ../../../model/robots/humanoid23.urdf
rt:
  rate_hz: 1000
  priority: 80
  lock_memory: true
  mode: sync
  sync_timeout_ms: 400  # MuJoCo in UML: tens of ms a step at worst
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
  - {name: r_forearm, frame: r_forearm, taxels: ../../../model/robots/humanoid23_r_forearm.taxels, bus: vcan0, addresses: [2], threshold: 10}
control:
  solver: tsid          # holds the posture until the F/T sensor is tared
  posture: {kp: 100, kd: 20}
  force_law:
    law: feedforward    # §4.3.2.1: 5 N (parallel, §4.3.2.2, is not stable over the bench yet: docs/scenarios.md)
    contact: end_effector
    ft: r_arm
    joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow]
    contact_frame: r_forearm   # the push axis's frame
    end_effector: r_hand
safety:
  motor_watchdog_ms: 500   # the motor boards zero their torques when commands stop this long (longer than a cycle may wait)
  stale_ft_ms: 1000     # wall time: in UML lock step a busy guest stalls a cycle for up to ~1 s
  stale_board_ms: 1000
  safe_mode: gravity_damping
  torque_limit: 60
  torque_rate_limit: 20000
dds:
  domain: 0
  rate_hz: 50
