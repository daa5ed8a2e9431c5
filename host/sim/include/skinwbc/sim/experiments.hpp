// The thesis's chapter 5 tests with the base fixed, as library calls (the tests, the benchmarks and
// `skinwbc-table-5-3` share them). The robot's frames and posture come from its stance file
// (Stance::arms_forward), never from code.
#pragma once
#include <vector>

#include "skinwbc/control/solvers.hpp"
#include "skinwbc/sim/simulator.hpp"
#include "skinwbc/sim/stance.hpp"

namespace skinwbc::sim {

// Table 5.3 (Test 1, §5.6.3). Highest priority first:
//   F   3-DoF force of the wall hand (the right) on a wall in front of it (rigid force task; the wall is the
//       simulator's spring-damper contact): 10 N into the wall, reached through the reference filter;
//   T2  the circle hand (the left) on a circle of radius 5 cm in the frontal (y-z) plane, 0.5 rad/s;
//   T1  the head frame (the neck base) along x: a 3 cm sinusoid at 0.25 Hz;
//   P   the initial posture.
// Gains K_p = 10, K_d = 5; references through MinJerkFilter with T = 1 s (§5.6.2); 1 kHz control.
struct Table53Options {
  ArmsForward arms;  // the frames and the posture (stance_for(URDF).arms_forward)
  double duration = 10.0, control_dt = 1e-3, sim_dt = 1e-4;
};
struct Table53Result {
  double err_F_N = 0, err_T2_mm = 0, err_T1_mm = 0, err_P_deg = 0;  // mean error norms
  std::vector<double> time_us;                                      // the solver's computation time per cycle
  bool finite = true;
};
// The initial posture: the model's neutral with `a.posture` on it. Throws ScenarioError for a
// stance without arms_forward, a joint the model lacks, or an angle outside its limits.
model::VectorX table53_posture(const model::Model& m, const ArmsForward& a);
Table53Result run_table_5_3(const model::Model& m, control::TaskSolver& solver, const Table53Options& o);

// Fig. 5.4 (Test 2, §5.6.4): soft force control of the wall hand on an elastic surface (true
// k_s = 1e3 N/m) with an estimated k_s; the desired force steps 0 -> 10 N through the filter.
// Returns the mean force error over the run and the force trace (every 10 ms).
struct SoftForceResult {
  double k_s_estimate = 0, mean_error_N = 0, final_force_N = 0;
  std::vector<double> t, f, f_ref;
};
SoftForceResult run_soft_force(const model::Model& m, const ArmsForward& a, double k_s_estimate, double duration = 4.0);

}  // namespace skinwbc::sim
