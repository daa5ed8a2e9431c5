// Lock step: a sample's stamp (its SYNC cycle's low bits) resolved to the whole cycle it answers,
// against the true cycles of scripted boards: on time, late, after a stall longer than the stamp's
// range (a backlog worked off), after a restart, with SYNCs lost.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "skinwbc/proto/sync_cycle.hpp"

using skinwbc::proto::SyncCycle;

namespace {
// The board answers true cycle `c`; the host's newest SYNC is `newest`.
std::uint32_t answer(SyncCycle& s, unsigned bits, std::uint32_t c, std::uint32_t newest) { return s.on_sample(c & ((1u << bits) - 1u), newest); }
}  // namespace

TEST(SyncCycle, OnTimeSamplesAreTheirSyncAndSetThePeriod) {
  SyncCycle s(6);
  for (std::uint32_t c = 100; c <= 300; c += 20) EXPECT_EQ(answer(s, 6, c, c), c);
  EXPECT_EQ(s.on_time(), 11u);
  EXPECT_EQ(s.late(), 0u);
  EXPECT_EQ(s.period(), 20u);
  EXPECT_TRUE(s.due(320));
  EXPECT_FALSE(s.due(319));
  EXPECT_FALSE(s.due(300));  // answered
}

TEST(SyncCycle, ALateSampleIsFiledUnderItsOwnSyncNotTheNewest) {
  SyncCycle s(6);
  answer(s, 6, 100, 100);
  answer(s, 6, 120, 120);
  EXPECT_EQ(answer(s, 6, 140, 143), 140u);  // came 3 SYNCs late
  EXPECT_EQ(s.late(), 1u);
  EXPECT_EQ(answer(s, 6, 160, 160), 160u);
  EXPECT_EQ(s.missed(), 0u);
}

// SIGSTOP for 300 cycles: the board's SYNCs queue up, and it answers them in order when it
// resumes, 15 samples at once. Each is filed under its own SYNC, though the stamps wrap 4 times.
TEST(SyncCycle, ABacklogLongerThanTheStampsRangeIsFiledExactly) {
  SyncCycle s(6);
  answer(s, 6, 100, 100);
  answer(s, 6, 120, 120);
  for (std::uint32_t c = 140; c <= 420; c += 20) EXPECT_EQ(answer(s, 6, c, 420), c) << "cycle " << c;
  EXPECT_EQ(s.late(), 14u);
  EXPECT_EQ(s.on_time(), 3u);
  EXPECT_EQ(s.missed(), 0u);
  EXPECT_EQ(answer(s, 6, 440, 440), 440u);
}

// The same backlog while the host runs on: still exact.
TEST(SyncCycle, ABacklogWorkedOffWhileTheHostRunsOn) {
  SyncCycle s(6);
  answer(s, 6, 100, 100);
  answer(s, 6, 120, 120);
  std::uint32_t newest = 500;
  for (std::uint32_t c = 140; c <= 600; c += 20, newest += 5) EXPECT_EQ(answer(s, 6, c, newest), c) << "cycle " << c;
}

// A board that restarted (or lost its SYNCs) answers the newest SYNC after a long silence. Its
// first sample is ambiguous and counted late, at an earlier cycle, never a newer one; from the
// second on it is on time again.
TEST(SyncCycle, ARestartedBoardIsOnTimeAgainFromItsSecondSample) {
  SyncCycle s(6);
  answer(s, 6, 100, 100);
  answer(s, 6, 120, 120);
  const std::uint32_t first = answer(s, 6, 500, 500);
  EXPECT_LE(first, 500u);
  EXPECT_EQ(first % 64, 500u % 64);
  EXPECT_EQ(answer(s, 6, 520, 520), 520u);
  EXPECT_EQ(answer(s, 6, 540, 540), 540u);
  EXPECT_EQ(s.late(), 1u);
  EXPECT_GT(s.missed(), 0u);  // the silence's samples
  EXPECT_TRUE(s.due(560));
}

TEST(SyncCycle, MissedSamplesAreCountedAndNotWaitedFor) {
  SyncCycle s(8);
  for (std::uint32_t c = 1; c <= 10; ++c) answer(s, 8, c, c);
  EXPECT_TRUE(s.due(11));
  EXPECT_FALSE(s.due(12));  // missed 11: not due at 12
  EXPECT_EQ(answer(s, 8, 13, 13), 13u);
  EXPECT_EQ(s.missed(), 2u);
}

TEST(SyncCycle, StampsWrapAcrossTheCounter) {
  SyncCycle s(8);
  const std::uint32_t c0 = 0xFFFFFFF0u;
  for (std::uint32_t i = 0; i < 40; ++i) EXPECT_EQ(answer(s, 8, c0 + i, c0 + i + (i % 3)), c0 + i);
}

// Property: a board answering its SYNCs in order, some samples lost, each coming fewer than 2^bits
// cycles after the one before it was due (here: stalls, losses and delays at random within that),
// is always resolved exactly.
TEST(SyncCycle, ShortGapsAreAlwaysExact) {
  std::mt19937 rng(20261217);
  for (unsigned bits : {6u, 8u}) {
    const std::uint32_t range = 1u << bits;
    for (int run = 0; run < 200; ++run) {
      SyncCycle s(bits);
      const auto period = static_cast<std::uint32_t>(1 + rng() % 20);
      const std::uint32_t start = static_cast<std::uint32_t>(rng());
      std::uint32_t last = start, arrived = start;
      bool have = false;
      for (std::uint32_t c = start; c != start + 2000 * period; c += period) {
        if (have && rng() % 8 == 0 && c + period - last < range) continue;      // lost, the next still in range
        const std::uint32_t lo = std::max(arrived - start, c - start) + start;  // in order, never before its SYNC
        const std::uint32_t hi = have ? last + range - 1 : c + range - 1;
        const std::uint32_t at = lo + static_cast<std::uint32_t>(rng() % (hi - lo + 1));
        ASSERT_EQ(answer(s, bits, c, at), c) << "bits " << bits << " period " << period << " run " << run;
        last = c, arrived = at, have = true;
      }
    }
  }
}

TEST(SyncDigest, CountsAndSumsTheWindowsCycles) {
  using skinwbc::proto::SyncDigest;
  SyncDigest d = SyncDigest::window("100:200");
  for (std::uint32_t c = 90; c < 210; c += 10) d.add(c);
  EXPECT_EQ(d.count, 10u);
  EXPECT_EQ(d.sum, 1450u);
  for (const char* bad : {"", "100", "200:100", "1:x", ":5", "5:", "1:99999999999", "1:2:3"}) {
    const SyncDigest e = SyncDigest::window(bad);
    EXPECT_EQ(e.from, e.to) << bad;
  }
  EXPECT_EQ(SyncDigest::window(nullptr).to, 0u);
}
