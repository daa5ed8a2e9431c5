// A scenario as one data file (host/sim/scenarios/NAME.yaml): the experiment and its plant, the
// model and scene, the runs with their references and duration, the metrics with the thesis's
// figures and the bounds asserted, and how it runs over vcan (the bench's processes, the script,
// hil runs' metrics and bounds). `skinwbc-scenario FILE` runs it in direct mode,
// `skinwbc-scenario FILE --mode hil` on the bench (docs/scenarios.md).
#pragma once
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "skinwbc/proto/message_constants.hpp"

namespace skinwbc::sim {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One run in direct mode: its name (the JSON key) and its settings, checked by the experiment.
struct ScenarioRun {
  std::string name;
  std::map<std::string, std::string> settings;
  std::string setting(const std::string& key, const std::string& fallback) const;
};

// A metric to report: RUN.METRIC, the thesis's figure, and what is asserted: at most `max`, at
// least `min`, below another metric (`below`: RUN.METRIC).
struct ScenarioMetric {
  std::string key, below, label;
  double thesis = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN(), min = std::numeric_limits<double>::quiet_NaN();
};

// A posix board on the bench, sampling the simulator's sensor channel.
struct ScenarioBoard {
  proto::BoardType kind = proto::BoardType::skin;  // skin or ft
  int address = 0, serial = 0;
  unsigned triangles = 0x007F;  // skin: the modules present
};

// One run over vcan: the simulator's arguments beyond the motor boards' own, the boards, the
// controller's config and arguments, the script (in tests/hil) and its arguments.
struct ScenarioHilRun {
  std::string name, plant_args, controller, controller_args, script;
  std::vector<ScenarioBoard> boards;
  int timeout_s = 400;
};

struct Scenario {
  std::string path;  // the file
  std::string name, section, summary;
  std::string thesis;            // the thesis's figures in words, printed beside ours (the metrics' `thesis` are the checked ones)
  std::string experiment;        // forearm-force, wall-push, table-5-3, balance, squat, switch-support, calibrate-skin
  std::string plant = "mujoco";  // mujoco, ours (our own simulator, host/control) or rig (§2.3's poking rig, kinematic)
  std::string robot;             // the URDF's file name in the robots directory
  bool floating = false;
  std::string results;    // OUT/RESULTS.json (default scenario-NAME)
  double duration_s = 0;  // 0: the experiment's own length
  std::map<std::string, double> references, options;
  // calibrate-skin's and forearm-force's patch (skin.taxels, skin.cover, skin.frame): files, or the
  // generated forearm; each empty is the robot's stance file's (forearm: sim::SkinArm).
  std::string skin_taxels, skin_cover, skin_frame;
  // ... and the arm that holds it (skin.sensor, skin.joints, skin.signs).
  std::string skin_sensor;
  std::vector<std::string> skin_joints;
  std::vector<double> skin_signs;
  // forearm-force's arm for a patch from files (skin.joints, skin.hand, skin.posture in rad).
  std::string skin_hand;
  std::vector<std::pair<std::string, double>> skin_posture;
  std::vector<ScenarioRun> runs;
  std::vector<ScenarioMetric> metrics;
  std::vector<ScenarioMetric> hil_metrics;  // HILRUN.METRIC: what the hil scripts assert (skinwbc-scenario --check-hil)
  // hil.motors: the simulated motor boards' CAN addresses (3 joints each, in the model's joint
  // order) and their torque watchdog; by default the humanoid's 8 boards at 6..13, 500 ms.
  std::vector<int> hil_motor_addresses = {6, 7, 8, 9, 10, 11, 12, 13};
  double hil_motor_watchdog_ms = 500;
  std::vector<ScenarioHilRun> hil_runs;
  double reference(const std::string& key, double fallback) const;
  double option(const std::string& key, double fallback) const;
  const ScenarioHilRun& hil_run(const std::string& name) const;  // throws ScenarioError
};

// Throws ScenarioError naming the file, the line and the key: unknown keys, missing or
// ill-typed fields, bounds on metrics no run can have, a hil run without a script.
inline constexpr long long kMaxScenarioBytes = 1 << 20;
Scenario load_scenario(const std::string& path);
// The same from the file's text; `path` names it in errors and resolves its relative paths.
Scenario parse_scenario(const std::string& yaml, const std::string& path);
// The scalar at a dotted key (hil.tolerance.force_rmse_N), as written in the file.
std::string scenario_value(const std::string& path, const std::string& dotted_key);

// Results: run -> metric -> value.
using ScenarioMetrics = std::map<std::string, std::map<std::string, double>>;
struct MetricCheck {
  const ScenarioMetric* spec = nullptr;
  double value = 0, other = 0;  // other: `below`'s metric
  bool ok = false;
  std::string bound;  // as printed: "<= 2.2", ">= 18", "< no_skin.force_error_N (1.36)"
};
// Every metric of the file against the results; throws ScenarioError if a run or metric is
// missing from them (a typo in the file must not pass silently).
std::vector<MetricCheck> check_metrics(const Scenario& s, const ScenarioMetrics& r);
std::vector<MetricCheck> check_metrics(const Scenario& s, const std::vector<ScenarioMetric>& specs, const ScenarioMetrics& r);
std::string metrics_json(const ScenarioMetrics& r);

// The bench's command line for a hil run (skinwbc-bench and its arguments): the simulator as
// the motor boards (skinwbc-motor-sim, MuJoCo, the file's robot from `robots_dir`), the posix
// boards, the controller, the script.
std::vector<std::string> hil_bench_command(const Scenario& s, const ScenarioHilRun& run, const std::string& build_dir, const std::string& hil_dir,
                                           const std::string& robots_dir);

}  // namespace skinwbc::sim
