// The real-time primitives: the SPSC queue and the latest-value exchange across two threads, the
// histograms against a sorted oracle, the periodic clock's accounting; none allocates.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../count_allocations.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <thread>

#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/spsc_queue.hpp"

using namespace skinwbc::rt;

TEST(SpscQueue, EveryItemArrivesOnceInOrderAcrossThreads) {
  static SpscQueue<std::uint64_t, 1024> q;
  constexpr std::uint64_t kItems = 2'000'000;
  std::thread producer([] {
    for (std::uint64_t i = 0; i < kItems;)
      if (q.push(i)) ++i;
  });
  std::uint64_t expected = 0, v = 0;
  while (expected < kItems)
    if (q.pop(v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  producer.join();
  EXPECT_FALSE(q.pop(v));
}

TEST(SpscQueue, AFullQueueRefusesAndCounts) {
  SpscQueue<int, 4> q;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(9));
  EXPECT_EQ(q.dropped(), 1u);
  int v = -1;
  EXPECT_TRUE(q.pop(v));
  EXPECT_EQ(v, 0);
  EXPECT_TRUE(q.push(4));
  EXPECT_EQ(q.size(), 4u);
}

struct Snapshot {
  std::uint64_t seq;
  std::uint64_t check[15];  // every word = seq: a torn read shows
};

TEST(Latest, TheReaderOnlySeesWholeAndNewerValues) {
  static Latest<Snapshot> box;
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    Snapshot s{};
    for (std::uint64_t i = 1; !stop.load(std::memory_order_relaxed); ++i) {
      s.seq = i;
      std::fill(std::begin(s.check), std::end(s.check), i);
      box.write(s);
    }
  });
  std::uint64_t last = 0, reads = 0;
  Snapshot s{};
  // Until 10 000 values were seen (the writer may start late on a loaded machine), at most 20 s.
  const std::int64_t deadline = now_ns() + 20'000'000'000;
  while (reads < 10000 && now_ns() < deadline)
    if (box.read(s)) {
      for (auto c : s.check) ASSERT_EQ(c, s.seq);
      ASSERT_GT(s.seq, last);
      last = s.seq;
      ++reads;
    }
  stop = true;
  writer.join();
  EXPECT_EQ(reads, 10000u);
  EXPECT_FALSE(box.read(s) && s.seq <= last);
}

TEST(Histogram, QuantilesMatchASortedOracleToTheBin) {
  std::mt19937 rng(1);
  std::lognormal_distribution<double> L(3.0, 1.0);  // µs
  Histogram h;
  std::vector<std::int64_t> xs;
  for (int i = 0; i < 20000; ++i) {
    const auto ns = static_cast<std::int64_t>(L(rng) * 1000);
    xs.push_back(ns);
    h.add(ns);
  }
  std::sort(xs.begin(), xs.end());
  for (double q : {0.0, 0.5, 0.9, 0.99}) {
    const double oracle = static_cast<double>(xs[static_cast<std::size_t>(q * (xs.size() - 1))]) / 1000.0;
    if (oracle < Histogram::kFine) EXPECT_NEAR(h.quantile_us(q), oracle, 1.0) << q;
  }
  EXPECT_EQ(h.min_ns(), xs.front());
  EXPECT_EQ(h.max_ns(), xs.back());
  EXPECT_EQ(h.count(), xs.size());
  h.add(9'000'000'000);  // 9 s: the overflow bin reports the maximum
  EXPECT_DOUBLE_EQ(h.quantile_us(1.0), 9e6);
}

TEST(Histogram, MillisecondBinsAbove5ms) {
  // A loop that runs late (UML under load): medians of 8.3 ms and 47.9 ms must read as such, not as
  // the overflow maximum.
  Histogram h;
  for (int i = 0; i < 99; ++i) h.add(8'300'000);
  h.add(900'000'000);
  EXPECT_NEAR(h.quantile_us(0.5), 8300.0, 500.0);
  Histogram g;
  for (int i = 0; i < 10; ++i) g.add(47'900'000 + i * 10'000);
  EXPECT_NEAR(g.quantile_us(0.5), 47900.0, 500.0);
  g.add(4'999'999);  // the last fine bin
  EXPECT_DOUBLE_EQ(g.quantile_us(0.0), 4999.5);
}

TEST(PeriodicClock, CountsMissedPeriodsAndOverruns) {
  LoopStats s;
  PeriodicClock clock(1'000'000);  // 1 ms
  const long before = g_allocs.load();
  for (int k = 0; k < 50; ++k) {
    const std::int64_t woke = clock.wait(s);
    if (k == 20) {  // one cycle of ~3.5 ms: an overrun, and 2 or 3 whole periods lost
      const std::int64_t until = now_ns() + 3'500'000;
      while (now_ns() < until) {}
    }
    clock.done(s, woke);
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_EQ(s.cycles, 50u);
  EXPECT_GE(s.overruns, 1u);
  EXPECT_GE(s.missed, 2u);
  EXPECT_EQ(s.wakeup.count(), 50u);
}

// Lock step's pacing: never two cycles within a period, and no sleep once a period has passed.
TEST(PeriodicClock, PaceNeverRunsFasterThanThePeriodAndDoesNotSleepWhenLate) {
  LoopStats s;
  PeriodicClock clock(1'000'000);  // 1 ms
  const std::int64_t first = clock.pace(s);
  std::int64_t last = first;
  for (int k = 0; k < 20; ++k) last = clock.pace(s);
  EXPECT_GE(last - first, 19'000'000);              // never faster than the period (on its grid)
  const std::int64_t until = now_ns() + 5'000'000;  // a 5 ms cycle
  while (now_ns() < until) {}
  const std::size_t waits = s.wakeup.count();
  const std::int64_t called = now_ns(), woke = clock.pace(s);
  EXPECT_EQ(s.wakeup.count(), waits) << "late: it must not wait for a period boundary";
  EXPECT_GE(woke, called);
  EXPECT_GE(clock.pace(s) - woke, 1'000'000);  // and the next a period after it
}

// SCHED_FIFO and mlockall, read back from the kernel, in a child process (the test's own memory
// stays unlocked): what the call did not warn about is in effect; what it warned about is reported.
TEST(RtThread, PermittedSettingsAreInEffect) {
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    RtOptions o;
    o.priority = 10, o.lock_memory = true;
    const auto warnings = configure_current_thread(o);
    const ThreadRt rt = current_thread_rt();
    bool fifo_warned = false, lock_warned = false;
    for (const auto& w : warnings) fifo_warned |= w.find("SCHED_FIFO") != std::string::npos, lock_warned |= w.find("mlockall") != std::string::npos;
    char b[256];
    const int n = std::snprintf(b, sizeof b, "%d %d %d %d %ld", fifo_warned, lock_warned, rt.fifo, rt.priority, rt.locked_kb);
    if (write(pipefd[1], b, static_cast<std::size_t>(n)) != n) _exit(2);
    _exit(0);
  }
  close(pipefd[1]);
  char b[256] = {};
  ASSERT_GT(read(pipefd[0], b, sizeof b - 1), 0);
  close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  int fifo_warned = 0, lock_warned = 0, fifo = 0, prio = 0;
  long locked = -1;
  ASSERT_EQ(std::sscanf(b, "%d %d %d %d %ld", &fifo_warned, &lock_warned, &fifo, &prio, &locked), 5) << b;
  if (fifo_warned) std::printf("  SCHED_FIFO not permitted here: reported, not verified\n");
  else EXPECT_TRUE(fifo && prio == 10) << "no warning, so SCHED_FIFO 10 must be in effect (policy FIFO " << fifo << ", priority " << prio << ")";
  if (lock_warned) std::printf("  mlockall not permitted here: reported, not verified\n");
  else EXPECT_GT(locked, 0) << "no warning, so memory must be locked (VmLck " << locked << " kB)";
  std::printf("  here: SCHED_FIFO %s (priority %d), VmLck %ld kB\n", fifo ? "on" : "off", prio, locked);
}

TEST(RtThread, UnpermittedSettingsGiveWarningsNotFailures) {
  RtOptions o;
  o.priority = 1;  // permitted or not, the call returns
  o.cpu = 0;
  o.lock_memory = false;  // a test process should not pin all its future memory
  const auto warnings = configure_current_thread(o);
  for (const auto& w : warnings) EXPECT_FALSE(w.empty());
  std::printf("  %zu warning(s) here%s%s\n", warnings.size(), warnings.empty() ? "" : ": ", warnings.empty() ? "" : warnings[0].c_str());
}
