// skinwbc-scenario: a scenario file (host/sim/scenarios/NAME.yaml) run in direct mode (the host
// library and the plant in one process) or over vcan (--mode hil: the bench with the simulator,
// the posix boards and skinwbc-controller). Direct mode prints each metric beside the thesis's,
// checks the file's bounds (exit 1 if one fails) and writes OUT/RESULTS.json (forearm-force: .csv
// and Fig. 4.4-4.6 plots too). `score-forearm-force` and `score-wall-push` score a hil run from
// the simulator's truth CSV the same way.
#include "skinwbc/cli.hpp"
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

using namespace skinwbc;
using namespace skinwbc::sim;

namespace {

// forearm-force's CSV and its plots in the style of Fig. 4.4-4.6.
void write_forearm_force_files(const std::string& out, const DirectResult& r) {
  std::ofstream cs(out + "/forearm-force.csv");
  cs << "run,t,force_N,force_ref_N,position_error_m,localisation_error_m\n";
  for (const auto& [run, trace] : r.traces)
    for (const auto& row : trace) cs << run << ',' << row[0] << ',' << row[1] << ',' << row[2] << ',' << row[3] << ',' << row[4] << '\n';
  if (!cs) throw std::runtime_error(out + "/forearm-force.csv: write failed");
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
  plot("forearm-force-feedforward.svg", "forearm-force, feedforward (4.4): |f| (Fig. 4.4)", "contact force (N)",
       {series("feedforward_skin", 1, "with skin", "#1f77b4"), series("feedforward_no_skin", 1, "end-effector", "#d62728"),
        series("feedforward_skin", 2, "desired", "#555555")});
  plot("forearm-force-parallel.svg", "forearm-force, parallel (4.10): |f| (Fig. 4.5)", "contact force (N)",
       {series("skin", 1, "with skin", "#1f77b4"), series("no_skin", 1, "end-effector", "#d62728"), series("skin", 2, "desired", "#555555")});
  plot("forearm-force-parallel-position.svg", "forearm-force, parallel: |x_d - x| (Fig. 4.6)", "position error (cm)",
       {series("skin", 3, "with skin", "#1f77b4"), series("no_skin", 3, "end-effector", "#d62728")});
  std::fprintf(stderr, "wrote %s/forearm-force.csv", out.c_str());
  for (const auto& p : plots) std::fprintf(stderr, ", %s", p.c_str());
  std::fprintf(stderr, "\n");
}

// Over vcan: the bench's command from the file, run with the file in SKINWBC_SCENARIO (the
// script checks its hil.metrics there) and the run's name in SKINWBC_HIL_RUN, SKINWBC_BIN this
// build, and the boards' and the host's sync digests from cycle 200 on (SKINWBC_SYNC_DIGEST, the
// scripts' oracle for the pairing), unless set.
int run_hil(const Scenario& sc, const std::string& run_name, bool dry_run) {
  if (sc.hil_runs.empty()) throw ScenarioError(sc.path + ": no hil section: this scenario runs in direct mode only");
  const ScenarioHilRun& run = run_name.empty() ? sc.hil_runs.front() : sc.hil_run(run_name);
  const char* bin = std::getenv("SKINWBC_BIN");
  const std::string build = bin && *bin ? bin : SKINWBC_BUILD_DIR;
  const std::vector<std::string> cmd = hil_bench_command(sc, run, build, SKINWBC_HIL_DIR);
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
  if (std::FILE* p = popen(("git -C '" + std::string(SKINWBC_SCENARIOS_DIR) + "' rev-parse --short HEAD 2>/dev/null").c_str(), "r")) {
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run a scenario file in direct mode (our controller and estimators, the plant in one process) or over vcan (--mode hil)."};
  std::string name = "forearm-force", out, robots = SKINWBC_ROBOTS_DIR, scenarios = SKINWBC_SCENARIOS_DIR;
  app.add_option(
         "scenario", name,
         "a scenario file, a scenario's name in --scenarios, or score-forearm-force / score-wall-push / score-switch-support (a hil run's truth)")
      ->capture_default_str();
  std::string mode = "direct", hil_run, get;
  bool dry_run = false;
  app.add_option("--mode", mode, "direct (one process) or hil (over vcan, in the User-Mode Linux bench)")
      ->capture_default_str()
      ->check(CLI::IsMember({"direct", "hil"}));
  app.add_option("--run", hil_run, "hil: the file's hil run (default: its first)");
  app.add_flag("--dry-run", dry_run, "hil: print the bench's command, do not run it");
  app.add_option("--get", get,
                 "print the file's value at a dotted key (hil.motors.watchdog_ms), or a metric's thesis.RUN.METRIC or max.RUN.METRIC, and exit");
  std::string check_hil;
  std::vector<std::string> results;
  bool update_baseline = false, check_bounds_only = false;
  app.add_option("--check-hil", check_hil, "check the hil metrics of this hil run against --results (a hil script's scoring); exit 1 if one fails");
  app.add_option("--results", results, "--check-hil: the run's results JSON; --update-baseline --mode hil: repeated runs' results JSON");
  app.add_flag("--update-baseline", update_baseline,
               "rewrite the file's baselines (baselines/NAME.yaml): direct, by running it; --mode hil, from --results of repeated runs");
  app.add_flag("--check-bounds", check_bounds_only,
               "check that every bound of the scenario files given (or in --scenarios) keeps to its baseline; exit 1 if not");
  double duration = 0;
  std::vector<std::string> only, scores;
  std::string law = "parallel";
  bool fixed_direction = false;
  app.add_flag(
      "--fixed-direction", fixed_direction,
      "forearm-force and score-forearm-force, parallel: f_d along the contact normal, not along the measured force (direct: its bounds are then not checked)");
  bool list = false;
  app.add_flag("--list", list, "list the scenario files in --scenarios and exit");
  app.add_option("--duration", duration, "direct: seconds per run, in place of the file's (its bounds are then not checked)")
      ->check(skinwbc::cli::non_negative);
  std::string truth;
  app.add_option("--truth", truth, "score-wall-push, score-switch-support: TRUTH_CSV@CYCLE (the cycle the controller's script started)");
  app.add_option("--only", only, "direct: only these runs of the file (its bounds are then not checked)")->delimiter(',');
  app.add_option("--score", scores, "score-forearm-force: KEY=TRUTH_CSV@CYCLE (the cycle the controller's force law started), repeated");
  app.add_option("--law", law, "score-forearm-force: the law the runs used")
      ->capture_default_str()
      ->check(CLI::IsMember({"feedforward", "parallel"}));
  app.add_option("--out", out, "direct: the directory for RESULTS.json (and .csv)")->check(CLI::ExistingDirectory);
  app.add_option("--robots", robots, "the robots' URDF and MJCF directory")->capture_default_str()->check(CLI::ExistingDirectory);
  app.add_option("--scenarios", scenarios, "the scenario files' directory")->capture_default_str()->check(CLI::ExistingDirectory);
  skinwbc::cli::require_finite(app);
  CLI11_PARSE(app, argc, argv);
  try {
    if (check_bounds_only) {
      std::vector<std::string> files = results;
      if (files.empty())
        for (const auto& e : std::filesystem::directory_iterator(scenarios))
          if (e.path().extension() == ".yaml") files.push_back(e.path().string());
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
    if (list) {
      std::vector<std::string> files;
      for (const auto& e : std::filesystem::directory_iterator(scenarios))
        if (e.path().extension() == ".yaml") files.push_back(e.path().string());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        const Scenario s = load_scenario(f);
        std::printf("%-16s %-24s %-8s %zu runs, %zu metrics%s\n", s.name.c_str(), s.section.c_str(), s.plant.c_str(), s.runs.size(), s.metrics.size(),
                    s.hil_runs.empty() ? "" : (", hil: " + std::to_string(s.hil_runs.size()) + " runs").c_str());
      }
      return 0;
    }
    if (name == "score-forearm-force") {
      if (scores.empty()) throw std::runtime_error("score-forearm-force needs --score KEY=TRUTH_CSV@CYCLE");
      const bool parallel = law == "parallel";
      std::string js = "{";
      std::printf("%-10s %14s %14s %8s\n", "hil run", "force err (N)", "pos err (cm)", "rows");
      for (const auto& sc : scores) {
        const auto eq = sc.find('='), at = sc.rfind('@');
        if (eq == std::string::npos || at == std::string::npos || at < eq)
          throw std::runtime_error("--score " + sc + ": expected KEY=TRUTH_CSV@CYCLE");
        const std::string key = sc.substr(0, eq), file = sc.substr(eq + 1, at - eq - 1);
        const double t0 = std::stod(sc.substr(at + 1)) * 1e-3;  // lock step: the plant has made CYCLE 1 ms steps by then
        std::ifstream in(file);
        if (!in) throw std::runtime_error(file + ": cannot read");
        std::string line;
        std::getline(in, line);
        if (line.find("fx_forearm") == std::string::npos) throw std::runtime_error(file + ": not a forearm-force truth CSV (no fx_forearm column)");
        std::vector<ForearmTruthRow> rows;
        while (std::getline(in, line)) {
          std::vector<double> c;
          std::size_t p = 0;
          while (p <= line.size()) {
            const auto e = line.find(',', p);
            c.push_back(std::stod(line.substr(p, e == std::string::npos ? std::string::npos : e - p)));
            if (e == std::string::npos) break;
            p = e + 1;
          }
          if (c.size() < 16) throw std::runtime_error(file + ": a row with " + std::to_string(c.size()) + " columns, expected 16");
          if (c[0] < t0 - 1e-9) continue;
          rows.push_back({c[0] - t0, {c[10], c[11], c[12]}, {c[13], c[14], c[15]}});
        }
        const ForearmScore r = score_forearm_force(rows, parallel, 0.05, 8, 0, fixed_direction);
        if (r.rows == 0) throw std::runtime_error(file + ": no rows 1 s or more after the law started");
        std::printf("%-10s %14.3f %14.3f %8d\n", key.c_str(), r.force_error_N, r.position_error_cm, r.rows);
        js += (js.size() > 1 ? ", " : "") + std::string("\"") + key + "\": {\"force_error_N\": " + std::to_string(r.force_error_N) +
              ", \"position_error_cm\": " + std::to_string(r.position_error_cm) + ", \"seconds\": " + std::to_string(rows.back().t) + "}";
      }
      js += "}\n";
      if (!out.empty()) {
        std::ofstream f(out + "/forearm-force-hil.json");
        f << js;
        if (!f) throw std::runtime_error(out + ": write failed");
        std::fprintf(stderr, "wrote %s/forearm-force-hil.json\n", out.c_str());
      }
      return 0;
    }
    if (name == "score-wall-push" || name == "score-switch-support") {
      const bool wall = name == "score-wall-push";
      const auto at = truth.rfind('@');
      if (at == std::string::npos) throw std::runtime_error(name + " needs --truth TRUTH_CSV@CYCLE");
      const std::string file = truth.substr(0, at);
      const double t0 = std::stod(truth.substr(at + 1)) * 1e-3;  // lock step: the plant has made CYCLE 1 ms steps by then
      std::ifstream in(file);
      if (!in) throw std::runtime_error(file + ": cannot read");
      std::string line;
      std::getline(in, line);
      const char* column = wall ? "f_wall_y" : "f_r_sole_z";
      if (line.find(column) == std::string::npos)
        throw std::runtime_error(file + ": not a " + (wall ? "wall-push" : "switch-support (scene stand)") + " truth CSV (no " + column + " column)");
      std::vector<WallPushTruthRow> rows;
      while (std::getline(in, line)) {
        double c[6];
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &c[0], &c[1], &c[2], &c[3], &c[4], &c[5]) != 6)
          throw std::runtime_error(file + ": a row that is not 6 numbers: " + line);
        if (c[0] < t0 - 1e-9) continue;
        rows.push_back({c[0] - t0, model::Vector3(c[1], c[2], c[3]), c[4]});
      }
      if (rows.empty()) throw std::runtime_error(file + ": no rows after the script started");
      if (!wall) {
        const SwitchSupportScore r = score_switch_support(rows);
        std::printf(
            "switch-support hil: COM RMSE %.4f mm, right sole %.2f N at the release, %.2f N released, %.2f N engaged, over %.2f s (%d rows); thesis COM 3 mm\n",
            r.com_rmse_mm, r.force_at_release_N, r.force_released_N, r.force_engaged_N, rows.back().t, r.rows);
        if (!out.empty()) {
          std::ofstream js(out + "/switch-support-hil.json");
          js << "{\"com_rmse_mm\": " << r.com_rmse_mm << ", \"force_at_release_N\": " << r.force_at_release_N
             << ", \"force_released_N\": " << r.force_released_N << ", \"force_engaged_N\": " << r.force_engaged_N
             << ", \"seconds\": " << rows.back().t << "}\n";
          if (!js) throw std::runtime_error(out + ": write failed");
          std::fprintf(stderr, "wrote %s/switch-support-hil.json\n", out.c_str());
          // Fig. 6.7 style: the right sole's force through the release and the engage; the COM over the left sole.
          PlotSeries f{"right sole (hil)", "#1f77b4", {}, {}}, c{"COM y (hil)", "#1f77b4", {}, {}}, cr{"reference", "#ff7f0e", {}, {}};
          for (const auto& t : r.trace)
            f.x.push_back(t[0]), f.y.push_back(t[1]), c.x.push_back(t[0]), c.y.push_back(1e3 * t[2]), cr.x.push_back(t[0]),
                cr.y.push_back(1e3 * t[3]);
          write_svg_plot(out + "/switch-support-hil-force.svg", "switch-support over vcan: the ground's force on the right sole", "t (s)", "f_z (N)",
                         {f});
          write_svg_plot(out + "/switch-support-hil-com.svg", "switch-support over vcan: the COM towards the left sole", "t (s)", "COM y (mm)",
                         {c, cr});
          std::fprintf(stderr, "wrote %s/switch-support-hil-force.svg and switch-support-hil-com.svg\n", out.c_str());
        }
        return 0;
      }
      const WallPushScore r = score_wall_push(rows);
      std::printf("wall-push hil: force RMSE %.4f N, COM RMSE %.4f mm, final force %.3f N, over %.2f s (%d rows); thesis 0.01 N, 0.6 mm\n",
                  r.force_rmse_N, r.com_rmse_mm, r.final_force_N, rows.back().t, r.rows);
      if (!out.empty()) {
        std::ofstream js(out + "/wall-push-hil.json");
        js << "{\"force_rmse_N\": " << r.force_rmse_N << ", \"com_rmse_mm\": " << r.com_rmse_mm << ", \"final_force_N\": " << r.final_force_N
           << ", \"seconds\": " << rows.back().t << "}\n";
        if (!js) throw std::runtime_error(out + ": write failed");
        std::fprintf(stderr, "wrote %s/wall-push-hil.json\n", out.c_str());
        // Fig. 6.5-6.6 style: the hand's force and the COM against their references.
        PlotSeries f{"force (hil)", "#1f77b4", {}, {}}, fr{"reference", "#ff7f0e", {}, {}}, c{"COM y (hil)", "#1f77b4", {}, {}},
            cr{"reference", "#ff7f0e", {}, {}};
        for (const auto& t : r.trace) {
          f.x.push_back(t[0]), f.y.push_back(t[1]), fr.x.push_back(t[0]), fr.y.push_back(t[2]);
          c.x.push_back(t[0]), c.y.push_back(1e3 * t[3]), cr.x.push_back(t[0]), cr.y.push_back(1e3 * t[4]);
        }
        write_svg_plot(out + "/wall-push-hil-force.svg", "wall-push over vcan: the hand's force on the wall", "t (s)", "f_y (N)", {f, fr});
        write_svg_plot(out + "/wall-push-hil-com.svg", "wall-push over vcan: the COM towards the wall", "t (s)", "COM y (mm)", {c, cr});
        std::fprintf(stderr, "wrote %s/wall-push-hil-force.svg and wall-push-hil-com.svg\n", out.c_str());
      }
      return 0;
    }
    // A scenario file: by path, or by name from the scenarios directory.
    std::string file = name;
    if (file.find('/') == std::string::npos && file.find(".yaml") == std::string::npos) file = scenarios + "/" + name + ".yaml";
    if (!std::filesystem::is_regular_file(file)) {
      std::string known;
      for (const auto& e : std::filesystem::directory_iterator(scenarios))
        if (e.path().extension() == ".yaml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
      throw std::runtime_error(file + ": no such scenario file (" + scenarios + " has " + known + ")");
    }
    Scenario sc = load_scenario(file);
    if (!get.empty()) {
      // thesis.RUN.METRIC and max.RUN.METRIC: a metric's figures; anything else: the file's value.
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
    if (fixed_direction && mode == "direct") sc.options["fixed_direction"] = 1;  // as a hil run's law (control.force_law.direction: normal)
    ScenarioBaselines base = load_baselines(sc);
    if (!check_hil.empty()) {
      sc.hil_run(check_hil);  // a known run
      if (results.size() != 1) throw ScenarioError("--check-hil: one --results file");
      std::vector<ScenarioMetric> specs;
      for (const auto& m : sc.hil_metrics)
        if (m.key.rfind(check_hil + ".", 0) == 0) specs.push_back(m);
      if (specs.empty()) throw ScenarioError(file + ": hil run " + check_hil + " has no hil.metrics");
      const auto checks = check_metrics(sc, specs, read_metrics_json(results[0]));
      const int failed = print_checks(checks, base.hil);
      std::printf("%s over vcan, run %s: %zu metrics, %d failed\n", sc.name.c_str(), check_hil.c_str(), checks.size(), failed);
      return failed ? 1 : 0;
    }
    if (update_baseline && mode == "hil") {
      std::vector<ScenarioMetrics> runs;
      for (const auto& f : results) runs.push_back(read_metrics_json(f));
      if (runs.empty()) throw ScenarioError("--update-baseline --mode hil: give the repeated runs' --results");
      for (const auto& [k, b] : hil_baselines(sc, runs)) base.hil[k] = b;
      base.commit = git_commit(), base.date = today();
      write_baselines(sc, base);
      std::printf("wrote %s (hil, from %zu results files)\n", baselines_path(sc).c_str(), runs.size());
      return 0;
    }
    if (mode == "hil") return run_hil(sc, hil_run, dry_run);
    DirectOptions o;
    o.robots_dir = robots;
    o.duration_s = duration > 0 ? duration : -1;
    o.only = only;
    const DirectResult r = run_direct(sc, o);
    // The table: each metric beside the thesis's, and its bound.
    char runs_for[48] = "";
    if (o.duration_s > 0) std::snprintf(runs_for, sizeof runs_for, ", %g s a run", o.duration_s);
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
    int failed = 0;
    const bool as_written = only.empty() && duration <= 0 && !fixed_direction;
    if (as_written) {
      failed = print_checks(check_metrics(sc, r.metrics), base.direct);
      std::printf("%s: %zu metrics, %d failed\n", sc.name.c_str(), sc.metrics.size(), failed);
      if (update_baseline) {
        base.direct.clear();
        for (const auto& m : sc.metrics)
          for (const std::string& k : {m.key, m.below})
            if (!k.empty()) base.direct[k].value = r.metrics.at(k.substr(0, k.find('.'))).at(k.substr(k.find('.') + 1));
        base.commit = git_commit(), base.date = today();
        write_baselines(sc, base);
        std::printf("wrote %s\n", baselines_path(sc).c_str());
      }
    } else {
      if (update_baseline) throw ScenarioError("--update-baseline: run the file as written (no --only, --duration or --fixed-direction)");
      std::printf("(not the runs as the file has them: its bounds are not checked)\n");
    }
    if (!out.empty()) {
      const std::string base = out + "/" + sc.results;
      std::ofstream js(base + ".json");
      js << metrics_json(r.metrics);
      if (!js) throw std::runtime_error(base + ".json: write failed");
      std::fprintf(stderr, "wrote %s.json\n", base.c_str());
      if (!r.traces.empty()) write_forearm_force_files(out, r);
    }
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-scenario: %s\n", e.what());
    return 1;
  }
  return 0;
}
