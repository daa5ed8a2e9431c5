// The thesis's chapter 6 tests (§6.4) on a floating-base robot (its stance: stance.hpp), standing on
// spring-damper ground contacts (k = 2e5 N/m, d = 1e3 N s/m at the 4 corners of each sole,
// unilateral, with Coulomb friction): library calls shared by the tests, the benchmarks and
// `skinwbc-floating-tests`. Control at 1 kHz (FloatingTsid), simulation at 10 kHz; references by
// the minimum-jerk filter (§6.4.1); COM errors against the reference x_r, as the thesis.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "skinwbc/control/floating_tsid.hpp"
#include "skinwbc/sim/simulator.hpp"
#include "skinwbc/sim/stance.hpp"
#include "skinwbc/control/trajectory.hpp"

namespace skinwbc::sim {

struct FloatingOptions {
  double control_dt = 1e-3, sim_dt = 1e-4;
  double mu = 1.0;            // ground friction (Coulomb; < 0: the feet never slip)
  bool inequalities = false;  // FloatingTsid's QP (friction cones, torque limits)
  double com_kp = 10, com_kd = 5, posture_kp = 10, posture_kd = 5, force_kp = 0;
  double push_N = 20;     // wall-push: the hand's force on the wall
  char swing_axis = 'y';  // balance: 'y' side swing, 'x' back-forth (feet side by side in both)
  double swing_m = 0;     // balance: the swing's amplitude (0: the thesis's, 4 cm along y, 3 cm along x)
  double leg_splay = 0;   // rad: the hips' roll outwards (the ankles keep the soles flat): a wide stance
  double duration_s = 0;  // 0: the test's own length
  Stance stance;          // the robot's posture and soles (stance_for(urdf)); required
};

struct FloatingResult {
  std::map<std::string, double> metrics;  // the keys of build/results/NAME.json
  // Every 10 ms: t, com xyz, com_ref xyz, force (the task's axis or the foot's normal), force_ref.
  std::vector<std::array<double, 9>> trace;
  std::vector<double> step_us;   // FloatingTsid::compute per cycle
  std::vector<double> tau_jump;  // max |τ_k - τ_{k-1}| per cycle
  double max_slip_m = 0;         // the largest slip of a sole corner's anchor on the ground
  double max_cone_ratio = 0;     // the largest |f_t| / f_n at any sole corner (simulated)
  double max_foot_travel_m = 0;  // the soles' largest horizontal travel from their start
  double max_foot_ratio = 0;     // the largest |f_t| / f_n of a supporting sole's force, as the controller set it
  bool finite = true, fell = false;
};

FloatingResult run_balance(const model::Model& m, const FloatingOptions& o = {});  // Test 1 (§6.4.2)
// Test 1's COM target at t: from the start, 4 cm along y (3 cm along x; amplitude_m if > 0) from
// 0.5 s, the other way from 3.5 s, back from 6.5 s; 10 s in all (a 1.5 s minimum-jerk filter follows it).
Eigen::Vector2d balance_swing(double t, char axis, double amplitude_m = 0);
FloatingResult run_squat(const model::Model& m, const FloatingOptions& o = {});  // Test 2 (§6.4.3)
// Test 3's references at t from the start (the same in direct mode, in control.script and in the
// scorer of a vcan run): the hand's force on the wall (y, robot on the wall) through a 1 s
// minimum-jerk filter, and the COM's xy offset from where it started through a 1.5 s one.
struct WallPushReference {
  explicit WallPushReference(double push_N = 20, double dt = 1e-3);
  void step(double t);  // the references at t (call once per dt, t = 0, dt, 2 dt, ...)
  double force() const { return fref_.x()[0]; }
  Eigen::Vector2d com_offset() const { return cref_.x(); }
  Eigen::Vector2d com_velocity() const { return cref_.v(); }
  Eigen::Vector2d com_acceleration() const { return cref_.a(); }

 private:
  double push_N_;
  control::MinJerkFilter<1> fref_;
  control::MinJerkFilter<2> cref_;
};

FloatingResult run_wall_push(const model::Model& m, const FloatingOptions& o = {});  // Test 3 (§6.4.4)
// Test 4 (§6.4.5). On these unilateral feet it needs o.inequalities: with the equality-only split
// (min ||τ||) the unloading foot is asked to pull and the robot tips over.
FloatingResult run_switch_support(const model::Model& m, const FloatingOptions& o = {});

}  // namespace skinwbc::sim
