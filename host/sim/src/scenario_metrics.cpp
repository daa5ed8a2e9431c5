// A scenario's metrics against its results (scenario_file.hpp): each bound, and "below" another run's.
#include <cmath>
#include <cstdio>

#include "skinwbc/sim/scenario_file.hpp"

namespace skinwbc::sim {

std::vector<MetricCheck> check_metrics(const Scenario& s, const ScenarioMetrics& r) { return check_metrics(s, s.metrics, r); }

std::vector<MetricCheck> check_metrics(const Scenario& s, const std::vector<ScenarioMetric>& specs, const ScenarioMetrics& r) {
  auto value = [&](const std::string& key) {
    const auto dot = key.find('.');
    const auto run = r.find(key.substr(0, dot));
    if (run == r.end()) throw ScenarioError(s.path + ": no results for run " + key.substr(0, dot));
    const auto m = run->second.find(key.substr(dot + 1));
    if (m == run->second.end()) {
      std::string known;
      for (const auto& [k, v] : run->second) known += (known.empty() ? "" : ", ") + k;
      throw ScenarioError(s.path + ": run " + run->first + " has no metric " + key.substr(dot + 1) + " (it has " + known + ")");
    }
    return m->second;
  };
  std::vector<MetricCheck> out;
  for (const auto& m : specs) {
    MetricCheck c;
    c.spec = &m;
    c.value = value(m.key);
    c.ok = std::isfinite(c.value);
    char b[160];
    std::string bound;
    if (!std::isnan(m.max)) {
      c.ok = c.ok && c.value <= m.max;
      std::snprintf(b, sizeof b, "<= %g", m.max);
      bound += b;
    }
    if (!std::isnan(m.min)) {
      c.ok = c.ok && c.value >= m.min;
      std::snprintf(b, sizeof b, "%s>= %g", bound.empty() ? "" : ", ", m.min);
      bound += b;
    }
    if (!m.below.empty()) {
      c.other = value(m.below);
      c.ok = c.ok && c.value < c.other;
      std::snprintf(b, sizeof b, "%s< %s (%.4g)", bound.empty() ? "" : ", ", m.below.c_str(), c.other);
      bound += b;
    }
    c.bound = bound;
    out.push_back(c);
  }
  return out;
}

}  // namespace skinwbc::sim
