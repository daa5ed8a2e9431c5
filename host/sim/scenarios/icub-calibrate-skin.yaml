# icub-calibrate-skin (§2.3, Table 2.1, Fig. 2.9) on the real iCub: its right forearm's skin, as
# iCub's own positions file gives it (right_forearm_V2.txt: 384 slots, 240 taxels on 24 triangles,
# in r_forearm_dh_frame), poked in the 7 arm poses of Table 2.1 on the iCub v2.7 URDF; the F/T
# sensor is r_arm_ft, in the upper arm. `skinwbc-scenario icub-calibrate-skin`.
name: icub-calibrate-skin
section: "§2.3, Table 2.1"
thesis: "(Fig. 2.9) all datasets 7.2 mm unconstrained, 6.6 mm mesh (max 18.5, 19.4); single datasets 8.1-18.5 mm"
summary: >
  iCub's real right-forearm patch on the iCub v2.7 model, poked as the generated forearm is
  (calibrate-skin.yaml: 2-8 N, tilted up to 35 deg, 8 % double pokes, the same noise model). The
  patch has no cover mesh in iCub's files, so only the unconstrained method runs.
experiment: calibrate-skin
plant: rig
results: icub-calibrate-skin     # build/results/icub-calibrate-skin.json
robot: icub/iCubGazeboV2_7.urdf
skin:
  taxels: ../../model/robots/icub/skin/positions/right_forearm_V2.txt
  frame: r_forearm_dh_frame
  sensor: r_arm_ft                # the massless link welded at the sensor's cut
  joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
  signs: [1, 1, 1, 1]             # Table 2.1's angles are iCub's
options: {seed: 1, force_noise: 0.3, torque_noise: 0.015, double_contacts: 0.08}
runs:
  - {name: table_2_1, pokes_per_minute: 60, rest_samples: 40}
metrics:                          # bounds from our baselines (baselines/icub-calibrate-skin.yaml)
  - {key: table_2_1.mean_error_mm_unconstrained, thesis: 7.2, max: 13.4}
  - {key: table_2_1.max_error_mm_unconstrained, thesis: 18.5, max: 74}
  - {key: table_2_1.single_dataset_mean_mm_max, thesis: 18.5, max: 47, label: the worst single dataset}
  - {key: table_2_1.single_dataset_mean_mm_min, thesis: 8.1, max: 17.2, label: the best single dataset}
  - {key: table_2_1.datasets, min: 7, max: 7}
