// skinwbc-table-5-3: Table 5.3 (TSID, UF, WBCF on the same tasks, one run each) and the Fig. 5.4
// soft-force sweep, on the 23-DoF humanoid with its base fixed; JSON and CSV out.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"

#include "skinwbc/control/percentile.hpp"
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests

int main(int argc, char** argv) {
  CLI::App app{"Reproduce Table 5.3 (TSID vs UF vs WBCF) and Fig. 5.4 (soft force vs estimated stiffness)."};
  std::string json, csv, fig54, urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  Table53Options o;
  app.add_option("--json", json, "write build/results/table-5-3.json style output");
  app.add_option("--csv", csv, "the same as CSV");
  app.add_option("--fig54", fig54, "write the Fig. 5.4 sweep (CSV)");
  app.add_option("--duration", o.duration, "seconds per controller")->capture_default_str()->check(CLI::Range(0.1, 600.0));
  app.add_option("--urdf", urdf)->capture_default_str()->check(CLI::ExistingFile);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    const model::Model m = model::model_from_urdf_file(urdf);
    o.arms = stance_for(urdf).arms_forward;  // Table 5.3's frames and posture (ROBOT.stance.yaml)
    Tsid tsid;
    UnifiedFramework uf;
    Wbcf wbcf;
    struct Row {
      const char* key;
      Table53Result r;
    };
    std::vector<Row> rows;
    for (TaskSolver* s : std::initializer_list<TaskSolver*>{&tsid, &uf, &wbcf}) {
      std::fprintf(stderr, "running %s for %.1f s ...\n", s->name(), o.duration);
      rows.push_back({s == &tsid ? "tsid" : s == &uf ? "uf" : "wbcf", run_table_5_3(m, *s, o)});
    }
    std::printf("%-6s %8s %9s %9s %8s %12s %10s\n", "", "F (N)", "T2 (mm)", "T1 (mm)", "P (deg)", "median (us)", "p99 (us)");
    for (const auto& r : rows)
      std::printf("%-6s %8.3f %9.2f %9.2f %8.2f %12.1f %10.1f%s\n", r.key, r.r.err_F_N, r.r.err_T2_mm, r.r.err_T1_mm, r.r.err_P_deg,
                  percentile(r.r.time_us, 0.5), percentile(r.r.time_us, 0.99), r.r.finite ? "" : "  (diverged)");
    std::printf("thesis: TSID 0.46 N 0.3 mm 0.7 mm 10.4 deg 298 us; WBCF 0.46 0.1 0.9 10.4 681 us; UF 0.46 139.7 145.2 6.2 316 us\n");
    if (!json.empty()) {
      std::ofstream js(json);
      js << "{\n";
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& r = rows[k].r;
        js << "  \"" << rows[k].key << "\": {\"err_F_N\": " << r.err_F_N << ", \"err_T2_mm\": " << r.err_T2_mm << ", \"err_T1_mm\": " << r.err_T1_mm
           << ", \"err_P_deg\": " << r.err_P_deg << ", \"time_us_median\": " << percentile(r.time_us, 0.5)
           << ", \"time_us_p99\": " << percentile(r.time_us, 0.99) << "}" << (k + 1 < rows.size() ? "," : "") << "\n";
      }
      js << "}\n";
      if (!js) throw std::runtime_error(json + ": write failed");
    }
    if (!csv.empty()) {
      std::ofstream cs(csv);
      cs << "controller,err_F_N,err_T2_mm,err_T1_mm,err_P_deg,time_us_median,time_us_p99\n";
      for (const auto& r : rows)
        cs << r.key << ',' << r.r.err_F_N << ',' << r.r.err_T2_mm << ',' << r.r.err_T1_mm << ',' << r.r.err_P_deg << ','
           << percentile(r.r.time_us, 0.5) << ',' << percentile(r.r.time_us, 0.99) << '\n';
    }
    if (!fig54.empty()) {
      std::ofstream fs(fig54);
      fs << "k_s_estimate,mean_error_N,final_force_N\n";
      std::printf("Fig. 5.4: true k_s = 1e3 N/m, desired 10 N\n%-12s %14s %14s\n", "k_s estimate", "mean err (N)", "final f (N)");
      for (double ks : {1e2, 3.16e2, 1e3, 3.16e3, 1e4}) {
        const SoftForceResult r = run_soft_force(m, o.arms, ks);
        fs << ks << ',' << r.mean_error_N << ',' << r.final_force_N << '\n';
        std::printf("%-12g %14.3f %14.3f\n", ks, r.mean_error_N, r.final_force_N);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-table-5-3: %s\n", e.what());
    return 1;
  }
  return 0;
}
