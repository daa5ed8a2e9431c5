// Baselines and the bounds' rule (host/sim/scenarios/baselines/): a max within 3x its baseline, or
// the runs' mean + 4 sigma over 5 runs at least; a min within a third of it, or the mean - 4 sigma;
// a negative figure by its magnitude. Written baselines read back; repeated runs give mean and sigma.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "skinwbc/sim/scenario_baseline.hpp"

using namespace skinwbc::sim;

namespace {
Scenario scenario(std::vector<ScenarioMetric> metrics, std::vector<ScenarioMetric> hil = {}) {
  Scenario s;
  s.name = "t";
  s.path = (std::filesystem::temp_directory_path() / "skinwbc-baseline-test" / "t.yaml").string();
  s.metrics = std::move(metrics);
  s.hil_metrics = std::move(hil);
  return s;
}
ScenarioMetric upto(const std::string& key, double max) {
  ScenarioMetric m;
  m.key = key, m.max = max;
  return m;
}
ScenarioMetric atleast(const std::string& key, double min) {
  ScenarioMetric m;
  m.key = key, m.min = min;
  return m;
}
Baseline base(double v, double sigma = NAN, int runs = 1) {
  Baseline b;
  b.value = v, b.sigma = sigma, b.runs = runs;
  return b;
}
}  // namespace

TEST(ScenarioBaseline, AMaxWithin3xOfItsBaselinePasses) {
  ScenarioBaselines b;
  b.direct["r.err"] = base(0.01);
  EXPECT_TRUE(check_bounds(scenario({upto("r.err", 0.03)}), b).empty());
  EXPECT_TRUE(check_bounds(scenario({upto("r.err", 0.015)}), b).empty());
  const auto v = check_bounds(scenario({upto("r.err", 0.92)}), b);  // "2x the thesis" far above us
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("max 0.92 is looser than the rule allows"), std::string::npos) << v[0];
}

TEST(ScenarioBaseline, ABoundTheBaselineBreaksOrNoBaselineIsFlagged) {
  ScenarioBaselines b;
  b.direct["r.err"] = base(0.5);
  const auto v = check_bounds(scenario({upto("r.err", 0.4), upto("r.other", 1)}), b);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NE(v[0].find("breaks its bound"), std::string::npos) << v[0];
  EXPECT_NE(v[1].find("no baseline"), std::string::npos) << v[1];
  ScenarioMetric rel;  // `below` alone compares two of our figures: no baseline needed
  rel.key = "r.a", rel.below = "r.b";
  EXPECT_TRUE(check_bounds(scenario({rel}), b).empty());
}

TEST(ScenarioBaseline, NoisyRunsAllowTheirMeanPlus4Sigma) {
  ScenarioBaselines b;
  b.hil["h.err"] = base(0.1, 0.1, 5);  // mean + 4 sigma = 0.5, above 3x = 0.3
  EXPECT_TRUE(check_bounds(scenario({}, {upto("h.err", 0.5)}), b).empty());
  EXPECT_EQ(check_bounds(scenario({}, {upto("h.err", 0.51)}), b).size(), 1u);
  b.hil["h.err"] = base(0.1, 0.1, 4);  // 4 runs: only 3x
  EXPECT_EQ(check_bounds(scenario({}, {upto("h.err", 0.5)}), b).size(), 1u);
  EXPECT_TRUE(check_bounds(scenario({}, {upto("h.err", 0.3)}), b).empty());
}

TEST(ScenarioBaseline, AMinWithinAThirdAndNegativeFiguresByMagnitude) {
  ScenarioBaselines b;
  b.direct["r.force"] = base(90);
  EXPECT_TRUE(check_bounds(scenario({atleast("r.force", 30)}), b).empty());
  EXPECT_EQ(check_bounds(scenario({atleast("r.force", 20)}), b).size(), 1u);
  b.direct["r.pull"] = base(-90);  // at most -30 N: a magnitude of at least 30
  EXPECT_TRUE(check_bounds(scenario({upto("r.pull", -30)}), b).empty());
  const auto v = check_bounds(scenario({upto("r.pull", -10)}), b);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("max -10 is looser"), std::string::npos) << v[0];
  EXPECT_EQ(check_bounds(scenario({upto("r.pull", -100)}), b).size(), 1u) << "the baseline breaks it";
}

TEST(ScenarioBaseline, WrittenBaselinesReadBackAndRepeatedRunsGiveMeanAndSigma) {
  Scenario s = scenario({upto("r.err", 0.03)}, {upto("h.err", 1)});
  ScenarioHilRun hr;
  hr.name = "h";
  s.hil_runs.push_back(hr);
  ScenarioBaselines b;
  b.commit = "abc1234", b.date = "2026-12-17";
  b.direct["r.err"] = base(0.0123);
  std::vector<ScenarioMetrics> runs;
  for (double v : {0.1, 0.2, 0.3, 0.4, 0.5}) runs.push_back({{"h", {{"err", v}}}});
  b.hil = hil_baselines(s, runs);
  ASSERT_EQ(b.hil.count("h.err"), 1u);
  EXPECT_NEAR(b.hil["h.err"].value, 0.3, 1e-12);
  EXPECT_NEAR(b.hil["h.err"].sigma, std::sqrt(0.025), 1e-12);
  EXPECT_EQ(b.hil["h.err"].runs, 5);
  write_baselines(s, b);
  const ScenarioBaselines r = load_baselines(s);
  EXPECT_EQ(r.commit, "abc1234");
  EXPECT_NEAR(r.direct.at("r.err").value, 0.0123, 1e-9);
  EXPECT_NEAR(r.hil.at("h.err").sigma, std::sqrt(0.025), 1e-6);
  EXPECT_EQ(r.hil.at("h.err").runs, 5);
  runs.push_back({{"h", {{"other", 1.0}}}});
  EXPECT_THROW(hil_baselines(s, runs), ScenarioError) << "a run's results lack the metric";
}
