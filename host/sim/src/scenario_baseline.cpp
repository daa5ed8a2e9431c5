#include "skinwbc/sim/scenario_baseline.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace skinwbc::sim {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::map<std::string, Baseline> read_section(const YAML::Node& n, const std::string& path, const char* where) {
  std::map<std::string, Baseline> out;
  if (!n) return out;
  if (!n.IsMap()) throw ScenarioError(path + ": " + where + ": expected a map of RUN.METRIC: figure");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    Baseline b;
    try {
      if (kv.second.IsMap()) {
        b.value = kv.second["mean"].as<double>();
        b.sigma = kv.second["sigma"].as<double>();
        b.runs = kv.second["runs"].as<int>();
      } else {
        b.value = kv.second.as<double>();
      }
    } catch (const YAML::Exception&) {
      throw ScenarioError(path + ":" + std::to_string(kv.second.Mark().line + 1) + ": " + where + "." + k +
                          ": expected a number, or {mean, sigma, runs}");
    }
    if (!std::isfinite(b.value) || b.runs < 1 || (b.runs > 1 && !(b.sigma >= 0)))
      throw ScenarioError(path + ":" + std::to_string(kv.second.Mark().line + 1) + ": " + where + "." + k + ": not a baseline");
    out[k] = b;
  }
  return out;
}

void check_list(const std::vector<ScenarioMetric>& metrics, const std::map<std::string, Baseline>& base, const std::string& file, const char* where,
                std::vector<std::string>& out) {
  for (const auto& m : metrics) {
    if (std::isnan(m.max) && std::isnan(m.min)) continue;  // `below` alone: one of our figures against another
    const auto it = base.find(m.key);
    if (it == base.end()) {
      out.push_back(file + ": " + where + " " + m.key + ": asserted, but no baseline (skinwbc-scenario --update-baseline)");
      continue;
    }
    // A negative figure (a force pulling, say) keeps the rule on its magnitude: its max is a min of -v.
    Baseline b = it->second;
    double mx = m.max, mn = m.min;
    if (b.value < 0) b.value = -b.value, mx = -m.min, mn = -m.max;
    const std::string bs = num(b.value) + (b.runs > 1 ? " (mean of " + std::to_string(b.runs) + " runs, sigma " + num(b.sigma) + ")" : "");
    const bool neg = it->second.value < 0;
    const std::string upper = neg ? "min " + num(m.min) : "max " + num(m.max), lower = neg ? "max " + num(m.max) : "min " + num(m.min);
    if (!std::isnan(mx)) {
      if (b.value > mx) out.push_back(file + ": " + where + " " + m.key + ": the baseline " + bs + " breaks its bound, " + upper);
      else if (mx > allowed_max(b) * (1 + 1e-9) + 1e-12)
        out.push_back(file + ": " + where + " " + m.key + ": " + upper + " is looser than the rule allows for the baseline " + bs + ", " +
                      num((neg ? -1 : 1) * allowed_max(b)));
    }
    if (!std::isnan(mn)) {
      if (b.value < mn) out.push_back(file + ": " + where + " " + m.key + ": the baseline " + bs + " breaks its bound, " + lower);
      else if (mn < allowed_min(b) * (1 - 1e-9) - 1e-12)
        out.push_back(file + ": " + where + " " + m.key + ": " + lower + " is looser than the rule allows for the baseline " + bs + ", " +
                      num((neg ? -1 : 1) * allowed_min(b)));
    }
  }
}

}  // namespace

double allowed_max(const Baseline& b) {
  const double three = 3 * b.value;
  return b.runs >= 5 && std::isfinite(b.sigma) ? std::max(three, b.value + 4 * b.sigma) : three;
}
double allowed_min(const Baseline& b) {
  const double third = b.value / 3;
  return b.runs >= 5 && std::isfinite(b.sigma) ? std::min(third, b.value - 4 * b.sigma) : third;
}

std::string baselines_path(const Scenario& s) {
  const std::filesystem::path p(s.path);
  return (p.parent_path() / "baselines" / p.filename()).string();
}

ScenarioBaselines load_baselines(const Scenario& s) {
  ScenarioBaselines b;
  b.path = baselines_path(s);
  if (!std::filesystem::exists(b.path)) return b;
  YAML::Node root;
  try {
    root = YAML::LoadFile(b.path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(b.path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw ScenarioError(b.path + ": expected a map (commit, date, direct, hil)");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "commit" && k != "date" && k != "direct" && k != "hil") throw ScenarioError(b.path + ": " + k + ": unknown key");
  }
  if (root["commit"]) b.commit = root["commit"].as<std::string>();
  if (root["date"]) b.date = root["date"].as<std::string>();
  b.direct = read_section(root["direct"], b.path, "direct");
  b.hil = read_section(root["hil"], b.path, "hil");
  return b;
}

void write_baselines(const Scenario& s, const ScenarioBaselines& b) {
  std::filesystem::create_directories(std::filesystem::path(baselines_path(s)).parent_path());
  std::ofstream f(baselines_path(s));
  const std::string name = std::filesystem::path(s.path).filename().string();
  f << "# Our measured figures for ../" << name << "'s metrics, written by `skinwbc-scenario " << s.name
    << " --update-baseline`\n# (and --mode hil --results ... for the runs over vcan). Every bound in ../" << name
    << " stays within 3x of its\n# baseline, or within the runs' mean + 4 sigma (ctest scenario_bounds_hold_baselines).\n"
    << "# Commit a change to this file on purpose, and say why.\n";
  f << "commit: " << (b.commit.empty() ? "unknown" : b.commit) << "\ndate: " << (b.date.empty() ? "unknown" : b.date) << "\n";
  for (const auto* sec : {&b.direct, &b.hil}) {
    if (sec->empty()) continue;
    f << (sec == &b.direct ? "direct:\n" : "hil:\n");
    for (const auto& [k, v] : *sec) {
      if (v.runs > 1) f << "  " << k << ": {mean: " << num(v.value) << ", sigma: " << num(v.sigma) << ", runs: " << v.runs << "}\n";
      else f << "  " << k << ": " << num(v.value) << "\n";
    }
  }
  if (!f) throw ScenarioError(baselines_path(s) + ": write failed");
}

std::vector<std::string> check_bounds(const Scenario& s, const ScenarioBaselines& b) {
  std::vector<std::string> out;
  check_list(s.metrics, b.direct, s.path, "metric", out);
  check_list(s.hil_metrics, b.hil, s.path, "hil metric", out);
  return out;
}

std::map<std::string, Baseline> hil_baselines(const Scenario& s, const std::vector<ScenarioMetrics>& runs) {
  std::map<std::string, Baseline> out;
  for (const auto& m : s.hil_metrics) {
    const auto dot = m.key.find('.');
    std::vector<double> v;
    for (const auto& r : runs) {
      const auto run = r.find(m.key.substr(0, dot));
      if (run == r.end()) continue;  // a file of another hil run
      const auto it = run->second.find(m.key.substr(dot + 1));
      if (it == run->second.end()) throw ScenarioError(s.path + ": a results file of run " + run->first + " lacks " + m.key);
      v.push_back(it->second);
    }
    if (v.empty()) continue;
    double mean = 0, ss = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) ss += (x - mean) * (x - mean);
    Baseline b;
    b.value = mean, b.runs = static_cast<int>(v.size());
    b.sigma = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : std::numeric_limits<double>::quiet_NaN();
    out[m.key] = b;
  }
  return out;
}

ScenarioMetrics read_metrics_json(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": not a results file: " + e.msg);
  }
  if (!root.IsMap() || root.size() == 0) throw ScenarioError(path + ": not a results file (expected {RUN: {METRIC: value}})");
  ScenarioMetrics r;
  for (const auto& run : root) {
    if (!run.second.IsMap()) continue;  // provenance and the like
    for (const auto& m : run.second) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (m.second.IsScalar() && m.second.as<std::string>() != "null") {
        try {
          v = m.second.as<double>();
        } catch (const YAML::Exception&) {
          throw ScenarioError(path + ": " + run.first.as<std::string>() + "." + m.first.as<std::string>() + ": not a number");
        }
      }
      r[run.first.as<std::string>()][m.first.as<std::string>()] = v;
    }
  }
  return r;
}

int print_checks(const std::vector<MetricCheck>& checks, const std::map<std::string, Baseline>& baselines) {
  int failed = 0;
  std::printf("%-52s %10s %10s %10s  %s\n", "metric", "ours", "thesis", "baseline", "asserted");
  for (const auto& c : checks) {
    char th[32] = "-", bl[32] = "-";
    if (!std::isnan(c.spec->thesis)) std::snprintf(th, sizeof th, "%.4g", c.spec->thesis);
    if (const auto it = baselines.find(c.spec->key); it != baselines.end()) std::snprintf(bl, sizeof bl, "%.4g", it->second.value);
    std::printf("%-52s %10.4g %10s %10s  %s  %s\n", (c.spec->key + (c.spec->label.empty() ? "" : " (" + c.spec->label + ")")).c_str(), c.value, th,
                bl, c.bound.c_str(), c.ok ? "ok" : "FAILED");
    failed += !c.ok;
  }
  return failed;
}

std::string metrics_json(const ScenarioMetrics& r) {
  std::string js = "{";
  bool first_run = true;
  for (const auto& [run, ms] : r) {
    js += std::string(first_run ? "" : ", ") + "\"" + run + "\": {";
    first_run = false;
    bool first = true;
    for (const auto& [k, v] : ms) {
      char b[64];
      std::snprintf(b, sizeof b, "%.6g", v);
      js += std::string(first ? "" : ", ") + "\"" + k + "\": " + (std::isfinite(v) ? b : "null");
      first = false;
    }
    js += "}";
  }
  return js + "}\n";
}

}  // namespace skinwbc::sim
