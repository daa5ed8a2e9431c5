// A scenario file's runs in direct mode: the host library and the plant in one process (MuJoCo,
// or our own simulator for the experiments that run on it), deterministic.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "skinwbc/sim/scenario_file.hpp"

namespace skinwbc::sim {

struct DirectOptions {
  std::string robots_dir;         // the robots' URDF and MJCF twins
  double duration_s = -1;         // < 0: the file's
  std::vector<std::string> only;  // these runs only (empty: all)
};
struct DirectResult {
  ScenarioMetrics metrics;
  std::string thesis;  // the thesis's figures, as a line for the table
  // forearm-force: every 10 ms, t, |f|, |f_d|, |x_d - x| (m), localisation (m), per run
  std::map<std::string, std::vector<std::array<double, 5>>> traces;
};
// Throws ScenarioError on an unknown run in `only`, a run that diverged or a robot that fell.
DirectResult run_direct(const Scenario& s, const DirectOptions& o);

}  // namespace skinwbc::sim
