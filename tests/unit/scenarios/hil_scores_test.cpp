// The scorers of the vcan runs (skinwbc-scenario score-balance) against closed forms: the COM's
// reference is Test 1's swing through the minimum-jerk filter (§5.6.2), a triple pole at
// p = 5.35 / T whose step response is 1 - e^{-pt} (1 + pt + (pt)^2 / 2).
#include <gtest/gtest.h>

#include <cmath>

#include "skinwbc/sim/floating_scenarios.hpp"

using namespace skinwbc;

namespace {
// The filtered swing at t (the filter's state after the period that ends at t): +A from 0.5 s, -A
// from 3.5 s, 0 from 6.5 s, each step's response in closed form.
double swing_reference(double t, double A) {
  const double p = 5.35 / 1.5;
  auto s = [p](double u) { return u <= 0 ? 0.0 : 1 - std::exp(-p * u) * (1 + p * u + p * p * u * u / 2); };
  return A * (s(t - 0.5) - 2 * s(t - 3.5) + s(t - 6.5));
}
// Rows every 10 ms over 8 s, the COM at (x, y) = (0.1, 0.05) + f(t) (m).
template <class F>
std::vector<sim::WallPushTruthRow> rows(F f) {
  std::vector<sim::WallPushTruthRow> r;
  for (int i = 0; i <= 800; ++i) {
    const double t = i * 0.01;
    const Eigen::Vector2d c = Eigen::Vector2d(0.1, 0.05) + f(t);
    r.push_back({t, model::Vector3(c.x(), c.y(), 0.53), 0});
  }
  return r;
}
}  // namespace

TEST(HilScores, BalanceScoresAStillRobotAsTheFilteredSwingsRms) {
  for (const double A : {0.02, 0.04}) {
    double e2 = 0;
    const auto still = rows([&](double t) {
      if (t > 0) e2 += std::pow(swing_reference(t + 1e-3, A), 2);  // the first row is the start (its reference 0)
      return Eigen::Vector2d::Zero();
    });
    const double expected_mm = 1e3 * std::sqrt(e2 / static_cast<double>(still.size()));
    const sim::BalanceScore s = sim::score_balance(still, 'y', A);
    EXPECT_EQ(s.rows, 801);
    EXPECT_NEAR(s.com_rmse_mm, expected_mm, 1e-6 * expected_mm) << "A = " << A;
    EXPECT_GT(s.com_rmse_mm, 0.6 * 1e3 * A);  // the swing is most of the 8 s away from the start
  }
  // 0: the thesis's, 4 cm along y and 3 cm along x.
  const auto still = rows([](double) { return Eigen::Vector2d::Zero(); });
  EXPECT_DOUBLE_EQ(sim::score_balance(still, 'y', 0).com_rmse_mm, sim::score_balance(still, 'y', 0.04).com_rmse_mm);
  EXPECT_NEAR(sim::score_balance(still, 'x', 0).com_rmse_mm, 0.75 * sim::score_balance(still, 'y', 0).com_rmse_mm, 1e-9);
}

TEST(HilScores, BalanceScoresARobotOnTheSwingAsItsOffset) {
  // On the reference along y with a steady 1 mm along x from the start on: 1 mm (the first row
  // is the start, so 800 of 801 rows err).
  const auto on = rows([](double t) { return Eigen::Vector2d(t > 0 ? 1e-3 : 0, swing_reference(t + 1e-3, 0.02)); });
  const sim::BalanceScore s = sim::score_balance(on, 'y', 0.02);
  EXPECT_NEAR(s.com_rmse_mm, std::sqrt(800.0 / 801.0), 1e-6);
  // Its trace: the COM along the swing from the start, and the reference.
  ASSERT_EQ(s.trace.size(), 801u);
  EXPECT_NEAR(s.trace[300][1], swing_reference(3.0 + 1e-3, 0.02), 1e-12);
  EXPECT_NEAR(s.trace[300][2], swing_reference(3.0 + 1e-3, 0.02), 1e-9);
  // Scored along the other axis, the swing is all error.
  EXPECT_GT(sim::score_balance(on, 'x', 0.02).com_rmse_mm, 10);
}
