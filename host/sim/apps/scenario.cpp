// skinwbc-scenario: the thesis's experiments end to end on the MuJoCo plant (direct mode: the
// host library and MuJoCo in one process). Prints each metric beside the thesis's and writes
// OUT/NAME.json and OUT/NAME.csv. `score-forearm-force` scores hil runs from the simulator's truth
// CSV the same way (OUT/forearm-force-hil.json), `score-wall-push` a wall-push run's (OUT/wall-push-hil.json).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/svg_plot.hpp"

using namespace skinwbc;
using namespace skinwbc::sim;

int main(int argc, char** argv) {
  CLI::App app{"Run a scenario in direct mode (our controller and estimators, MuJoCo as the robot)."};
  std::string name = "forearm-force", out, robots = SKINWBC_ROBOTS_DIR;
  app.add_option("scenario", name, "the scenario, or score-forearm-force (a hil run's truth)")
      ->capture_default_str()
      ->check(CLI::IsMember({"forearm-force", "wall-push", "score-forearm-force", "score-wall-push"}));
  double duration = 0;
  std::vector<std::string> only, scores;
  std::string law = "parallel";
  double force_cutoff = 0, k_f = 0.5, k_i = 0.02;
  bool fixed_direction = false;
  app.add_option("--k-f", k_f, "forearm-force, parallel: the force gain k_f")->capture_default_str();
  app.add_option("--k-i", k_i, "forearm-force, parallel: the force integral gain k_i")->capture_default_str();
  app.add_flag("--fixed-direction", fixed_direction, "forearm-force and score-forearm-force, parallel: f_d along the contact normal, not along the measured force");
  app.add_option("--force-cutoff-hz", force_cutoff, "forearm-force: low-pass the measured force (an F/T path; 0: none)")->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration, "forearm-force: seconds per run (0: 6 s feedforward, 16 s parallel); wall-push: seconds (0: 9 s)")->check(CLI::NonNegativeNumber);
  std::string truth;
  app.add_option("--truth", truth, "score-wall-push: TRUTH_CSV@CYCLE (the cycle the controller's script started)");
  bool eq_only = false;
  app.add_flag("--no-qp", eq_only, "wall-push: the equality law only (not also with the QP)");
  app.add_option("--only", only, "forearm-force: only these runs (feedforward_skin, feedforward_no_skin, skin, no_skin)")->delimiter(',');
  app.add_option("--score", scores, "score-forearm-force: KEY=TRUTH_CSV@CYCLE (the cycle the controller's force law started), repeated");
  app.add_option("--law", law, "score-forearm-force: the law the runs used")->capture_default_str()->check(CLI::IsMember({"feedforward", "parallel"}));
  app.add_option("--out", out, "directory for NAME.json and NAME.csv")->check(CLI::ExistingDirectory);
  app.add_option("--robots", robots, "the robots' URDF and MJCF directory")->capture_default_str()->check(CLI::ExistingDirectory);
  CLI11_PARSE(app, argc, argv);
  try {
    if (name == "score-forearm-force") {
      if (scores.empty()) throw std::runtime_error("score-forearm-force needs --score KEY=TRUTH_CSV@CYCLE");
      const bool parallel = law == "parallel";
      std::string js = "{";
      std::printf("%-10s %14s %14s %8s\n", "hil run", "force err (N)", "pos err (cm)", "rows");
      for (const auto& sc : scores) {
        const auto eq = sc.find('='), at = sc.rfind('@');
        if (eq == std::string::npos || at == std::string::npos || at < eq) throw std::runtime_error("--score " + sc + ": expected KEY=TRUTH_CSV@CYCLE");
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
    if (name == "score-wall-push") {
      const auto at = truth.rfind('@');
      if (at == std::string::npos) throw std::runtime_error("score-wall-push needs --truth TRUTH_CSV@CYCLE");
      const std::string file = truth.substr(0, at);
      const double t0 = std::stod(truth.substr(at + 1)) * 1e-3;  // lock step: the plant has made CYCLE 1 ms steps by then
      std::ifstream in(file);
      if (!in) throw std::runtime_error(file + ": cannot read");
      std::string line;
      std::getline(in, line);
      if (line.find("f_wall_y") == std::string::npos) throw std::runtime_error(file + ": not a wall-push truth CSV (no f_wall_y column)");
      std::vector<WallPushTruthRow> rows;
      while (std::getline(in, line)) {
        double c[6];
        if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &c[0], &c[1], &c[2], &c[3], &c[4], &c[5]) != 6)
          throw std::runtime_error(file + ": a row that is not 6 numbers: " + line);
        if (c[0] < t0 - 1e-9) continue;
        rows.push_back({c[0] - t0, model::Vector3(c[1], c[2], c[3]), c[4]});
      }
      if (rows.empty()) throw std::runtime_error(file + ": no rows after the script started");
      const WallPushScore r = score_wall_push(rows);
      std::printf("wall-push hil: force RMSE %.4f N, COM RMSE %.4f mm, final force %.3f N, over %.2f s (%d rows); thesis 0.01 N, 0.6 mm\n", r.force_rmse_N,
                  r.com_rmse_mm, r.final_force_N, rows.back().t, r.rows);
      if (!out.empty()) {
        std::ofstream js(out + "/wall-push-hil.json");
        js << "{\"force_rmse_N\": " << r.force_rmse_N << ", \"com_rmse_mm\": " << r.com_rmse_mm << ", \"final_force_N\": " << r.final_force_N
           << ", \"seconds\": " << rows.back().t << "}\n";
        if (!js) throw std::runtime_error(out + ": write failed");
        std::fprintf(stderr, "wrote %s/wall-push-hil.json\n", out.c_str());
        // Fig. 6.5-6.6 style: the hand's force and the COM against their references.
        PlotSeries f{"force (hil)", "#1f77b4", {}, {}}, fr{"reference", "#ff7f0e", {}, {}}, c{"COM y (hil)", "#1f77b4", {}, {}}, cr{"reference", "#ff7f0e", {}, {}};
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
    if (name == "wall-push") {
      model::UrdfOptions uo;
      uo.floating_base = true;
      const model::Model m = model::model_from_urdf_file(robots + "/humanoid23.urdf", uo);
      std::map<std::string, double> mt;
      for (const bool qp : {false, true}) {
        if (qp && eq_only) break;
        std::fprintf(stderr, "running wall-push on MuJoCo%s ...\n", qp ? " with the QP" : "");
        control::FloatingOptions o;
        o.inequalities = qp;
        o.duration_s = duration;
        const auto r = run_wall_push_mujoco(m, robots + "/humanoid23_floating.xml", o);
        if (!r.finite || r.fell) throw std::runtime_error("wall-push: the robot fell or the simulation diverged");
        for (const auto& [k, v] : r.metrics) mt[(qp ? "qp_" : "") + k] = v;
      }
      if (eq_only)
        std::printf("wall-push on MuJoCo: force RMSE %.4f N, COM RMSE %.4f mm; thesis 0.01 N, 0.6 mm\n", mt["force_rmse_N"], mt["com_rmse_mm"]);
      else
        std::printf("wall-push on MuJoCo: force RMSE %.4f N (QP %.4f), COM RMSE %.4f mm (QP %.4f); thesis 0.01 N, 0.6 mm\n", mt["force_rmse_N"],
                    mt["qp_force_rmse_N"], mt["com_rmse_mm"], mt["qp_com_rmse_mm"]);
      if (!out.empty()) {
        std::ofstream js(out + "/wall-push-mujoco.json");
        js << "{";
        bool first = true;
        for (const auto& [k, v] : mt) js << (first ? "" : ", ") << "\"" << k << "\": " << v, first = false;
        js << "}\n";
        if (!js) throw std::runtime_error(out + ": write failed");
        std::fprintf(stderr, "wrote %s/wall-push-mujoco.json\n", out.c_str());
      }
      return 0;
    }
    const model::Model m = model::model_from_urdf_file(robots + "/humanoid23.urdf");
    struct Run {
      const char* key;
      ForearmForceOptions::Mode mode;
      bool skin;
      ForearmForceResult r;
    };
    std::vector<Run> runs = {{"feedforward_skin", ForearmForceOptions::Mode::feedforward, true, {}},
                             {"feedforward_no_skin", ForearmForceOptions::Mode::feedforward, false, {}},
                             {"skin", ForearmForceOptions::Mode::parallel, true, {}},
                             {"no_skin", ForearmForceOptions::Mode::parallel, false, {}}};
    if (!only.empty()) {
      std::vector<Run> kept;
      for (const auto& k : only) {
        auto it = std::find_if(runs.begin(), runs.end(), [&](const Run& r) { return k == r.key; });
        if (it == runs.end()) throw std::runtime_error("--only " + k + ": no such run (feedforward_skin, feedforward_no_skin, skin, no_skin)");
        kept.push_back(*it);
      }
      runs = kept;
    }
    for (auto& run : runs) {
      std::fprintf(stderr, "running forearm-force %s ...\n", run.key);
      ForearmForceOptions o;
      o.duration = duration;
      o.force_cutoff_hz = force_cutoff;
      o.k_f = k_f, o.k_i = k_i, o.fixed_direction = fixed_direction;
      o.mode = run.mode;
      o.use_skin = run.skin;
      o.twin = robots + "/humanoid23.xml";
      run.r = run_forearm_force(m, o);
      if (!run.r.finite) throw std::runtime_error(std::string(run.key) + ": the simulation diverged");
    }
    std::printf("%-20s %14s %14s %16s %12s %14s\n", "forearm-force", "force err (N)", "pos err (cm)", "localisation (mm)", "mean |f| (N)",
                "max |dq| (deg)");
    for (const auto& run : runs)
      std::printf("%-20s %14.3f %14.3f %16.1f %12.2f %14.1f\n", run.key, run.r.force_error_N, run.r.position_error_cm, run.r.localisation_error_mm,
                  run.r.mean_force_N, run.r.max_joint_travel_deg);
    std::printf("thesis: feedforward 1.7 N with skin, 4 N without; parallel 1.1 N / 1.5 cm with skin, 1.4 N / 2.3 cm without\n");
    if (!out.empty()) {
      std::ofstream js(out + "/forearm-force.json");
      js << "{";
      for (std::size_t i = 0; i < runs.size(); ++i)
        js << (i ? ", " : "") << "\"" << runs[i].key << "\": {\"force_error_N\": " << runs[i].r.force_error_N
           << ", \"position_error_cm\": " << runs[i].r.position_error_cm << ", \"localisation_error_mm\": " << runs[i].r.localisation_error_mm << "}";
      js << "}\n";
      std::ofstream cs(out + "/forearm-force.csv");
      cs << "run,t,force_N,force_ref_N,position_error_m,localisation_error_m\n";
      for (const auto& run : runs)
        for (const auto& row : run.r.trace) cs << run.key << ',' << row[0] << ',' << row[1] << ',' << row[2] << ',' << row[3] << ',' << row[4] << '\n';
      if (!js || !cs) throw std::runtime_error(out + ": write failed");
      // Fig. 4.4-4.6: the contact force against time, with the skin and with the end-effector assumed.
      auto series = [&](const char* key, int col, const char* label, const char* color) {
        PlotSeries p{label, color, {}, {}};
        for (const auto& run : runs)
          if (std::string(run.key) == key)
            for (const auto& row : run.r.trace) p.x.push_back(row[0]), p.y.push_back(col == 3 ? 100 * row[3] : row[static_cast<std::size_t>(col)]);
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
      std::fprintf(stderr, "wrote %s/forearm-force.json (.csv)", out.c_str());
      for (const auto& p : plots) std::fprintf(stderr, ", %s", p.c_str());
      std::fprintf(stderr, "\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-scenario: %s\n", e.what());
    return 1;
  }
  return 0;
}
