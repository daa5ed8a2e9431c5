// Estimation: the real-time step (F/T compensation by RNEA, taxels -> contacts on 84 taxels,
// contact wrenches) with 1 F/T sensor and 1-4 contacts; and the skin calibration of 1500 taxels.
#include <benchmark/benchmark.h>

#include "skinwbc/estimation/contact_wrench.hpp"
#include "skinwbc/estimation/skin_calibration.hpp"
#include "skinwbc/estimation/skin_contacts.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::estimation;

namespace {
const model::Model& humanoid() {
  static const model::Model m = model::model_from_urdf_file(std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf");
  return m;
}

void step(benchmark::State& st, WrenchSolver solver) {
  const model::Model& m = humanoid();
  model::Data d(m);
  const SkinPatch patch = make_forearm_patch("r_forearm");
  SkinContactDetector det(patch, m.frame_id("r_forearm"));
  FtCompensator ft(m, m.frame_id("r_upper_arm_ft"));
  ContactWrenchEstimator est;
  const int n = static_cast<int>(st.range(0));
  // n pokes on separate modules.
  std::vector<std::uint8_t> act(patch.taxels.size(), 0);
  for (int c = 0; c < n; ++c)
    for (std::size_t j = 0; j < act.size(); ++j)
      act[j] = static_cast<std::uint8_t>(
          std::min(255.0, act[j] + 200 * std::exp(-(patch.taxels[j].p - patch.taxels[static_cast<std::size_t>(5 + 24 * c)].p).squaredNorm() / 1e-5)));
  const Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Constant(m.nv, 0.1), a = Eigen::VectorXd::Constant(m.nv, 0.2);
  const Vector6 raw = Vector6::Constant(0.5);
  ContactList contacts;
  std::array<ContactPoint, 4> pts;
  std::array<ContactWrench, 4> out;
  for (auto _ : st) {
    const Vector6 w = ft.external(raw, ft.model_wrench(d, q, v, a));
    contacts.count = 0;
    det.detect(act, contacts);
    const int k = std::min(contacts.count, 4);
    for (int c = 0; c < k; ++c) {
      pts[static_cast<std::size_t>(c)].p = contacts.items[static_cast<std::size_t>(c)].cop;
      pts[static_cast<std::size_t>(c)].inward = -contacts.items[static_cast<std::size_t>(c)].normal;
    }
    std::span<ContactPoint> used(pts.data(), static_cast<std::size_t>(k));
    pick_contact_types(used);
    benchmark::DoNotOptimize(est.estimate(w, used, out, solver));
  }
  if (contacts.count != n) st.SkipWithError("wrong contact count");
}
void BM_EstimationStepPseudoinverse(benchmark::State& st) { step(st, WrenchSolver::pseudoinverse); }
void BM_EstimationStepCone(benchmark::State& st) { step(st, WrenchSolver::cone); }
BENCHMARK(BM_EstimationStepPseudoinverse)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EstimationStepCone)->DenseRange(1, 4)->Unit(benchmark::kMicrosecond);

// 1500 taxels (125 modules) on a 70 mm cylinder, 7 datasets of Table 2.1.
void BM_Calibration1500Taxels(benchmark::State& st) {
  const model::Model& m = humanoid();
  CylinderPatchSpec spec;
  spec.name = spec.frame = "r_forearm";
  spec.radius = 0.07;
  spec.modules_per_strip = {25, 25, 25, 25, 25};
  const SkinPatch patch = make_cylinder_patch(spec);
  PokeSimulatorOptions o;
  o.sensor_frame = "r_upper_arm_ft", o.joints = {"r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow"}, o.joint_signs = {1, 1, 1, -1};
  o.pokes_per_minute = 400;  // ~ as many events per taxel as the forearm's 60
  const PokeDataset d = simulate_pokes(m, patch, o);
  CalibrationReport rep;
  for (auto _ : st) benchmark::DoNotOptimize(rep = run_calibration(m, d, patch.mesh, &patch.taxels, &patch.taxels));  // the design as the layout
  st.counters["taxels"] = static_cast<double>(patch.taxels.size());
  st.counters["events"] = static_cast<double>(d.events.size());
  st.counters["mesh_triangles"] = static_cast<double>(patch.mesh.size());
  st.counters["mean_error_mm_mesh"] = 1e3 * rep.rows.back().cumulative_mesh.mean;
  st.counters["mean_error_mm_unconstrained"] = 1e3 * rep.rows.back().cumulative_unconstrained.mean;
}
BENCHMARK(BM_Calibration1500Taxels)->Unit(benchmark::kMillisecond)->Iterations(3);
}  // namespace

BENCHMARK_MAIN();
