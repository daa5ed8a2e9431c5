// A robot's stance for the floating-base tests (ch. 6): the posture it stands in and its soles,
// from a file beside its URDF (ROBOT.stance.yaml), never from code:
//   soles:     [LEFT, RIGHT]        frames on the soles, z out of the ground
//   corners:   [[x, y], ...]        each sole's support corners in its frame, m (3 or more)
//   posture:   {JOINT: rad, ...}    the standing posture; joints not named stay at 0 (or their
//                                   nearest limit); every angle within the URDF's limits
//   splay:     {JOINT: sign, ...}   leg_splay's sign on each joint it turns (a wider stance)
//   wall_push: {hand: FRAME, posture: {JOINT: rad, ...}}
//                                   Test 3: the frame that pushes the wall, and its posture on top
//                                   of `posture` (the arm out to the wall)
// The file may give no wall_push; the rest is required. Errors name file, line and key.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "skinwbc/model/model.hpp"

namespace skinwbc::sim {

struct Stance {
  std::array<std::string, 2> soles;
  std::vector<model::Vector3> corners;
  std::map<std::string, double> posture, splay, wall_push;
  std::string hand;  // wall_push's frame ("" without wall_push)
};

Stance read_stance(const std::string& path);            // throws ScenarioError
std::string stance_path(const std::string& urdf_path);  // ROBOT.urdf -> ROBOT.stance.yaml
inline Stance stance_for(const std::string& urdf_path) { return read_stance(stance_path(urdf_path)); }

// The stance's posture (and leg_splay, and Test 3's arm when wall_push), its soles flat on z = 0
// with the world origin between them. Throws ScenarioError for a joint or sole the model lacks, or
// an angle outside the joint's limits.
model::VectorX standing_posture(const model::Model& m, const Stance& s, double splay = 0, bool wall_push = false);

}  // namespace skinwbc::sim
