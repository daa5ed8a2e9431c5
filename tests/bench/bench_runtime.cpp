// The controller's cycle on the host, outside UML, against a loopback of frames: every board's
// frames for the cycle into the SensorHub (3 per motor board, 2 for the F/T, 32 for the skin
// board), then check -> estimate (skin contacts, F/T wrench) -> TSID -> torque frames, and the
// snapshot for the DDS side. The whole bench robot of tests/hil/controller-full.yaml, a press on
// the forearm all along.
#include <benchmark/benchmark.h>

#include "../unit/runtime/feed.hpp"
#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;

namespace {
struct Bench {
  rt::ControllerConfig cfg = rt::load_config(SKINWBC_HIL_DIR "/controller-full.yaml");
  model::Model m = model::model_from_urdf_file(cfg.urdf);
  runtime::ControlLoop loop{cfg, m};
  model::VectorX q = sim::table53_posture(m, sim::stance_for(cfg.urdf).arms_forward);
  std::unique_ptr<runtime::Snapshot> snap = std::make_unique<runtime::Snapshot>();
  std::int64_t t = 0;
  std::uint32_t k = 0;
  model::Vector6 ft = model::Vector6::Zero();
  void read(std::uint8_t press) {
    t += 1'000'000, ++k;
    test::feed(loop, q, k, t);
    test::feed_ft(loop, ft, static_cast<std::uint8_t>(k), t);
    for (int tri = 0; tri < 16; ++tri) test::feed_triangle(loop, 2, tri, tri == 0 ? press : 0, static_cast<std::uint8_t>(k & 63), t);
  }
};
}  // namespace

// read + step: the loop's work per cycle with every board speaking.
static void BM_ControllerCycle(benchmark::State& state) {
  Bench b;
  for (int i = 0; i < 300; ++i) b.read(0), b.loop.step(b.t);  // past the F/T tare
  b.ft[2] = -5;
  for (auto _ : state) {
    b.read(120);
    b.loop.step(b.t);
    benchmark::DoNotOptimize(b.loop.frames().data());
  }
  if (b.loop.estimator().contacts().size() != 1) state.SkipWithError("no contact");
}
BENCHMARK(BM_ControllerCycle);

// The snapshot the loop hands to the DDS side (at the DDS rate, not every cycle).
static void BM_ControllerSnapshot(benchmark::State& state) {
  Bench b;
  for (int i = 0; i < 300; ++i) b.read(120), b.loop.step(b.t);
  for (auto _ : state) {
    b.loop.fill(*b.snap);
    benchmark::DoNotOptimize(b.snap.get());
  }
}
BENCHMARK(BM_ControllerSnapshot);

BENCHMARK_MAIN();
