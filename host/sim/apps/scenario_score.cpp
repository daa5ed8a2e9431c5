// skinwbc-scenario's scoring of a hil run from the simulator's truth CSV: score-forearm-force,
// score-wall-push, score-switch-support and score-balance, each scored as direct mode scores it.
#include "scenario_score.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/svg_plot.hpp"

namespace skinwbc::scenario_app {
namespace {

using namespace skinwbc::sim;

// CSV@CYCLE: the file and the time the controller's law or script started (lock step: the plant
// has made CYCLE 1 ms steps by then).
struct TruthSpec {
  std::string file;
  double t0 = 0;
};
TruthSpec truth_spec(const std::string& spec, std::size_t from, const std::string& usage) {
  const auto at = spec.rfind('@');
  if (at == std::string::npos || at < from) throw std::runtime_error(usage);
  return {spec.substr(from, at - from), std::stod(spec.substr(at + 1)) * 1e-3};
}

std::ifstream open_truth(const std::string& file, const char* column, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line.find(column) == std::string::npos) throw std::runtime_error(file + ": not a " + what + " truth CSV (no " + column + " column)");
  return in;
}

std::vector<ForearmTruthRow> read_forearm_truth(const TruthSpec& s) {
  std::ifstream in = open_truth(s.file, "fx_forearm", "forearm-force");
  std::vector<ForearmTruthRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> c;
    std::size_t p = 0;
    while (p <= line.size()) {
      const auto e = line.find(',', p);
      c.push_back(std::stod(line.substr(p, e == std::string::npos ? std::string::npos : e - p)));
      if (e == std::string::npos) break;
      p = e + 1;
    }
    if (c.size() < 16) throw std::runtime_error(s.file + ": a row with " + std::to_string(c.size()) + " columns, expected 16");
    if (c[0] < s.t0 - 1e-9) continue;
    rows.push_back({c[0] - s.t0, {c[10], c[11], c[12]}, {c[13], c[14], c[15]}});
  }
  return rows;
}

std::vector<WallPushTruthRow> read_floating_truth(const TruthSpec& s, bool wall) {
  std::ifstream in = open_truth(s.file, wall ? "f_wall_y" : "f_r_sole_z", wall ? "wall-push" : "standing (scene stand)");
  std::vector<WallPushTruthRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    double c[6];
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &c[0], &c[1], &c[2], &c[3], &c[4], &c[5]) != 6)
      throw std::runtime_error(s.file + ": a row that is not 6 numbers: " + line);
    if (c[0] < s.t0 - 1e-9) continue;
    rows.push_back({c[0] - s.t0, model::Vector3(c[1], c[2], c[3]), c[4]});
  }
  if (rows.empty()) throw std::runtime_error(s.file + ": no rows after the script started");
  return rows;
}

// As an ostream prints it (6 significant digits).
std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

void write_json(const std::string& path, const std::string& js) {
  std::ofstream f(path);
  f << js;
  if (!f) throw std::runtime_error(path + ": write failed");
  std::fprintf(stderr, "wrote %s\n", path.c_str());
}

int score_switch_support(const std::vector<WallPushTruthRow>& rows, const std::string& out) {
  const SwitchSupportScore r = sim::score_switch_support(rows);
  std::printf("switch-support hil: COM RMSE %.4f mm, right sole %.2f N at the release, %.2f N released, %.2f N engaged, over %.2f s (%d rows)\n",
              r.com_rmse_mm, r.force_at_release_N, r.force_released_N, r.force_engaged_N, rows.back().t, r.rows);
  if (out.empty()) return 0;
  write_json(out + "/switch-support-hil.json", "{\"com_rmse_mm\": " + num(r.com_rmse_mm) + ", \"force_at_release_N\": " + num(r.force_at_release_N) +
                                                   ", \"force_released_N\": " + num(r.force_released_N) + ", \"force_engaged_N\": " +
                                                   num(r.force_engaged_N) + ", \"seconds\": " + num(rows.back().t) + "}\n");
  // Fig. 6.7 style: the right sole's force through the release and the engage; the COM over the left sole.
  PlotSeries f{"right sole (hil)", "#1f77b4", {}, {}}, c{"COM y (hil)", "#1f77b4", {}, {}}, cr{"reference", "#ff7f0e", {}, {}};
  for (const auto& t : r.trace)
    f.x.push_back(t[0]), f.y.push_back(t[1]), c.x.push_back(t[0]), c.y.push_back(1e3 * t[2]), cr.x.push_back(t[0]), cr.y.push_back(1e3 * t[3]);
  write_svg_plot(out + "/switch-support-hil-force.svg", "switch-support over vcan: the ground's force on the right sole", "t (s)", "f_z (N)", {f});
  write_svg_plot(out + "/switch-support-hil-com.svg", "switch-support over vcan: the COM towards the left sole", "t (s)", "COM y (mm)", {c, cr});
  std::fprintf(stderr, "wrote %s/switch-support-hil-force.svg and switch-support-hil-com.svg\n", out.c_str());
  return 0;
}

int score_balance(const std::vector<WallPushTruthRow>& rows, char axis, double swing_m, const std::string& out) {
  const BalanceScore r = sim::score_balance(rows, axis, swing_m);
  std::printf("balance hil: COM RMSE %.4f mm, the swing along %c (%s), over %.2f s (%d rows)\n", r.com_rmse_mm, axis,
              swing_m > 0 ? (num(1e3 * swing_m) + " mm").c_str() : "the thesis's", rows.back().t, r.rows);
  if (out.empty()) return 0;
  write_json(out + "/balance-hil.json", "{\"com_rmse_mm\": " + num(r.com_rmse_mm) + ", \"seconds\": " + num(rows.back().t) + "}\n");
  // Fig. 6.2 style: the COM against its reference along the swing.
  PlotSeries c{std::string("COM ") + axis + " (hil)", "#1f77b4", {}, {}}, cr{"reference", "#ff7f0e", {}, {}};
  for (const auto& t : r.trace) c.x.push_back(t[0]), c.y.push_back(1e3 * t[1]), cr.x.push_back(t[0]), cr.y.push_back(1e3 * t[2]);
  write_svg_plot(out + "/balance-hil-com.svg", "balance over vcan: the COM's swing", "t (s)", std::string("COM ") + axis + " (mm)", {c, cr});
  std::fprintf(stderr, "wrote %s/balance-hil-com.svg\n", out.c_str());
  return 0;
}

int score_wall_push(const std::vector<WallPushTruthRow>& rows, const std::string& out) {
  const WallPushScore r = sim::score_wall_push(rows);
  std::printf("wall-push hil: force RMSE %.4f N, COM RMSE %.4f mm, final force %.3f N, over %.2f s (%d rows)\n", r.force_rmse_N, r.com_rmse_mm,
              r.final_force_N, rows.back().t, r.rows);
  if (out.empty()) return 0;
  write_json(out + "/wall-push-hil.json", "{\"force_rmse_N\": " + num(r.force_rmse_N) + ", \"com_rmse_mm\": " + num(r.com_rmse_mm) +
                                              ", \"final_force_N\": " + num(r.final_force_N) + ", \"seconds\": " + num(rows.back().t) + "}\n");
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
  return 0;
}

}  // namespace

int score_forearm_force(const std::vector<std::string>& scores, bool parallel, bool fixed_direction, const std::string& out,
                        const std::vector<double>& push_axis) {
  if (scores.empty()) throw std::runtime_error("score-forearm-force needs --score KEY=TRUTH_CSV@CYCLE");
  if (push_axis.size() != 3) throw std::runtime_error("--push-axis: 3 numbers (X,Y,Z), not " + std::to_string(push_axis.size()));
  const Vector3 push(push_axis[0], push_axis[1], push_axis[2]);
  if (!(push.norm() > 0.5 && push.norm() < 1.5)) throw std::runtime_error("--push-axis: a unit vector (its norm is " + num(push.norm()) + ")");
  std::string js = "{";
  std::printf("%-10s %14s %14s %8s\n", "hil run", "force err (N)", "pos err (cm)", "rows");
  for (const auto& sc : scores) {
    const auto eq = sc.find('=');
    const std::string usage = "--score " + sc + ": expected KEY=TRUTH_CSV@CYCLE";
    if (eq == std::string::npos) throw std::runtime_error(usage);
    const TruthSpec spec = truth_spec(sc, eq + 1, usage);
    const std::string key = sc.substr(0, eq);
    const std::vector<ForearmTruthRow> rows = read_forearm_truth(spec);
    const ForearmScore r = sim::score_forearm_force(rows, parallel, 0.05, 8, 0, fixed_direction, push);
    if (r.rows == 0) throw std::runtime_error(spec.file + ": no rows 1 s or more after the law started");
    std::printf("%-10s %14.3f %14.3f %8d\n", key.c_str(), r.force_error_N, r.position_error_cm, r.rows);
    js += (js.size() > 1 ? ", " : "") + std::string("\"") + key + "\": {\"force_error_N\": " + std::to_string(r.force_error_N) +
          ", \"position_error_cm\": " + std::to_string(r.position_error_cm) + ", \"seconds\": " + std::to_string(rows.back().t) + "}";
  }
  if (!out.empty()) write_json(out + "/forearm-force-hil.json", js + "}\n");
  return 0;
}

int score_floating(const std::string& name, const std::string& truth, const std::string& out, char axis, double swing_m) {
  const bool wall = name == "score-wall-push";
  const TruthSpec spec = truth_spec(truth, 0, name + " needs --truth TRUTH_CSV@CYCLE");
  const std::vector<WallPushTruthRow> rows = read_floating_truth(spec, wall);
  if (wall) return score_wall_push(rows, out);
  return name == "score-balance" ? score_balance(rows, axis, swing_m, out) : score_switch_support(rows, out);
}

}  // namespace skinwbc::scenario_app
