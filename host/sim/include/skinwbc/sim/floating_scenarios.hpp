// Chapter 6 scenarios with MuJoCo as the plant (direct mode): the floating 23-DoF humanoid's twin
// standing on a ground plane (a box geom under each sole), FloatingTsid at 1 kHz. MuJoCo's soft
// contacts are not the thesis's spring-dampers, and its dynamics are not ours: an independent
// check of the controller beside the runs on our simulator (floating_experiments.hpp).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/sim/stance.hpp"
#include "skinwbc/control/trajectory.hpp"

namespace skinwbc::sim {

// Test 3's start is standing_posture(m, stance, splay, true): the arm out with the hand where the
// wall will be.
// Its MuJoCo scene for the floating twin at q0: a ground plane, a box under each of the stance's
// soles (kLeftSoleGeom, kRightSoleGeom: the rectangle of its corners), a 1 cm sphere on the
// stance's hand ("hand") and a frictionless wall just touching it, on its -y side.
inline constexpr const char* kLeftSoleGeom = "left_sole";
inline constexpr const char* kRightSoleGeom = "right_sole";
std::string wall_push_scene(const model::Model& m, const std::string& twin_path, const model::VectorX& q0, const Stance& stance);
// The floating twin standing on the ground alone (switch-support): the same ground and soles.
std::string stand_scene(const std::string& twin_path, const Stance& stance);
// A vcan run of Test 3 scored from the simulator's truth as run_wall_push_mujoco scores itself:
// rows every 10 ms, t from the start of control; the COM's error against its start plus the
// reference offset, the force's from 1.5 s on.
struct WallPushTruthRow {
  double t;
  model::Vector3 com;
  double force;  // the hand's on the wall, y
};
struct WallPushScore {
  double force_rmse_N = 0, com_rmse_mm = 0, final_force_N = 0;
  int rows = 0;
  std::vector<std::array<double, 5>> trace;  // t, force, its reference, COM y from the start, its reference
};
WallPushScore score_wall_push(const std::vector<WallPushTruthRow>& rows, double push_N = 20, double dt = 1e-3);

// A vcan run of Test 4 (host/sim/scenarios/controllers/controller-switch-support.yaml's script) scored from the
// simulator's truth (rows every 10 ms from the script's start; force: the ground's on the right
// sole, z): the COM against the script's reference (0.06 m towards the left sole from 0.5 s to
// 9 s, a 1.5 s minimum-jerk filter), and the right sole's force at the release (4 s), released
// (its least in 5.9-6.0 s) and engaged again (at 8 s).
struct SwitchSupportScore {
  double com_rmse_mm = 0, force_at_release_N = 0, force_released_N = 0, force_engaged_N = 0;
  int rows = 0;
  std::vector<std::array<double, 4>> trace;  // t, the right sole's force, COM y from the start, its reference
};
SwitchSupportScore score_switch_support(const std::vector<WallPushTruthRow>& rows, double dt = 1e-3);

// A vcan run of Test 1 (its side swing, control.script of host/sim/scenarios/controllers/controller-icub-balance.yaml)
// scored from the simulator's truth (rows every 10 ms from the script's start): the COM's xy
// against its start plus balance_swing(t, axis, amplitude_m) through a 1.5 s minimum-jerk filter, as
// run_balance_mujoco scores itself.
struct BalanceScore {
  double com_rmse_mm = 0;
  int rows = 0;
  std::vector<std::array<double, 3>> trace;  // t, the COM along the swing's axis from the start, its reference
};
BalanceScore score_balance(const std::vector<WallPushTruthRow>& rows, char axis = 'y', double amplitude_m = 0, double dt = 1e-3);

// Test 3 (§6.4.4) on MuJoCo: the hand pushes push_N on a frictionless wall at its right
// while the COM shifts 3 cm towards it and back (the stance's hand, the wall on its -y side).
// Metrics as run_wall_push's.
sim::FloatingResult run_wall_push_mujoco(const model::Model& m, const std::string& twin_path, const sim::FloatingOptions& o = {});

// Test 1 (§6.4.2) on MuJoCo (stand_scene): the COM's ground projection swings as
// sim::run_balance's (balance_swing), 10 s; metric com_rmse_mm.
sim::FloatingResult run_balance_mujoco(const model::Model& m, const std::string& twin_path, const sim::FloatingOptions& o = {});

// Test 4 (§6.4.5) on MuJoCo (stand_scene): as sim::run_switch_support, the right sole's force
// from MuJoCo's contacts. Use the inequalities (the equality split tips the robot over).
sim::FloatingResult run_switch_support_mujoco(const model::Model& m, const std::string& twin_path, const sim::FloatingOptions& o = {});

}  // namespace skinwbc::sim
