// Safety: stale sources put the loop in safe mode on the cycle that sees them and it recovers when
// they return; torques are guarded against NaN/Inf and limited in magnitude and rate.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>

#include "skinwbc/rt/safety.hpp"

using namespace skinwbc::rt;

TEST(StaleSupervisor, SafeWithinTheCycleThatSeesAStaleSourceAndRecovers) {
  constexpr std::int64_t ms = 1'000'000;
  StaleSupervisor s;
  const int ft = s.add_source(3 * ms), board = s.add_source(50 * ms);
  EXPECT_EQ(s.update(0), LoopState::safe);  // nothing heard yet
  std::int64_t t = 0;
  for (; t < 100 * ms; t += ms) {  // 1 kHz, both healthy
    s.seen(ft, t);
    if (t % (10 * ms) == 0) s.seen(board, t);
    ASSERT_EQ(s.update(t), LoopState::normal) << t;
  }
  // The F/T board stops at t = 100 ms: the loop is safe from the first cycle past 3 ms.
  const std::int64_t last = t - ms;
  for (; t <= last + 3 * ms; t += ms) {
    s.seen(board, t);
    EXPECT_EQ(s.update(t), LoopState::normal);
  }
  EXPECT_EQ(s.update(t), LoopState::safe);
  EXPECT_EQ(s.stale_mask(), 1u << ft);
  EXPECT_EQ(s.times_entered_safe(), 1u);
  // It comes back: normal on the next cycle, no restart.
  s.seen(ft, t + ms);
  EXPECT_EQ(s.update(t + ms), LoopState::normal);
  EXPECT_EQ(s.stale_mask(), 0u);
}

TEST(LimitTorques, GuardsClampsAndRateLimits) {
  Eigen::VectorXd tau(3), prev = Eigen::VectorXd::Zero(3), fallback(3);
  fallback << 1, 2, 3;
  TorqueLimits l{30, 1000};  // 1 N m per ms
  tau << 0.5, -50, 0.2;
  auto r = limit_torques(tau, prev, fallback, 1e-3, l);
  EXPECT_FALSE(r.non_finite);
  EXPECT_EQ(r.clamped, 1);
  EXPECT_EQ(r.rate_limited, 1);
  EXPECT_DOUBLE_EQ(tau[0], 0.5);
  EXPECT_DOUBLE_EQ(tau[1], -1.0);  // clamped to -30, then to prev - 1
  EXPECT_DOUBLE_EQ(tau[2], 0.2);
  tau << std::numeric_limits<double>::quiet_NaN(), 0, 0;
  prev << 1, 2, 3;
  r = limit_torques(tau, prev, fallback, 1e-3, l);
  EXPECT_TRUE(r.non_finite);
  EXPECT_EQ(tau, fallback);
  tau << std::numeric_limits<double>::infinity(), 0, 0;
  fallback[0] = std::nan("");
  prev.setZero();
  r = limit_torques(tau, prev, fallback, 1e-3, l);
  EXPECT_TRUE(r.non_finite);
  EXPECT_TRUE(tau.isZero());  // no finite fallback either: zero
}
