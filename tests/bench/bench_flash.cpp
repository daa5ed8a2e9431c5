// Flashing: the bus cost of a 64 KiB image at 1 Mbit/s (frames per KiB and KiB/s from exact frame
// bit lengths) for our protocol and for canLoader's scheme, and the CPU time of the bootloader core
// plus host session doing it in memory.
#include <benchmark/benchmark.h>

#include "../unit/firmware/flash_throughput.hpp"

using namespace skinwbc;

namespace {
const std::vector<std::uint8_t> kImage = flashbench::random_image(64 * 1024 - 64);

void report(benchmark::State& st, const flashbench::BusCount& c) {
  st.counters["frames_per_KiB"] = c.frames_per_kib();
  st.counters["KiB_per_s_at_1Mbit"] = c.kib_per_s();
  st.counters["bits_per_KiB"] = static_cast<double>(c.bits) * 1024.0 / static_cast<double>(c.bytes);
}

void BM_FlashOurs(benchmark::State& st) {
  flashbench::BusCount c;
  for (auto _ : st) benchmark::DoNotOptimize(c = flashbench::ours(kImage));
  report(st, c);
}
BENCHMARK(BM_FlashOurs)->Unit(benchmark::kMillisecond);

void BM_FlashOursLoss5pc(benchmark::State& st) {
  flashbench::BusCount c;
  int timeouts = 0;
  for (auto _ : st) {
    timeouts = 0;
    benchmark::DoNotOptimize(c = flashbench::ours(kImage, 0.05, 3, &timeouts));
  }
  report(st, c);
  st.counters["timeouts"] = timeouts;
  st.counters["KiB_per_s_at_1Mbit"] = static_cast<double>(c.bytes) / 1024.0 / (static_cast<double>(c.bits) / 1e6 + 0.1 * timeouts);
}
BENCHMARK(BM_FlashOursLoss5pc)->Unit(benchmark::kMillisecond);

void BM_FlashCanLoader(benchmark::State& st) {
  flashbench::BusCount c;
  for (auto _ : st) benchmark::DoNotOptimize(c = flashbench::canloader(kImage));
  report(st, c);
}
BENCHMARK(BM_FlashCanLoader)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
