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

// hil_controller_sync_stalls, CI run of stop 38: the F/T board stopped for 600 cycles, then worked
// its backlog off while the host ran on, for a while at one SYNC per SYNC or slower (its lateness
// not falling). Its samples at 274 to 256 cycles late were filed 256 cycles too new.
TEST(SyncCycle, ABacklogWorkedOffAtTheSyncRateOrSlowerForAWhileIsStillExact) {
  SyncCycle s(8);
  for (std::uint32_t c = 1; c <= 800; ++c) ASSERT_EQ(answer(s, 8, c, c), c);
  std::uint32_t newest = 1405, c = 801;
  auto drain = [&](std::uint32_t n, std::uint32_t per_sync) {  // n samples, per_sync of them each SYNC
    for (std::uint32_t i = 0; i < n; ++i, ++c) {
      if (i % per_sync == 0) ++newest;
      if (answer(s, 8, c, newest) != c) return ::testing::AssertionFailure() << "cycle " << c << ", newest " << newest;
    }
    return ::testing::AssertionSuccess();
  };
  ASSERT_TRUE(drain(400, 4));     // 604 -> 305 late
  ASSERT_TRUE(drain(30, 1));      // one per SYNC: 305 late throughout
  for (int k = 0; k < 10; ++k) {  // two SYNCs a sample: later and later
    newest += 1;
    ASSERT_TRUE(drain(1, 1));
  }
  ASSERT_TRUE(drain(300, 2));  // and off
  EXPECT_EQ(s.missed(), 0u);
  EXPECT_GT(s.late(), 700u);
}

// Property: a stall of 1 to 6 times the stamps' range, worked off at 0 to 3 samples a SYNC (1.45 on
// average), is always filed exactly.
TEST(SyncCycle, BacklogsAreAlwaysFiledExactly) {
  std::mt19937 rng(20261222);
  for (unsigned bits : {6u, 8u}) {
    const std::uint32_t range = 1u << bits;
    for (int run = 0; run < 300; ++run) {
      SyncCycle s(bits);
      const auto period = static_cast<std::uint32_t>(bits == 8 ? 1 : 1 + rng() % 20);
      std::uint32_t c = static_cast<std::uint32_t>(rng()) / period * period, newest = c;
      for (int k = 0; k < 20; ++k) {
        c += period, newest = c;
        ASSERT_EQ(answer(s, bits, c, newest), c);
      }
      for (int stall = 0; stall < 3; ++stall) {
        newest += range + static_cast<std::uint32_t>(rng() % (5 * range));
        while (newest - c >= period) {  // the backlog, then on time
          const auto r = static_cast<std::uint32_t>(rng() % 20);
          const std::uint32_t per_sync = r < 2 ? 0 : r < 12 ? 1 : r < 17 ? 2 : 3;
          newest += 1;
          for (std::uint32_t i = 0; i < per_sync && newest - c >= period; ++i) {
            c += period;
            ASSERT_EQ(answer(s, bits, c, newest), c) << "bits " << bits << " period " << period << " run " << run << " stall " << stall;
          }
        }
      }
      EXPECT_EQ(s.missed(), 0u) << "bits " << bits << " period " << period << " run " << run;
    }
  }
}

// A board that restarted (or lost its SYNCs) answers the newest SYNC after a long silence. Its
// samples are ambiguous: the first 2^bits / 4 are taken as a backlog's and counted late, at earlier
// cycles, never newer ones; from the next on, each on time as the newest, it is on time again.
TEST(SyncCycle, ARestartedBoardIsOnTimeAgainAfterAQuarterOfTheStampsRange) {
  for (unsigned bits : {6u, 8u}) {
    SyncCycle s(bits);
    const std::uint32_t range = 1u << bits, period = bits == 8 ? 1u : 20u;
    std::uint32_t c = 100;
    for (int k = 0; k < 3; ++k, c += period) answer(s, bits, c, c);
    c += 7 * range * period;  // silent
    for (std::uint32_t k = 0; k < range / 4; ++k, c += period) {
      const std::uint32_t filed = answer(s, bits, c, c);
      EXPECT_LT(filed, c) << "bits " << bits << " sample " << k;
      EXPECT_EQ(filed % range, c % range);
    }
    EXPECT_EQ(s.late(), range / 4);
    EXPECT_EQ(s.missed(), 0u);
    for (int k = 0; k < 3; ++k, c += period) EXPECT_EQ(answer(s, bits, c, c), c) << "bits " << bits;
    EXPECT_EQ(s.late(), range / 4);
    EXPECT_GT(s.missed(), 0u);  // the silence's samples
    EXPECT_TRUE(s.due(c));
  }
}

// The same, late by one SYNC now and then: on time again all the same.
TEST(SyncCycle, ARestartedBoardLateByOneNowAndThenIsOnTimeAgain) {
  SyncCycle s(8);
  std::uint32_t c = 100;
  for (int k = 0; k < 3; ++k, ++c) answer(s, 8, c, c);
  c += 1000;
  for (int k = 0; k < 64; ++k, ++c) answer(s, 8, c, c + (k % 3 == 0 ? 1u : 0u));
  EXPECT_EQ(answer(s, 8, c, c), c);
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
