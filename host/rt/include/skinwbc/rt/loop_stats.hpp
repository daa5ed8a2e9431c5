// Loop statistics without allocation: fixed histograms of wake-up latency, read and compute time
// (1 µs bins to 5 ms, 1 ms bins to 1 s, then one overflow bin that keeps the maximum), overruns and
// missed cycles.
#pragma once
#include <array>
#include <cstdint>

namespace skinwbc::rt {

class Histogram {
 public:
  static constexpr int kFine = 5000;   // 1 µs bins: [0, 5 ms)
  static constexpr int kCoarse = 995;  // 1 ms bins: [5 ms, 1 s)
  static constexpr int kBins = kFine + kCoarse;
  void add(std::int64_t ns) {
    if (ns < 0) ns = 0;
    const std::int64_t us = ns / 1000;
    const std::int64_t b = us < kFine ? us : kFine + (us / 1000 - kFine / 1000);
    ++bins_[static_cast<std::size_t>(b < kBins ? b : kBins)];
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
      if (seen >= target) {
        if (b < kFine) return b + 0.5;
        if (b < kBins) return (b - kFine + kFine / 1000) * 1000.0 + 500.0;
        return static_cast<double>(max_ns_) / 1000.0;
      }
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
  Histogram wakeup, read, compute;                     // read: SYNC to the last board's answer, in lock step
  std::uint64_t cycles = 0, overruns = 0, missed = 0;  // compute > period; whole periods skipped
};

}  // namespace skinwbc::rt
