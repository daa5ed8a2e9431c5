// Dynamics benchmarks on the humanoid (and PUMA), fixed and floating base.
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
      : m(model_from_urdf_string(floating ? floating_variant(read_text(robot_path(robot)), root) : read_text(robot_path(robot)))), d(m) {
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
BENCHMARK_MAIN();
