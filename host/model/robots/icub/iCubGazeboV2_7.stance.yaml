# iCub v2.7's stance for the floating-base tests (sim::Stance). Written by us from the URDF: its
# joints' axes and limits (iCub's knee flexes negative, its left and right legs share signs), its
# sole frames (x forward) and l_foot's collision box (0.16 x 0.072 m), here made symmetric so that
# one polygon serves both soles.
soles: [l_sole, r_sole]
corners: [[0.10, 0.031], [0.10, -0.031], [-0.05, 0.031], [-0.05, -0.031]]
posture:                                # knees bent forward, soles flat (hip + knee + ankle = 0)
  l_hip_pitch: 0.3
  l_knee: -0.6
  l_ankle_pitch: -0.3
  r_hip_pitch: 0.3
  r_knee: -0.6
  r_ankle_pitch: -0.3
  l_shoulder_pitch: -0.3
  l_shoulder_roll: 0.4
  l_elbow: 0.6
  r_shoulder_pitch: -0.3
  r_shoulder_roll: 0.4
  r_elbow: 0.6
splay: {l_hip_roll: 1, l_ankle_roll: -1, r_hip_roll: 1, r_ankle_roll: -1}
wall_push:                              # Test 3: the left hand out to the wall (-y: iCub's left, in this base's axes)
  hand: l_hand
  posture: {l_shoulder_roll: 1.2, l_elbow: 0.3}
forearm:                                # the right arm with iCub's real patch (right_forearm_V2.txt's taxels are in its DH frame)
  frame: r_forearm_dh_frame
  hand: r_hand
  ft: r_arm_ft                          # the massless link welded at the F/T sensor's cut
  joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow]                  # §4.3.2: force-controlled
  posture: {r_shoulder_pitch: -0.6, r_shoulder_roll: 0.2, r_elbow: 1.2}  # the forearm forward and level (icub-forearm-force's)
  poke_joints: [r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]  # Table 2.1's j0-j3
  poke_signs: [1, 1, 1, 1]              # Table 2.1's angles are iCub's
