// Loop statistics without allocation: fixed histograms of wake-up latency and compute time (1 µs
// bins to 5 ms, then one overflow bin that keeps the maximum), overruns and missed cycles.
#pragma once
#include <array>
#include <cstdint>

namespace skinwbc::rt {

class Histogram {
 public:
  static constexpr int kBins = 5000;  // 1 µs each
  void add(std::int64_t ns) {
    if (ns < 0) ns = 0;
    const std::int64_t us = ns / 1000;
    ++bins_[static_cast<std::size_t>(us < kBins ? us : kBins)];
    ++count_;
    if (ns < min_ns_ || count_ == 1) min_ns_ = ns;
    if (ns > max_ns_) max_ns_ = ns;
  }
  std::uint64_t count() const { return count_; }
  std::int64_t min_ns() const { return min_ns_; }
  std::int64_t max_ns() const { return max_ns_; }
  // The q-quantile (0..1) in µs, to the bin (the overflow bin reports the maximum).
  double quantile_us(double q) const {
    if (count_ == 0) return 0;
    const auto target = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
    std::uint64_t seen = 0;
    for (int b = 0; b <= kBins; ++b) {
      seen += bins_[static_cast<std::size_t>(b)];
      if (seen >= target) return b < kBins ? b + 0.5 : static_cast<double>(max_ns_) / 1000.0;
    }
    return static_cast<double>(max_ns_) / 1000.0;
  }
  void reset() { *this = Histogram{}; }

 private:
  std::array<std::uint32_t, kBins + 1> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ns_ = 0, max_ns_ = 0;
};

struct LoopStats {
  Histogram wakeup, compute;
  std::uint64_t cycles = 0, overruns = 0, missed = 0;  // compute > period; whole periods skipped
};

}  // namespace skinwbc::rt
