# humanoid23's stance for the floating-base tests (sim::Stance, host/sim/include/skinwbc/sim/stance.hpp).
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
