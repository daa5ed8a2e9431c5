// The experiments a scenario file can name (`experiment:`), in one registry: what a file may give
// each (experiment_specs.cpp: its runs' settings, the file's options and references, the plants;
// the loader needs only these, the fuzzer too) and, for each plant, the runner of one run in
// direct mode (experiment_registry.cpp). ExperimentRegistry (a test) holds the two to one another.
#pragma once
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "skinwbc/sim/scenario_file.hpp"

namespace skinwbc::model {
struct Model;
}

namespace skinwbc::sim {

struct RunContext {
  const model::Model& model;      // the scenario's robot
  const std::string& robots_dir;  // its MJCF twins
  double duration_s;              // 0: the experiment's own length
};
struct RunOutput {
  std::map<std::string, double> metrics;
  std::vector<std::array<double, 5>> trace;  // forearm-force's (scenario_run.hpp)
};
// Throws ScenarioError on a run that diverged or a robot that fell.
using ExperimentRunner = RunOutput (*)(const Scenario&, const ScenarioRun&, const RunContext&);

struct Experiment {
  const char* name;
  std::set<std::string> settings, options, references;
  std::set<std::string> plants;  // mujoco, ours, rig
};
const std::vector<Experiment>& experiments();
const Experiment* find_experiment(const std::string& name);                             // nullptr when unknown
ExperimentRunner find_runner(const std::string& experiment, const std::string& plant);  // likewise
// Every runner's (experiment, plant).
std::vector<std::pair<std::string, std::string>> runner_keys();

}  // namespace skinwbc::sim
