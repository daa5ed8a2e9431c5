# icub-forearm-force (§4.3.2) on the real iCub: its right forearm's skin as iCub's own positions
# file gives it (right_forearm_V2.txt, 240 taxels in r_forearm_dh_frame), on the iCub v2.7 URDF
# (base fixed) in MuJoCo. The forearm's cover is a capsule fitted to the taxels; the object touches
# the taxel facing up nearest the patch's middle. `skinwbc-scenario icub-forearm-force`.
name: icub-forearm-force
section: "§4.3.2"
thesis: "feedforward 1.7 N with skin, 4 N without; parallel 1.1 N / 1.5 cm with skin, 1.4 N / 2.3 cm without"
summary: >
  iCub (base fixed) in MuJoCo; the right shoulder pitch and roll and the elbow push on a rope
  (feedforward, (4.4)) or a rigid bar (parallel, (4.10)) touching the forearm's real skin patch;
  the other joints hold the posture. 40 Hz motors, the taxels from MuJoCo's contacts.
experiment: forearm-force
plant: mujoco
robot: icub/iCubGazeboV2_7.urdf
results: icub-forearm-force       # build/results/icub-forearm-force.json (.csv, -*.svg)
duration_s: 0                     # 0: 6 s feedforward, 16 s (two cycles) parallel
skin:
  taxels: ../../model/robots/icub/skin/positions/right_forearm_V2.txt
  frame: r_forearm_dh_frame
  joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow]   # force-controlled, as the thesis's
  hand: r_hand
  posture: {r_shoulder_pitch: -0.6, r_shoulder_roll: 0.2, r_elbow: 1.2}   # the forearm forward, level
references:
  feedforward_force_N: 5          # |f_d| along the skin's outward normal (§4.3.2.1)
  parallel_force_N: 3             # f_N (§4.3.2.2)
  amplitude_m: 0.05               # the end-effector 5 cm back towards the elbow and forth
  period_s: 8
options: {k_f: 0.5, k_i: 0.02, motor_cutoff_hz: 40}
runs:
  - {name: feedforward_skin, law: feedforward, skin: true, scene: forearm-rope}
  - {name: feedforward_no_skin, law: feedforward, skin: false, scene: forearm-rope}
  - {name: skin, law: parallel, skin: true, scene: forearm-bar}
  - {name: no_skin, law: parallel, skin: false, scene: forearm-bar}
  - {name: skin_tripod, law: parallel, skin: true, scene: forearm-tripod}
  - {name: no_skin_tripod, law: parallel, skin: false, scene: forearm-tripod}
# Bounds within 3x of our baselines (baselines/icub-forearm-force.yaml; the thesis's figures printed
# beside them), and the skin's value where our runs show it: feedforward's force, the bar's force
# and position, and the tripod's force (the thesis's parallel test is the tripod). On the tripod
# the position errors with and without the skin tie (1.55 cm): not asserted. The taxels' noise
# seed moves these figures by under 0.003.
metrics:
  - {key: feedforward_skin.force_error_N, thesis: 1.7, max: 0.4}
  - {key: feedforward_no_skin.force_error_N, thesis: 4, max: 5}
  - {key: skin.force_error_N, thesis: 1.1, max: 2.8}
  - {key: skin.position_error_cm, thesis: 1.5, max: 2.6}
  - {key: no_skin.force_error_N, thesis: 1.4, max: 2.9}
  - {key: no_skin.position_error_cm, thesis: 2.3, max: 2.7}
  - {key: skin_tripod.force_error_N, thesis: 1.1, max: 3.4}
  - {key: skin_tripod.position_error_cm, thesis: 1.5, max: 3.1}
  - {key: no_skin_tripod.force_error_N, thesis: 1.4, max: 3.6}
  - {key: no_skin_tripod.position_error_cm, thesis: 2.3, max: 3.1}
  - {key: feedforward_skin.force_error_N, below: feedforward_no_skin.force_error_N, label: the skin's value}
  - {key: skin.force_error_N, below: no_skin.force_error_N, label: the skin's value}
  - {key: skin.position_error_cm, below: no_skin.position_error_cm, label: the skin's value}
  - {key: skin_tripod.force_error_N, below: no_skin_tripod.force_error_N, label: the skin's value}
  - {key: feedforward_skin.localisation_error_mm, max: 6.5, label: the skin finds the contact}
  - {key: skin_tripod.localisation_error_mm, max: 20, label: the skin finds the contact}
# Over vcan: MuJoCo's iCub (base fixed) as its 11 motor boards (addresses 1-11), the real patch's
# 384 slots on the skin boards skinGui's .ini names (cardid 13 12: slot s on the (s / 192)th), the
# F/T sensor r_arm_ft on board 14, skinwbc-controller on the shipped configs (the robot's can0
# renamed the bench's vcan0). The scorer's push axis is the controller's (slot 341's normal).
hil:
  motors: {addresses: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11], watchdog_ms: 500}
  metrics:                        # over vcan: bounds from our baselines (baselines/icub-forearm-force.yaml)
    - {key: skin.force_error_N, thesis: 1.7, max: 0.42}
    - {key: no_skin.force_error_N, thesis: 4, max: 5}
  runs:
    - name: skin
      plant: --scene forearm-rope
      boards: [{kind: ft, address: 14, serial: 200}, {kind: skin, address: 13, serial: 100, triangles: 0xFFFF}, {kind: skin, address: 12, serial: 101, triangles: 0xFFFF}]
      controller: controllers/controller-icub-forearm-force.yaml
      controller_args: --interface vcan0
      script: scenario-forearm-force.sh skin 3 feedforward none -0.555,-0.153,0.818
      timeout_s: 300
    - name: no_skin
      plant: --scene forearm-rope
      boards: [{kind: ft, address: 14, serial: 200}, {kind: skin, address: 13, serial: 100, triangles: 0xFFFF}, {kind: skin, address: 12, serial: 101, triangles: 0xFFFF}]
      controller: controllers/controller-icub-forearm-force-no-skin.yaml
      controller_args: --interface vcan0
      script: scenario-forearm-force.sh no_skin 3 feedforward none -0.555,-0.153,0.818
      timeout_s: 300
