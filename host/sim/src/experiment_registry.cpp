#include "skinwbc/sim/experiment_registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/control/percentile.hpp"
#include "skinwbc/control/solvers.hpp"
#include "skinwbc/estimation/poke_dataset.hpp"
#include "skinwbc/estimation/skin_calibration.hpp"
#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"

namespace skinwbc::sim {
namespace {

// A run's setting as a number in [lo, hi], or a ScenarioError naming the file, run and key.
double number_setting(const Scenario& s, const ScenarioRun& r, const std::string& key, double fallback, double lo, double hi) {
  const std::string text = r.setting(key, "");
  if (text.empty()) return fallback;
  std::size_t used = 0;
  double v = std::nan("");
  try {
    v = std::stod(text, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (used != text.size() || !(v >= lo && v <= hi))
    throw ScenarioError(s.path + ": run " + r.name + ": " + key + " '" + text + "' is not a number in [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
  return v;
}
// The arm with the skin: the robot's stance file's forearm (when it has one), with what the
// scenario's skin section names on top.
SkinArm skin_arm(const Scenario& s, const RunContext& c) {
  const std::string urdf = c.robots_dir + "/" + s.robot;
  SkinArm a;
  if (std::filesystem::exists(stance_path(urdf))) a = stance_for(urdf).forearm;
  if (!s.skin_frame.empty()) a.frame = s.skin_frame;
  if (!s.skin_sensor.empty()) a.ft = s.skin_sensor;
  if (!s.skin_hand.empty()) a.hand = s.skin_hand;
  if (!s.skin_posture.empty()) a.posture = s.skin_posture;
  if (s.skin_joints.size() == 4 && s.experiment == "calibrate-skin")
    for (std::size_t k = 0; k < 4; ++k) a.poke_joints[k] = s.skin_joints[k];
  else if (!s.skin_joints.empty()) a.joints = s.skin_joints;
  for (std::size_t k = 0; k < s.skin_signs.size() && k < 4; ++k) a.poke_signs[k] = s.skin_signs[k];
  if (a.frame.empty())
    throw ScenarioError(s.path + ": the arm with the skin is not named: give skin.frame (and its arm), or a forearm: in " + stance_path(urdf));
  return a;
}

std::string twin_of(const Scenario& s) {
  const auto dot = s.robot.rfind('.');
  return s.robot.substr(0, dot) + (s.floating ? "_floating" : "") + ".xml";
}

sim::FloatingOptions floating_options(const Scenario& s, const ScenarioRun& r, double duration, const std::string& robots_dir) {
  sim::FloatingOptions o;
  o.stance = sim::stance_for(robots_dir + "/" + s.robot);  // ROBOT.stance.yaml beside the URDF
  o.inequalities = r.setting("qp", "false") == "true";     // the loader checked every setting's value
  o.swing_axis = r.setting("axis", "y")[0];
  o.swing_m = std::stod(r.setting("swing_m", "0"));  // the loader checked it is a positive number
  o.com_kp = s.option("com_kp", o.com_kp), o.com_kd = s.option("com_kd", o.com_kd);
  o.posture_kp = s.option("posture_kp", o.posture_kp), o.posture_kd = s.option("posture_kd", o.posture_kd);
  o.mu = s.option("mu", o.mu), o.leg_splay = s.option("leg_splay", o.leg_splay);
  o.push_N = s.reference("push_N", o.push_N);
  o.duration_s = duration;
  return o;
}

// §4.3.2 on MuJoCo: the forearm's force on an object, from the F/T sensor and the skin.
RunOutput forearm_force(const Scenario& s, const ScenarioRun& run, const RunContext& c) {
  RunOutput out;
  ForearmForceOptions fo;
  const bool parallel = run.setting("law", "feedforward") == "parallel";
  fo.mode = parallel ? ForearmForceOptions::Mode::parallel : ForearmForceOptions::Mode::feedforward;
  fo.use_skin = run.setting("skin", "true") == "true";
  const std::string scene = run.setting("scene", parallel ? "forearm-bar" : "forearm-rope");
  fo.object = scene == "forearm-bar"      ? ForearmForceOptions::Object::bar
              : scene == "forearm-tripod" ? ForearmForceOptions::Object::tripod
                                          : ForearmForceOptions::Object::rope;
  fo.duration = c.duration_s;
  fo.twin = c.robots_dir + "/" + twin_of(s);
  fo.k_f = s.option("k_f", fo.k_f), fo.k_i = s.option("k_i", fo.k_i);
  fo.fixed_direction = s.option("fixed_direction", 0) != 0;
  fo.force_cutoff_hz = s.option("force_cutoff_hz", 0);
  fo.seed = static_cast<unsigned>(s.option("seed", fo.seed));
  fo.motor_cutoff_hz = s.option("motor_cutoff_hz", fo.motor_cutoff_hz);
  fo.force_N = s.reference(parallel ? "parallel_force_N" : "feedforward_force_N", 0);
  fo.amplitude_m = s.reference("amplitude_m", fo.amplitude_m), fo.period_s = s.reference("period_s", fo.period_s);
  fo.arm = skin_arm(s, c);
  if (!s.skin_taxels.empty()) {  // a patch from files (else the generated forearm)
    std::vector<std::string> warnings;
    fo.patch = estimation::read_skin_patch(s.skin_taxels, "", fo.arm.frame, &warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  const ForearmForceResult r = run_forearm_force(c.model, fo);
  if (!r.finite) throw ScenarioError(s.name + " " + run.name + ": the simulation diverged");
  out.metrics = {{"force_error_N", r.force_error_N},
                 {"position_error_cm", r.position_error_cm},
                 {"localisation_error_mm", r.localisation_error_mm},
                 {"mean_force_N", r.mean_force_N},
                 {"max_joint_travel_deg", r.max_joint_travel_deg}};
  out.trace = r.trace;
  return out;
}

// §2.3: the pokes of Table 2.1's 7 poses, then (a)-(e) over every dataset.
RunOutput calibrate_skin(const Scenario& s, const ScenarioRun& run, const RunContext& c) {
  RunOutput out;
  estimation::PokeSimulatorOptions po;
  po.pokes_per_minute = number_setting(s, run, "pokes_per_minute", 60, 1, estimation::kMaxPokesPerMinute);
  po.rest_samples = static_cast<int>(number_setting(s, run, "rest_samples", 40, 1, 10000));
  po.seed = static_cast<std::uint32_t>(s.option("seed", po.seed));
  po.force_noise = s.option("force_noise", po.force_noise), po.torque_noise = s.option("torque_noise", po.torque_noise);
  po.double_contact_rate = s.option("double_contacts", po.double_contact_rate);
  const SkinArm arm = skin_arm(s, c);
  po.sensor_frame = arm.ft, po.joints = arm.poke_joints, po.joint_signs = arm.poke_signs;
  estimation::SkinPatch patch;
  if (s.skin_taxels.empty()) {
    patch = estimation::make_forearm_patch(arm.frame);
  } else {
    std::vector<std::string> warnings;
    patch = estimation::read_skin_patch(s.skin_taxels, s.skin_cover, arm.frame, &warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  const estimation::PokeDataset d = estimation::simulate_pokes(c.model, patch, po);
  const estimation::CalibrationReport rep = estimation::run_calibration(c.model, d, patch.mesh, &patch.taxels);
  if (rep.rows.empty()) throw ScenarioError(s.name + " " + run.name + ": no dataset calibrated");
  double lo = 1e9, hi = 0;
  for (const auto& row : rep.rows) lo = std::min(lo, row.unconstrained.mean), hi = std::max(hi, row.unconstrained.mean);
  const auto& last = rep.rows.back();
  out.metrics = {{"mean_error_mm_unconstrained", 1e3 * last.cumulative_unconstrained.mean},
                 {"max_error_mm_unconstrained", 1e3 * last.cumulative_unconstrained.max},
                 {"single_dataset_mean_mm_min", 1e3 * lo},
                 {"single_dataset_mean_mm_max", 1e3 * hi},
                 {"datasets", static_cast<double>(rep.rows.size())},
                 {"events", static_cast<double>(d.events.size())}};
  if (last.cumulative_mesh.run)  // no cover mesh: the mesh method did not run, and has no figure
    out.metrics["mean_error_mm_mesh"] = 1e3 * last.cumulative_mesh.mean, out.metrics["max_error_mm_mesh"] = 1e3 * last.cumulative_mesh.max;
  return out;
}

// Table 5.3 on our simulator, by the run's solver.
RunOutput table_5_3(const Scenario& s, const ScenarioRun& run, const RunContext& c) {
  RunOutput out;
  control::Tsid tsid;
  control::UnifiedFramework uf;
  control::Wbcf wbcf;
  const std::string solver = run.setting("solver", "tsid");
  control::TaskSolver& ts = solver == "uf"     ? static_cast<control::TaskSolver&>(uf)
                            : solver == "wbcf" ? static_cast<control::TaskSolver&>(wbcf)
                                               : tsid;
  sim::Table53Options to;
  to.arms = sim::stance_for(c.robots_dir + "/" + s.robot).arms_forward;  // ROBOT.stance.yaml beside the URDF
  if (c.duration_s > 0) to.duration = c.duration_s;
  const sim::Table53Result r = sim::run_table_5_3(c.model, ts, to);
  if (!r.finite) throw ScenarioError(s.name + " " + run.name + ": the simulation diverged");
  out.metrics = {{"err_F_N", r.err_F_N},
                 {"err_T2_mm", r.err_T2_mm},
                 {"err_T1_mm", r.err_T1_mm},
                 {"err_P_deg", r.err_P_deg},
                 {"time_us_median", control::percentile(r.time_us, 0.5)}};
  return out;
}

// Chapter 6's tests: on our simulator (sim::run_*) or on MuJoCo (the twin).
using OursTest = sim::FloatingResult (*)(const model::Model&, const sim::FloatingOptions&);
using MujocoTest = sim::FloatingResult (*)(const model::Model&, const std::string&, const sim::FloatingOptions&);
RunOutput floating_output(const Scenario& s, const ScenarioRun& run, const sim::FloatingResult& r) {
  if (!r.finite || r.fell) throw ScenarioError(s.name + " " + run.name + ": the robot fell or the simulation diverged");
  RunOutput out;
  out.metrics = r.metrics;
  if (!r.step_us.empty()) out.metrics["step_us_median"] = control::percentile(r.step_us, 0.5);
  return out;
}
template <OursTest F>
RunOutput on_ours(const Scenario& s, const ScenarioRun& run, const RunContext& c) {
  return floating_output(s, run, F(c.model, floating_options(s, run, c.duration_s, c.robots_dir)));
}
template <MujocoTest F>
RunOutput on_mujoco(const Scenario& s, const ScenarioRun& run, const RunContext& c) {
  return floating_output(s, run, F(c.model, c.robots_dir + "/" + twin_of(s), floating_options(s, run, c.duration_s, c.robots_dir)));
}

}  // namespace

// By (experiment, plant): each (experiment, plant) of experiment_specs.cpp has one.
static const std::map<std::pair<std::string, std::string>, ExperimentRunner>& runners() {
  static const std::map<std::pair<std::string, std::string>, ExperimentRunner> r = {
      {{"forearm-force", "mujoco"}, forearm_force},
      {{"wall-push", "mujoco"}, on_mujoco<run_wall_push_mujoco>},
      {{"wall-push", "ours"}, on_ours<sim::run_wall_push>},
      {{"table-5-3", "ours"}, table_5_3},
      {{"balance", "ours"}, on_ours<sim::run_balance>},
      {{"balance", "mujoco"}, on_mujoco<run_balance_mujoco>},
      {{"squat", "ours"}, on_ours<sim::run_squat>},
      {{"switch-support", "ours"}, on_ours<sim::run_switch_support>},
      {{"switch-support", "mujoco"}, on_mujoco<run_switch_support_mujoco>},
      {{"calibrate-skin", "rig"}, calibrate_skin},
  };
  return r;
}

ExperimentRunner find_runner(const std::string& experiment, const std::string& plant) {
  const auto r = runners().find({experiment, plant});
  return r == runners().end() ? nullptr : r->second;
}

std::vector<std::pair<std::string, std::string>> runner_keys() {
  std::vector<std::pair<std::string, std::string>> k;
  for (const auto& [key, run] : runners()) k.push_back(key);
  return k;
}

}  // namespace skinwbc::sim
