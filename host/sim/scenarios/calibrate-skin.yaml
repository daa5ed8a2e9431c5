# calibrate-skin (§2.3, Table 2.1, Fig. 2.6 and 2.9): poke the forearm's skin with a tip in the 7
# arm poses of Table 2.1, and find the taxels' positions from the pokes and the F/T sensor.
# Direct: `skinwbc-scenario calibrate-skin`; over vcan: `skinwbc-scenario calibrate-skin --mode hil`.
name: calibrate-skin
section: "§2.3, Table 2.1"
thesis: "(Fig. 2.6, 2.9) all datasets 7.2 mm unconstrained, 6.6 mm mesh (max 18.5, 19.4); single datasets 8.1-18.5 mm"
summary: >
  The generated forearm patch (84 taxels, 7 modules) on the humanoid's right arm. Each poke presses
  2-8 N, tilted up to 35 deg, 8 % with a second simultaneous poke; the F/T sensor in the upper arm
  measures it. Calibration (a)-(e) per dataset, unconstrained and on the patch's mesh (2.9).
experiment: calibrate-skin
plant: rig                        # the poking rig: the arm held in each pose, no dynamics
robot: humanoid23.urdf
options: {seed: 1, force_noise: 0.3, torque_noise: 0.015, double_contacts: 0.08}
runs:
  - {name: table_2_1, pokes_per_minute: 60, rest_samples: 40}   # Table 2.1's rate: docs/results.md's table
  - {name: hil_rate, pokes_per_minute: 20, rest_samples: 10}    # the pokes the vcan run plays (a third of the time)
metrics:
  - {key: table_2_1.mean_error_mm_unconstrained, thesis: 7.2, max: 11.4}
  - {key: table_2_1.mean_error_mm_mesh, thesis: 6.6, max: 6.43}
  - {key: table_2_1.max_error_mm_unconstrained, thesis: 18.5, max: 30.6}
  - {key: table_2_1.max_error_mm_mesh, thesis: 19.4, max: 12.6}
  - {key: table_2_1.single_dataset_mean_mm_max, thesis: 18.5, max: 37, label: the worst single dataset}
  - {key: table_2_1.mean_error_mm_mesh, below: table_2_1.mean_error_mm_unconstrained, label: the surface helps}
  - {key: table_2_1.datasets, min: 7, max: 7}
  - {key: hil_rate.mean_error_mm_unconstrained, thesis: 7.2, max: 14.4}
  - {key: hil_rate.mean_error_mm_mesh, thesis: 6.6, max: 11.7}
  - {key: table_2_1.mean_error_mm_unconstrained, below: hil_rate.mean_error_mm_unconstrained, label: more pokes help}
# Over vcan: skinwbc-poke-sim is the rig and the lock step's clock (the script starts it), the
# posix skin and F/T boards sample its physics, skinwbc-skin-record records from vcan0 and
# skinwbc-calibrate calibrates; the same pokes through direct mode's sensor model beside it.
hil:
  metrics:                        # over vcan: bounds from our baselines (baselines/calibrate-skin.yaml)
    - {key: hil_rate.mean_error_mm_unconstrained, thesis: 7.2, max: 14.4}
    - {key: hil_rate.mean_error_mm_mesh, thesis: 6.6, max: 13}
  runs:
    - name: hil_rate
      boards: [{kind: ft, address: 5, serial: 200}, {kind: skin, address: 2, serial: 100, triangles: 0x007F}]
      script: scenario-calibrate-skin.sh 20
      timeout_s: 400
