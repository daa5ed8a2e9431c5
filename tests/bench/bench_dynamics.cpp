// Dynamics benchmarks on the humanoid, fixed and floating base, and on the real iCub v2.7 floating
// (nv = 38; [icub]'s targets: rnea <= 2.0 us, crba <= 2.2 us, com and its Jacobian <= 1.0 us).
#include <benchmark/benchmark.h>

#include <random>

#include "../unit/dynamics/robots.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

namespace {
struct Fixture {
  Model m;
  Data d;
  VectorX q, v, a;
  explicit Fixture(const std::string& robot, const std::string& root, bool floating)
      : m(model_from_urdf_string(floating ? floating_variant(mujoco_ready(read_text(robot_path(robot))), root) : read_text(robot_path(robot)))),
        d(m) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> U(-1, 1);
    q = m.neutral();
    for (int k = m.floating() ? 7 : 0; k < m.nq; ++k) q[k] = U(rng);
    v = VectorX::NullaryExpr(m.nv, [&] { return U(rng); });
    a = VectorX::NullaryExpr(m.nv, [&] { return U(rng); });
  }
};

Fixture& humanoid(bool floating) {
  static Fixture fixed("humanoid23", "pelvis", false), flo("humanoid23", "pelvis", true);
  return floating ? flo : fixed;
}

Fixture& icub() {
  static Fixture f("icub/iCubGazeboV2_7", "root_link", true);
  return f;
}

void BM_icub_rnea(benchmark::State& s) {
  auto& f = icub();
  for (auto _ : s) benchmark::DoNotOptimize(rnea(f.m, f.d, f.q, f.v, f.a).data());
  s.counters["nv"] = f.m.nv;
}
void BM_icub_crba(benchmark::State& s) {
  auto& f = icub();
  for (auto _ : s) benchmark::DoNotOptimize(crba(f.m, f.d, f.q).data());
  s.counters["nv"] = f.m.nv;
}
// As Pinocchio's jacobianCenterOfMass(q): the placements, the COM and its Jacobian.
void BM_icub_com(benchmark::State& s) {
  auto& f = icub();
  for (auto _ : s) {
    forward_kinematics(f.m, f.d, f.q);
    benchmark::DoNotOptimize(com_jacobian(f.m, f.d).data());  // computes the COM (d.com) on its way
    benchmark::DoNotOptimize(f.d.com.data());
  }
  s.counters["nv"] = f.m.nv;
}

void BM_rnea(benchmark::State& s, bool floating) {
  auto& f = humanoid(floating);
  for (auto _ : s) benchmark::DoNotOptimize(rnea(f.m, f.d, f.q, f.v, f.a).data());
}
void BM_crba(benchmark::State& s, bool floating) {
  auto& f = humanoid(floating);
  for (auto _ : s) benchmark::DoNotOptimize(crba(f.m, f.d, f.q).data());
}
void BM_frame_jacobians(benchmark::State& s, bool floating) {
  auto& f = humanoid(floating);
  forward_kinematics(f.m, f.d, f.q);
  for (auto _ : s)
    for (int fr = 0; fr < static_cast<int>(f.m.frames.size()); ++fr)
      benchmark::DoNotOptimize(frame_jacobian(f.m, f.d, fr, ReferenceFrame::local_world_aligned).data());
  s.counters["frames"] = static_cast<double>(f.m.frames.size());
}
void BM_com_jacobian(benchmark::State& s, bool floating) {
  auto& f = humanoid(floating);
  forward_kinematics(f.m, f.d, f.q);
  for (auto _ : s) benchmark::DoNotOptimize(com_jacobian(f.m, f.d).data());
}
void BM_forward_kinematics(benchmark::State& s, bool floating) {
  auto& f = humanoid(floating);
  for (auto _ : s) {
    forward_kinematics(f.m, f.d, f.q, f.v, f.a);
    benchmark::DoNotOptimize(f.d.oMi.data());
  }
}
}  // namespace

BENCHMARK_CAPTURE(BM_rnea, humanoid23_fixed, false);
BENCHMARK_CAPTURE(BM_rnea, humanoid23_floating, true);
BENCHMARK_CAPTURE(BM_crba, humanoid23_fixed, false);
BENCHMARK_CAPTURE(BM_crba, humanoid23_floating, true);
BENCHMARK_CAPTURE(BM_frame_jacobians, humanoid23_fixed, false);
BENCHMARK_CAPTURE(BM_frame_jacobians, humanoid23_floating, true);
BENCHMARK_CAPTURE(BM_com_jacobian, humanoid23_fixed, false);
BENCHMARK_CAPTURE(BM_com_jacobian, humanoid23_floating, true);
BENCHMARK_CAPTURE(BM_forward_kinematics, humanoid23_floating, true);
BENCHMARK(BM_icub_rnea);
BENCHMARK(BM_icub_crba);
BENCHMARK(BM_icub_com);
BENCHMARK_MAIN();
