// Our measured figures for a scenario file's metrics, committed beside it
// (host/sim/scenarios/baselines/NAME.yaml, written by `skinwbc-scenario NAME --update-baseline`),
// and the rule every asserted bound keeps so that a step backwards fails: a max within 3x of its
// baseline, or over vcan within the runs' mean + 4 sigma (5 runs at least); a min within a third of
// it, or the mean - 4 sigma. The thesis's figure is printed beside them, never asserted for itself.
#pragma once
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "skinwbc/sim/scenario_file.hpp"

namespace skinwbc::sim {

struct Baseline {
  double value = std::numeric_limits<double>::quiet_NaN();  // one run's figure, or the runs' mean
  double sigma = std::numeric_limits<double>::quiet_NaN();  // over the runs (hil)
  int runs = 1;
};
struct ScenarioBaselines {
  std::string path, commit, date;
  std::map<std::string, Baseline> direct, hil;  // RUN.METRIC -> baseline
};

// NAME.yaml's baselines file: its directory's baselines/NAME.yaml.
std::string baselines_path(const Scenario& s);
// The file's baselines; none when it has no baselines file. Throws ScenarioError on a bad one.
ScenarioBaselines load_baselines(const Scenario& s);
void write_baselines(const Scenario& s, const ScenarioBaselines& b);

// The bounds that break the rule, each as a line naming the file, the metric and the figures.
std::vector<std::string> check_bounds(const Scenario& s, const ScenarioBaselines& b);
// The loosest bound the rule allows for a baseline: a max (upper) or a min (lower).
double allowed_max(const Baseline& b);
double allowed_min(const Baseline& b);

// Baselines of the hil metrics from repeated runs' results (each {RUN: {METRIC: v}}): mean and
// sample sigma per metric. Throws ScenarioError when a file lacks a metric.
std::map<std::string, Baseline> hil_baselines(const Scenario& s, const std::vector<ScenarioMetrics>& runs);
// A results JSON as written by metrics_json (or a hil script): {RUN: {METRIC: number}}.
ScenarioMetrics read_metrics_json(const std::string& path);

// The metrics' table: ours, the thesis's, our baseline, the bound, ok; returns the failures.
int print_checks(const std::vector<MetricCheck>& checks, const std::map<std::string, Baseline>& baselines);

}  // namespace skinwbc::sim
