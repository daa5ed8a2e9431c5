1robot:
  urdf: r.urdf
rt: {rate_hz: 500, mode: sync}
buses:
  - interface: vcan0
    boards: [{address: 2, type: skin}, {address: 5, type: ft}]
ft_sensors: [{name: a, frame: f, bus: vcan0, address: 5}]
skin: [{name: s, frame: f, taxels: t.txt, bus: vcan0, addresses: [2]}]
control:
  solver: wbcf
  tasks: [{name: t, type: frame, frame: f, priority: 1, axes: [x, rz]}]
safety: {safe_mode: zero_torque}
