// skinwbc-scenario: a scenario file (host/sim/scenarios/NAME.yaml) run in direct mode (the host
// library and the plant in one process) or over vcan (--mode hil: the bench with the simulator,
// the posix boards and skinwbc-controller). Direct mode prints each metric beside the thesis's,
// checks the file's bounds (exit 1 if one fails) and writes OUT/RESULTS.json (forearm-force: .csv
// and Fig. 4.4-4.6 plots too). `score-forearm-force`, `score-wall-push`, `score-switch-support`
// and `score-balance` score a hil run from the simulator's truth CSV the same way.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/scenario_baseline.hpp"
#include "skinwbc/sim/scenario_file.hpp"
#include "skinwbc/sim/scenario_run.hpp"
#include "skinwbc/sim/svg_plot.hpp"
#include "scenario_score.hpp"

using namespace skinwbc;
using namespace skinwbc::sim;

namespace {

// forearm-force's CSV and its plots in the style of Fig. 4.4-4.6: OUT/NAME.csv and NAME-*.svg.
void write_forearm_force_files(const std::string& out, const std::string& name, const DirectResult& r) {
  std::ofstream cs(out + "/" + name + ".csv");
  cs << "run,t,force_N,force_ref_N,position_error_m,localisation_error_m\n";
  for (const auto& [run, trace] : r.traces)
    for (const auto& row : trace) cs << run << ',' << row[0] << ',' << row[1] << ',' << row[2] << ',' << row[3] << ',' << row[4] << '\n';
  if (!cs) throw std::runtime_error(out + "/" + name + ".csv: write failed");
  auto series = [&](const char* key, int col, const char* label, const char* color) {
    PlotSeries p{label, color, {}, {}};
    const auto it = r.traces.find(key);
    if (it != r.traces.end())
      for (const auto& row : it->second) p.x.push_back(row[0]), p.y.push_back(col == 3 ? 100 * row[3] : row[static_cast<std::size_t>(col)]);
    return p;
  };
  std::vector<std::string> plots;
  auto plot = [&](const std::string& file, const std::string& title, const std::string& ylabel, std::vector<PlotSeries> s) {
    std::erase_if(s, [](const PlotSeries& p) { return p.x.empty(); });
    if (s.empty()) return;
    write_svg_plot(out + "/" + file, title, "time (s)", ylabel, s);
    plots.push_back(file);
  };
  plot(name + "-feedforward.svg", name + ", feedforward (4.4): |f| (Fig. 4.4)", "contact force (N)",
       {series("feedforward_skin", 1, "with skin", "#1f77b4"), series("feedforward_no_skin", 1, "end-effector", "#d62728"),
        series("feedforward_skin", 2, "desired", "#555555")});
  plot(name + "-parallel.svg", name + ", parallel (4.10): |f| (Fig. 4.5)", "contact force (N)",
       {series("skin", 1, "with skin", "#1f77b4"), series("no_skin", 1, "end-effector", "#d62728"), series("skin", 2, "desired", "#555555")});
  plot(name + "-parallel-position.svg", name + ", parallel: |x_d - x| (Fig. 4.6)", "position error (cm)",
       {series("skin", 3, "with skin", "#1f77b4"), series("no_skin", 3, "end-effector", "#d62728")});
  std::fprintf(stderr, "wrote %s/%s.csv", out.c_str(), name.c_str());
  for (const auto& p : plots) std::fprintf(stderr, ", %s", p.c_str());
  std::fprintf(stderr, "\n");
}

// Over vcan: the bench's command from the file, run with the file in SKINWBC_SCENARIO (the
// script checks its hil.metrics there) and the run's name in SKINWBC_HIL_RUN, SKINWBC_BIN this
// build, and the boards' and the host's sync digests from cycle 200 on (SKINWBC_SYNC_DIGEST, the
// scripts' oracle for the pairing), unless set.
int run_hil(const Scenario& sc, const std::string& run_name, bool dry_run, const std::string& robots_dir) {
  if (sc.hil_runs.empty()) throw ScenarioError(sc.path + ": no hil section: this scenario runs in direct mode only");
  const ScenarioHilRun& run = run_name.empty() ? sc.hil_runs.front() : sc.hil_run(run_name);
  if (!sc.skin_taxels.empty()) {  // the simulator puts the file's patch in the stance's forearm frame
    const std::string frame = sim::stance_for(robots_dir + "/" + sc.robot).forearm.frame;
    if (frame != sc.skin_frame)
      throw ScenarioError(sc.path + ": skin.frame is " + sc.skin_frame + ", but over vcan the simulator puts the patch in " + sc.robot +
                          "'s stance file's forearm frame (" + (frame.empty() ? "none" : frame) + ")");
  }
  const char* bin = std::getenv("SKINWBC_BIN");
  const std::string build = bin && *bin ? bin : SKINWBC_BUILD_DIR;
  const std::vector<std::string> cmd = hil_bench_command(sc, run, build, cli::data_dir("hil"), robots_dir);
  std::string line;
  for (const auto& a : cmd) line += (line.empty() ? "" : " ") + (a.find(' ') != std::string::npos ? "'" + a + "'" : a);
  std::fprintf(stderr, "%s over vcan, run %s:\n  %s\n", sc.name.c_str(), run.name.c_str(), line.c_str());
  if (dry_run) {
    std::printf("%s\n", line.c_str());
    return 0;
  }
  const std::string abs = std::filesystem::absolute(sc.path).string();
  setenv("SKINWBC_SCENARIO", abs.c_str(), 1);
  setenv("SKINWBC_BIN", build.c_str(), 0);
  setenv("SKINWBC_SYNC_DIGEST", "200:4294967295", 0);
  setenv("SKINWBC_HIL_RUN", run.name.c_str(), 1);  // the script's run, for its hil.metrics
  std::vector<char*> argv;
  for (const auto& a : cmd) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  execv(argv[0], argv.data());
  throw std::runtime_error(cmd[0] + ": cannot run the bench");
}

// The commit the baselines come from, and the day.
std::string git_commit() {
  std::string out;
  if (std::FILE* p = popen(("git -C '" + cli::data_dir("scenarios") + "' rev-parse --short HEAD 2>/dev/null").c_str(), "r")) {
    char b[64];
    if (std::fgets(b, sizeof b, p)) out = b;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}
std::string today() {
  const std::time_t t = std::time(nullptr);
  char b[16];
  std::strftime(b, sizeof b, "%Y-%m-%d", std::gmtime(&t));
  return b;
}

struct Options {
  std::string name, out, robots = cli::data_dir("robots"), scenarios = cli::data_dir("scenarios");
  std::string mode = "direct", hil_run, get, check_hil, truth, law = "parallel", axis = "y";
  std::vector<std::string> results, only, scores;
  std::vector<double> push_axis = {1, 0, 0};
  bool dry_run = false, update_baseline = false, check_bounds_only = false, fixed_direction = false, list = false;
  double duration = 0, swing_m = 0;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("scenario", o.name,
                 "a scenario file, a scenario's name in --scenarios (default forearm-force; with --check-bounds, every file there), or "
                 "score-forearm-force / score-wall-push / score-switch-support / score-balance (a hil run's truth)");
  app.add_option("--mode", o.mode, "direct (one process) or hil (over vcan, in the User-Mode Linux bench)")
      ->capture_default_str()
      ->check(CLI::IsMember({"direct", "hil"}));
  app.add_option("--run", o.hil_run, "hil: the file's hil run (default: its first)");
  app.add_flag("--dry-run", o.dry_run, "hil: print the bench's command, do not run it");
  app.add_option("--get", o.get,
                 "print the file's value at a dotted key (hil.motors.watchdog_ms), or a metric's thesis.RUN.METRIC or max.RUN.METRIC, and exit");
  app.add_option("--check-hil", o.check_hil, "check the hil metrics of this hil run against --results (a hil script's scoring); exit 1 if one fails");
  app.add_option("--results", o.results, "--check-hil: the run's results JSON; --update-baseline --mode hil: repeated runs' results JSON");
  app.add_flag("--update-baseline", o.update_baseline,
               "rewrite the file's baselines (baselines/NAME.yaml): direct, by running it; --mode hil, from --results of repeated runs");
  app.add_flag(
      "--check-bounds", o.check_bounds_only,
      "check that every bound of the scenario given (or of the files in --results, or of every file in --scenarios) keeps to its baseline; exit 1 if not");
  app.add_flag(
      "--fixed-direction", o.fixed_direction,
      "forearm-force and score-forearm-force, parallel: f_d along the contact normal, not along the measured force (direct: its bounds are then not checked)");
  app.add_flag("--list", o.list, "list the scenario files in --scenarios and exit");
  app.add_option("--duration", o.duration, "direct: seconds per run, in place of the file's (its bounds are then not checked)")
      ->check(skinwbc::cli::non_negative);
  app.add_option("--truth", o.truth,
                 "score-wall-push, score-switch-support, score-balance: TRUTH_CSV@CYCLE (the cycle the controller's script started)");
  app.add_option("--axis", o.axis, "score-balance: the axis the COM swings along (Test 1's side swing: y)")
      ->capture_default_str()
      ->check(CLI::IsMember({"x", "y"}));
  app.add_option("--swing-m", o.swing_m, "score-balance: the swing's amplitude (0: the thesis's, 4 cm along y, 3 cm along x)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.2));
  app.add_option("--only", o.only, "direct: only these runs of the file (its bounds are then not checked)")->delimiter(',');
  app.add_option("--score", o.scores, "score-forearm-force: KEY=TRUTH_CSV@CYCLE (the cycle the controller's force law started), repeated");
  app.add_option("--push-axis", o.push_axis,
                 "score-forearm-force: the skin's outward normal at the touch, in the forearm's frame (X,Y,Z; the controller's "
                 "control.force_law.push_axis)")
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str();
  app.add_option("--law", o.law, "score-forearm-force: the law the runs used")
      ->capture_default_str()
      ->check(CLI::IsMember({"feedforward", "parallel"}));
  app.add_option("--out", o.out, "direct: the directory for RESULTS.json (and .csv)")->check(CLI::ExistingDirectory);
  app.add_option("--robots", o.robots, "the robots' URDF and MJCF directory")->capture_default_str()->check(CLI::ExistingDirectory);
  app.add_option("--scenarios", o.scenarios, "the scenario files' directory")->capture_default_str()->check(CLI::ExistingDirectory);
}

std::vector<std::string> scenario_files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// A scenario file: by path, or by name from the scenarios directory.
std::string scenario_path(const Options& o) {
  std::string file = o.name;
  if (file.find('/') == std::string::npos && file.find(".yaml") == std::string::npos) file = o.scenarios + "/" + o.name + ".yaml";
  if (!std::filesystem::is_regular_file(file)) {
    std::string known;
    for (const auto& f : scenario_files(o.scenarios)) known += (known.empty() ? "" : ", ") + std::filesystem::path(f).stem().string();
    throw std::runtime_error(file + ": no such scenario file (" + o.scenarios + " has " + known + ")");
  }
  return file;
}

int check_bounds_cmd(const Options& o) {
  std::vector<std::string> files = o.results;
  if (files.empty() && !o.name.empty()) files.push_back(scenario_path(o));
  if (files.empty()) files = scenario_files(o.scenarios);
  std::sort(files.begin(), files.end());
  int bad = 0, bounds = 0;
  for (const auto& f : files) {
    const Scenario s = load_scenario(f);
    for (const auto* ms : {&s.metrics, &s.hil_metrics})
      for (const auto& m : *ms) bounds += !std::isnan(m.max) + !std::isnan(m.min);
    for (const auto& v : check_bounds(s, load_baselines(s))) std::printf("%s\n", v.c_str()), ++bad;
  }
  std::printf("%zu scenario files, %d bounds, %d looser than their baselines allow or without one\n", files.size(), bounds, bad);
  return bad ? 1 : 0;
}

int list_cmd(const Options& o) {
  for (const auto& f : scenario_files(o.scenarios)) {
    const Scenario s = load_scenario(f);
    std::printf("%-16s %-24s %-8s %zu runs, %zu metrics%s\n", s.name.c_str(), s.section.c_str(), s.plant.c_str(), s.runs.size(), s.metrics.size(),
                s.hil_runs.empty() ? "" : (", hil: " + std::to_string(s.hil_runs.size()) + " runs").c_str());
  }
  return 0;
}

// thesis.RUN.METRIC and max.RUN.METRIC: a metric's figures; anything else: the file's value.
int get_cmd(const Scenario& sc, const std::string& file, const std::string& get) {
  for (const char* f : {"thesis.", "max."})
    if (get.rfind(f, 0) == 0) {
      const std::string key = get.substr(std::string(f).size());
      for (const auto& m : sc.metrics) {
        const double v = f[0] == 't' ? m.thesis : m.max;
        if (m.key == key && !std::isnan(v)) {
          std::printf("%g\n", v);
          return 0;
        }
      }
      throw ScenarioError(file + ": no metric " + key + " with a " + std::string(f, std::string(f).size() - 1));
    }
  std::printf("%s\n", scenario_value(file, get).c_str());
  return 0;
}

int check_hil_cmd(const Scenario& sc, const ScenarioBaselines& base, const Options& o) {
  sc.hil_run(o.check_hil);  // a known run
  if (o.results.size() != 1) throw ScenarioError("--check-hil: one --results file");
  std::vector<ScenarioMetric> specs;
  for (const auto& m : sc.hil_metrics)
    if (m.key.rfind(o.check_hil + ".", 0) == 0) specs.push_back(m);
  if (specs.empty()) throw ScenarioError(sc.path + ": hil run " + o.check_hil + " has no hil.metrics");
  const auto checks = check_metrics(sc, specs, read_metrics_json(o.results[0]));
  const int failed = print_checks(checks, base.hil);
  std::printf("%s over vcan, run %s: %zu metrics, %d failed\n", sc.name.c_str(), o.check_hil.c_str(), checks.size(), failed);
  return failed ? 1 : 0;
}

int update_hil_baseline(const Scenario& sc, ScenarioBaselines& base, const Options& o) {
  std::vector<ScenarioMetrics> runs;
  for (const auto& f : o.results) runs.push_back(read_metrics_json(f));
  if (runs.empty()) throw ScenarioError("--update-baseline --mode hil: give the repeated runs' --results");
  for (const auto& [k, b] : hil_baselines(sc, runs)) base.hil[k] = b;
  base.commit = git_commit(), base.date = today();
  write_baselines(sc, base);
  std::printf("wrote %s (hil, from %zu results files)\n", baselines_path(sc).c_str(), runs.size());
  return 0;
}

// The table: each metric beside the thesis's, and its bound.
void print_table(const Scenario& sc, const DirectOptions& d, const DirectResult& r) {
  char runs_for[48] = "";
  if (d.duration_s > 0) std::snprintf(runs_for, sizeof runs_for, ", %g s a run", d.duration_s);
  std::printf("%s (%s), direct mode on %s%s\n", sc.name.c_str(), sc.section.c_str(),
              sc.plant == "mujoco" ? "MuJoCo"
              : sc.plant == "rig"  ? "the poking rig"
                                   : "our simulator",
              runs_for);
  std::printf("%-20s", "run");
  std::vector<std::string> cols;
  for (const auto& [run, ms] : r.metrics)
    for (const auto& [k, v] : ms)
      if (std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
  for (const auto& c : cols) std::printf(" %*s", static_cast<int>(std::max<std::size_t>(10, c.size())), c.c_str());
  std::printf("\n");
  for (const auto& [run, ms] : r.metrics) {
    std::printf("%-20s", run.c_str());
    for (const auto& c : cols) {
      const auto it = ms.find(c);
      const int w = static_cast<int>(std::max<std::size_t>(10, c.size()));
      if (it == ms.end()) std::printf(" %*s", w, "-");
      else std::printf(" %*.4g", w, it->second);
    }
    std::printf("\n");
  }
  std::printf("%s\n", r.thesis.c_str());
}

int direct_cmd(const Scenario& sc, ScenarioBaselines& base, const Options& o) {
  DirectOptions d;
  d.robots_dir = o.robots;
  d.duration_s = o.duration > 0 ? o.duration : -1;
  d.only = o.only;
  const DirectResult r = run_direct(sc, d);
  print_table(sc, d, r);
  int failed = 0;
  const bool as_written = o.only.empty() && o.duration <= 0 && !o.fixed_direction;
  if (as_written) {
    failed = print_checks(check_metrics(sc, r.metrics), base.direct);
    std::printf("%s: %zu metrics, %d failed\n", sc.name.c_str(), sc.metrics.size(), failed);
    if (o.update_baseline) {
      base.direct.clear();
      for (const auto& m : sc.metrics)
        for (const std::string& k : {m.key, m.below})
          if (!k.empty()) base.direct[k].value = r.metrics.at(k.substr(0, k.find('.'))).at(k.substr(k.find('.') + 1));
      base.commit = git_commit(), base.date = today();
      write_baselines(sc, base);
      std::printf("wrote %s\n", baselines_path(sc).c_str());
    }
  } else {
    if (o.update_baseline) throw ScenarioError("--update-baseline: run the file as written (no --only, --duration or --fixed-direction)");
    std::printf("(not the runs as the file has them: its bounds are not checked)\n");
  }
  if (!o.out.empty()) {
    const std::string path = o.out + "/" + sc.results;
    std::ofstream js(path + ".json");
    js << metrics_json(r.metrics);
    if (!js) throw std::runtime_error(path + ".json: write failed");
    std::fprintf(stderr, "wrote %s.json\n", path.c_str());
    if (!r.traces.empty()) write_forearm_force_files(o.out, sc.results, r);
  }
  return failed ? 1 : 0;
}

int run(Options o) {
  if (o.check_bounds_only) return check_bounds_cmd(o);
  if (o.name.empty()) o.name = "forearm-force";
  if (o.list) return list_cmd(o);
  if (o.name == "score-forearm-force") return scenario_app::score_forearm_force(o.scores, o.law == "parallel", o.fixed_direction, o.out, o.push_axis);
  if (o.name == "score-wall-push" || o.name == "score-switch-support" || o.name == "score-balance")
    return scenario_app::score_floating(o.name, o.truth, o.out, o.axis[0], o.swing_m);
  const std::string file = scenario_path(o);
  Scenario sc = load_scenario(file);
  if (!o.get.empty()) return get_cmd(sc, file, o.get);
  if (o.fixed_direction && o.mode == "direct") sc.options["fixed_direction"] = 1;  // as a hil run's law (control.force_law.direction: normal)
  ScenarioBaselines base = load_baselines(sc);
  if (!o.check_hil.empty()) return check_hil_cmd(sc, base, o);
  if (o.update_baseline && o.mode == "hil") return update_hil_baseline(sc, base, o);
  if (o.mode == "hil") return run_hil(sc, o.hil_run, o.dry_run, o.robots);
  return direct_cmd(sc, base, o);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = skinwbc::cli::parse_into(
          o, "Run a scenario file in direct mode (our controller and estimators, the plant in one process) or over vcan (--mode hil).", argc, argv))
    return *rc;
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-scenario: %s\n", e.what());
    return 1;
  }
}
