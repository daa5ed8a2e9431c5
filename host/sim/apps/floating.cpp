// skinwbc-floating-tests: the thesis's chapter 6 tests (balance, squat, wall-push, switch-support)
// on the floating-base 23-DoF humanoid; prints each beside the thesis and writes
// OUT/NAME.json and OUT/NAME.csv (the COM and force traces every 10 ms), and plots in the style of
// Fig. 6.2-6.7: OUT/NAME-com.svg (the COM against its reference) and, where a force is controlled,
// OUT/NAME-force.svg.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"

#include "skinwbc/control/percentile.hpp"
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/svg_plot.hpp"  // header only: our SVG writer

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests

namespace {
void write(const std::string& dir, const std::string& name, const std::map<std::string, double>& metrics, const FloatingResult& r) {
  if (dir.empty()) return;
  std::ofstream js(dir + "/" + name + ".json");
  js << "{";
  bool first = true;
  for (const auto& [k, v] : metrics) js << (first ? "" : ", ") << "\"" << k << "\": " << v, first = false;
  js << "}\n";
  std::ofstream cs(dir + "/" + name + ".csv");
  cs << "t,com_x,com_y,com_z,com_ref_x,com_ref_y,com_ref_z,force_N,force_ref_N\n";
  for (const auto& row : r.trace) {
    for (std::size_t i = 0; i < row.size(); ++i) cs << (i ? "," : "") << row[i];
    cs << '\n';
  }
  if (!js || !cs) throw std::runtime_error(dir + "/" + name + ": write failed");
  // The COM along the test's axis (the squat's z, the others' y), and the force where there is one.
  const std::size_t axis = name == "squat" ? 3 : 2;
  const char* label = name == "squat" ? "COM z (mm)" : "COM y (mm)";
  sim::PlotSeries c{"COM", "#1f77b4", {}, {}}, cr{"reference", "#ff7f0e", {}, {}}, f{"force", "#1f77b4", {}, {}}, fr{"reference", "#ff7f0e", {}, {}};
  for (const auto& row : r.trace) {
    c.x.push_back(row[0]), c.y.push_back(1e3 * row[axis]), cr.x.push_back(row[0]), cr.y.push_back(1e3 * row[axis + 3]);
    f.x.push_back(row[0]), f.y.push_back(row[7]), fr.x.push_back(row[0]), fr.y.push_back(row[8]);
  }
  sim::write_svg_plot(dir + "/" + name + "-com.svg", name + ": the COM and its reference", "t (s)", label, {c, cr});
  if (name == "wall-push" || name == "switch-support")
    sim::write_svg_plot(dir + "/" + name + "-force.svg",
                        name + (name == "wall-push" ? ": the hand's force on the wall" : ": the right sole's normal force"), "t (s)", "f (N)",
                        {f, fr});
  std::fprintf(stderr, "wrote %s/%s.json (.csv, -com.svg%s)\n", dir.c_str(), name.c_str(),
               name == "wall-push" || name == "switch-support" ? ", -force.svg" : "");
}
void print(const char* name, const std::map<std::string, double>& metrics, const char* thesis, const FloatingResult& r) {
  std::printf("%-15s", name);
  for (const auto& [k, v] : metrics) std::printf(" %s %.4g", k.c_str(), v);
  std::printf("%s\n%-15s thesis: %s\n", r.fell ? "  (FELL)" : !r.finite ? "  (diverged)" : "", "", thesis);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reproduce the thesis's chapter 6 tests on the floating-base humanoid (spring-damper ground contacts)."};
  std::vector<std::string> tests = {"balance", "squat", "wall-push", "switch-support"};
  std::string out, urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  app.add_option("--test", tests, "which tests")->capture_default_str()->check(CLI::IsMember({"balance", "squat", "wall-push", "switch-support"}));
  app.add_option("--out", out, "directory for NAME.json and NAME.csv")->check(CLI::ExistingDirectory);
  app.add_option("--urdf", urdf)->capture_default_str()->check(CLI::ExistingFile);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    model::UrdfOptions uo;
    uo.floating_base = true;
    const model::Model m = model::model_from_urdf_file(urdf, uo);
    bool ok = true;
    for (const auto& t : tests) {
      std::fprintf(stderr, "running %s ...\n", t.c_str());
      FloatingOptions o;
      o.stance = stance_for(urdf);  // ROBOT.stance.yaml beside the URDF
      if (t == "balance") {
        o.swing_axis = 'y';
        const FloatingResult side = run_balance(m, o);
        o.swing_axis = 'x';
        const FloatingResult back = run_balance(m, o);
        std::map<std::string, double> mt{{"com_rmse_mm", std::max(side.metrics.at("com_rmse_mm"), back.metrics.at("com_rmse_mm"))},
                                         {"side_swing_com_rmse_mm", side.metrics.at("com_rmse_mm")},
                                         {"back_forth_com_rmse_mm", back.metrics.at("com_rmse_mm")}};
        print("balance", mt, "COM RMSE about 0.03 mm (both subtests)", side);
        write(out, t, mt, side);
        ok = ok && side.finite && back.finite && !side.fell && !back.fell;
      } else if (t == "squat") {
        const FloatingResult r = run_squat(m, o);
        print("squat", r.metrics, "COM xy RMSE 0.03 mm, COM z 0.34 mm", r);
        write(out, t, r.metrics, r);
        ok = ok && r.finite && !r.fell;
      } else if (t == "wall-push") {
        FloatingResult r = run_wall_push(m, o);
        o.inequalities = true;
        o.mu = 0.8;
        const FloatingResult q = run_wall_push(m, o);
        auto mt = r.metrics;
        mt["step_us_median"] = percentile(r.step_us, 0.5);
        mt["step_us_p99"] = percentile(r.step_us, 0.99);
        mt["step_qp_us_median"] = percentile(q.step_us, 0.5);
        mt["step_qp_us_p99"] = percentile(q.step_us, 0.99);
        mt["qp_force_rmse_N"] = q.metrics.at("force_rmse_N");
        mt["qp_com_rmse_mm"] = q.metrics.at("com_rmse_mm");
        print("wall-push", mt, "force RMSE 0.01 N, COM 0.6 mm", r);
        write(out, t, mt, r);
        ok = ok && r.finite && !r.fell && q.finite && !q.fell;
      } else {
        o.inequalities = true;  // unilateral feet: the equality-only split tips the robot over (docs/results.md)
        const FloatingResult r = run_switch_support(m, o);
        print("switch-support", r.metrics, "force RMSE 0.01 N, COM 3 mm, no discontinuity", r);
        write(out, t, r.metrics, r);
        ok = ok && r.finite && !r.fell;
      }
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-floating-tests: %s\n", e.what());
    return 1;
  }
}
