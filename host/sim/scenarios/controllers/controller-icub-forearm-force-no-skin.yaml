# iCub's right forearm pushing as controller-icub-forearm-force.yaml, the contact assumed at the
# end-effector (r_hand) in place of the skin's: §4.3.2's comparison. The skin boards still run.
robot:
  urdf: ../../../model/robots/icub/iCubGazeboV2_7.urdf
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
      - {address: 12, type: skin}
      - {address: 13, type: skin}
      - {address: 14, type: ft}
ft_sensors:
  - {sensor: r_arm_ft, bus: can0, address: 14}
skin:
  - name: r_forearm
    frame: r_forearm_dh_frame
    taxels: ../../../model/robots/icub/skin/positions/right_forearm_V2.txt
    layout: ../../../model/robots/icub/skin/skinGui/right_forearm_V2.ini
    bus: can0
    threshold: 10
control:
  solver: tsid          # holds the posture until the F/T sensor is tared
  posture: {kp: 100, kd: 20}
  force_law:
    law: feedforward
    contact: end_effector
    contact_frame: r_forearm_dh_frame   # the push axis's frame
    ft: r_arm_ft
    joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow]
    end_effector: r_hand
    push_axis: [-0.555, -0.153, 0.818]  # out of the skin: the normal of the taxel facing up in icub-forearm-force's pose (slot 341)
safety:
  motor_watchdog_ms: 500
  stale_ft_ms: 1000
  stale_board_ms: 1000
  safe_mode: gravity_damping
  torque_limit: 60
  torque_rate_limit: 20000
dds:
  domain: 0
  rate_hz: 50
