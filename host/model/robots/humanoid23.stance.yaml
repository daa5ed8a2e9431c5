# humanoid23's set-ups for the thesis's tests (sim::Stance, host/sim/include/skinwbc/sim/stance.hpp).
soles: [l_sole, r_sole]                 # left, right; z out of the ground
corners: [[0.1, 0.05], [0.1, -0.05], [-0.1, 0.05], [-0.1, -0.05]]   # the 0.2 x 0.1 m soles, in their frames
posture:                                # knees bent; hip + knee + ankle = 0 keeps the soles flat
  l_hip_pitch: -0.3
  l_knee: 0.6
  l_ankle_pitch: -0.3
  r_hip_pitch: -0.3
  r_knee: 0.6
  r_ankle_pitch: -0.3
  l_shoulder_pitch: -0.3
  l_shoulder_roll: 0.3
  l_elbow: -0.6
  r_shoulder_pitch: -0.3
  r_shoulder_roll: -0.3
  r_elbow: -0.6
splay: {l_hip_roll: 1, l_ankle_roll: -1, r_hip_roll: -1, r_ankle_roll: 1}   # the hips roll out, the ankles keep the soles flat
wall_push:                              # Test 3: the right hand out to the wall (-y)
  hand: r_hand
  posture: {r_shoulder_roll: -0.7, r_elbow: -0.4}
arms_forward:                           # Table 5.3 (base fixed): the arms forward and bent, the legs straight
  wall: r_hand                          # F: 10 N on the wall in front of it
  circle: l_hand                        # T2: a 5 cm circle in the frontal plane
  head: neck_base                       # T1: a 3 cm sway along x
  posture: {l_shoulder_pitch: -0.6, l_shoulder_roll: 0.3, l_elbow: -1.2, r_shoulder_pitch: -0.6, r_shoulder_roll: -0.3, r_elbow: -1.2}
forearm:                                # the right arm with the skin patch (§2.3's poking, §4.3.2's force control)
  frame: r_forearm                      # the patch's frame (the generated patch: estimation::make_forearm_patch)
  hand: r_hand                          # the end-effector
  ft: r_upper_arm_ft                    # the F/T sensor's frame: the cut between the upper arm and the shoulder
  joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow]                  # §4.3.2: force-controlled
  posture: {r_shoulder_pitch: -0.6, r_shoulder_roll: -0.2, r_elbow: -1.0}  # §4.3.2: the forearm forward and level, its patch up
  poke_joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]  # Table 2.1's j0-j3
  poke_signs: [1, 1, 1, -1]             # the elbow flexes negative (iCub's positive)
