// The real-time thread's set-up and its clock, following ros2_control's practice: SCHED_FIFO at a
// priority when permitted (else one clear warning and it runs on), mlockall when permitted, CPU
// affinity when asked; a periodic wake-up on clock_nanosleep(TIMER_ABSTIME) with wake-up latency,
// overrun and missed-cycle counting. Nothing here allocates after set-up.
#pragma once
#include <time.h>

#include <cstdint>
#include <string>
#include <vector>

#include "skinwbc/rt/loop_stats.hpp"

namespace skinwbc::rt {

inline constexpr std::int64_t kNever = INT64_MIN;  // a time that never was

struct RtOptions {
  int priority = 80;                   // SCHED_FIFO 1..99; 0: leave the scheduler alone
  int cpu = -1;                        // pin to this CPU; -1: no affinity
  bool lock_memory = true;             // mlockall(MCL_CURRENT | MCL_FUTURE)
  std::int64_t period_ns = 1'000'000;  // 1 kHz
};

// Applies the options to the calling thread. Returns one warning per thing not permitted.
std::vector<std::string> configure_current_thread(const RtOptions& o);
// What the calling thread has, read back from the kernel: its scheduler and priority
// (sched_getscheduler) and the process's locked memory (VmLck in /proc/self/status).
struct ThreadRt {
  bool fifo = false;
  int priority = 0;
  long locked_kb = -1;  // -1: unknown
};
ThreadRt current_thread_rt();

inline std::int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

class PeriodicClock {
 public:
  explicit PeriodicClock(std::int64_t period_ns) : period_(period_ns), next_(now_ns() + period_ns) {}
  // Sleeps until the next period; records the wake-up latency; skips (and counts) whole periods
  // already missed. Returns the wake-up time (pass it to done()).
  std::int64_t wait(LoopStats& s) {
    timespec t{static_cast<time_t>(next_ / 1'000'000'000), static_cast<long>(next_ % 1'000'000'000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) != 0) {}
    const std::int64_t woke = now_ns();
    s.wakeup.add(woke - next_);
    next_ += period_;
    if (woke > next_) {  // whole periods lost: resynchronise
      const std::int64_t lost = (woke - next_) / period_ + 1;
      s.missed += static_cast<std::uint64_t>(lost);
      next_ += lost * period_;
    }
    return woke;
  }
  // Lock step: at most one cycle a period, but no sleep once a period has passed since the last
  // (a short sleep costs a whole timer tick in UML); then the next period starts now.
  std::int64_t pace(LoopStats& s) {
    const std::int64_t now = now_ns();
    if (now < next_) return wait(s);
    next_ = now + period_;
    return now;
  }
  // Records the compute time of a cycle that woke at `woke` and began computing at `start` (after
  // its read); an overrun is a cycle longer than the period (with `deadline`: lock step has none).
  void done(LoopStats& s, std::int64_t woke, std::int64_t start = -1, bool deadline = true) {
    const std::int64_t t = now_ns();
    s.compute.add(t - (start < 0 ? woke : start));
    ++s.cycles;
    if (deadline && t - woke > period_) ++s.overruns;
  }
  std::int64_t period_ns() const { return period_; }

 private:
  std::int64_t period_, next_;
};

}  // namespace skinwbc::rt
