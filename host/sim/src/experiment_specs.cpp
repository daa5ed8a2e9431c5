#include <algorithm>

#include "skinwbc/sim/experiment_registry.hpp"

namespace skinwbc::sim {

const std::vector<Experiment>& experiments() {
  static const std::set<std::string> floating = {"com_kp", "com_kd", "posture_kp", "posture_kd", "mu", "leg_splay"};
  static const std::vector<Experiment> e = {
      {"forearm-force",
       {"law", "skin", "scene"},
       {"k_f", "k_i", "fixed_direction", "force_cutoff_hz", "seed", "motor_cutoff_hz"},
       {"feedforward_force_N", "parallel_force_N", "amplitude_m", "period_s"},
       {"mujoco"}},
      {"wall-push", {"qp"}, floating, {"push_N"}, {"mujoco", "ours"}},
      {"table-5-3", {"solver"}, {}, {}, {"ours"}},
      {"balance", {"axis", "qp", "swing_m"}, floating, {}, {"ours", "mujoco"}},
      {"squat", {"qp"}, floating, {}, {"ours"}},
      {"switch-support", {"qp"}, floating, {}, {"ours", "mujoco"}},
      {"calibrate-skin", {"pokes_per_minute", "rest_samples"}, {"seed", "force_noise", "torque_noise", "double_contacts"}, {}, {"rig"}},
  };
  return e;
}

const Experiment* find_experiment(const std::string& name) {
  const auto& ex = experiments();
  const auto e = std::find_if(ex.begin(), ex.end(), [&](const Experiment& x) { return name == x.name; });
  return e == ex.end() ? nullptr : &*e;
}

}  // namespace skinwbc::sim
