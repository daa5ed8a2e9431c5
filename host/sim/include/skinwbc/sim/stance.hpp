// A robot's set-ups for the thesis's tests: the posture it stands in and its soles (ch. 6), its
// arms for Table 5.3, and the arm that bears the skin (§2.3, §4.3.2); from a file beside its URDF
// (ROBOT.stance.yaml), never from code:
//   soles:     [LEFT, RIGHT]        frames on the soles, z out of the ground
//   corners:   [[x, y], ...]        each sole's support corners in its frame, m (3 or more)
//   posture:   {JOINT: rad, ...}    the standing posture; joints not named stay at 0 (or their
//                                   nearest limit); every angle within the URDF's limits
//   splay:     {JOINT: sign, ...}   leg_splay's sign on each joint it turns (a wider stance)
//   wall_push: {hand: FRAME, posture: {JOINT: rad, ...}}
//                                   Test 3: the frame that pushes the wall, and its posture on top
//                                   of `posture` (the arm out to the wall)
//   arms_forward: {wall: FRAME, circle: FRAME, head: FRAME, posture: {JOINT: rad, ...}}
//                                   Table 5.3 (§5.6.3, base fixed): the hand on the wall (F), the
//                                   hand on the circle (T2), the frame swaying along x (T1), and
//                                   the arms-forward posture (the other joints at 0)
//   forearm:   {frame: FRAME, hand: FRAME, ft: FRAME, joints: [JOINT, ...], posture: {JOINT: rad},
//               poke_joints: [J0, J1, J2, J3], poke_signs: [s0, s1, s2, s3]}
//                                   the arm with the skin patch: the patch's frame, the
//                                   end-effector, the F/T sensor's frame (the cut between them
//                                   and the body), §4.3.2's force-controlled joints and pose (the
//                                   other joints at 0), and the joints that play Table 2.1's
//                                   j0-j3 with the signs that take iCub's angles to the model's
// The file may give no wall_push, arms_forward or forearm; the rest is required. Errors name file, line and key.
#pragma once
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "skinwbc/model/model.hpp"

namespace skinwbc::sim {

using JointAngles = std::vector<std::pair<std::string, double>>;  // rad

struct ArmsForward {
  std::string wall, circle, head;  // "" without arms_forward
  JointAngles posture;
};

struct SkinArm {
  std::string frame, hand, ft;  // "" without forearm
  std::vector<std::string> joints;
  JointAngles posture;
  std::array<std::string, 4> poke_joints;
  std::array<double, 4> poke_signs = {1, 1, 1, 1};
};

struct Stance {
  std::array<std::string, 2> soles;
  std::vector<model::Vector3> corners;
  std::map<std::string, double> posture, splay, wall_push;
  std::string hand;  // wall_push's frame ("" without wall_push)
  ArmsForward arms_forward;
  SkinArm forearm;
};

Stance read_stance(const std::string& path);            // throws ScenarioError
std::string stance_path(const std::string& urdf_path);  // ROBOT.urdf -> ROBOT.stance.yaml
inline Stance stance_for(const std::string& urdf_path) { return read_stance(stance_path(urdf_path)); }
// The stance file's forearm; throws ScenarioError when the file has none (`what`: what the caller
// needs it for, and how else to give it).
SkinArm skin_arm_for(const std::string& urdf_path, const std::string& what);

// The stance's posture (and leg_splay, and Test 3's arm when wall_push), its soles flat on z = 0
// with the world origin between them. Throws ScenarioError for a joint or sole the model lacks, or
// an angle outside the joint's limits.
model::VectorX standing_posture(const model::Model& m, const Stance& s, double splay = 0, bool wall_push = false);

// The model's neutral posture with `angles` on it. Throws ScenarioError, naming `what`, for a joint
// the model lacks or an angle outside its limits.
model::VectorX posture_on_neutral(const model::Model& m, const JointAngles& angles, const std::string& what);
// The skin arm's pose (§4.3.2); throws ScenarioError for a stance without forearm, or as above.
model::VectorX skin_arm_posture(const model::Model& m, const SkinArm& a);

}  // namespace skinwbc::sim
