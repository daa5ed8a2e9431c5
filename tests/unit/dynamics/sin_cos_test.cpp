// model::sin_cos against glibc's sin and cos (the oracle): to two units in the last place of 1 over
// the joint angles' range and far beyond, glibc's own where it hands over to it, and the same value
// for an angle wherever it stands in the batch (the vector loop and its scalar tail agree).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "skinwbc/model/sin_cos.hpp"

using skinwbc::model::sin_cos;

namespace {
struct Batch {
  std::vector<double> s, c;
  explicit Batch(const std::vector<double>& x) : s(x.size()), c(x.size()) { sin_cos(x.data(), s.data(), c.data(), x.size()); }
};
}  // namespace

TEST(SinCos, IsGlibcsToTwoUlpsOfOne) {
  constexpr double tol = std::numeric_limits<double>::epsilon();  // 2 ulp of values in [0.5, 1)
  std::mt19937_64 rng(20261222);
  for (double range : {1.0, 4.0, 40.0, 1e3, 1e5}) {
    std::uniform_real_distribution<double> U(-range, range);
    std::vector<double> x(200001);
    for (double& xi : x) xi = U(rng);
    const Batch b(x);
    double es = 0, ec = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      es = std::max(es, std::abs(b.s[i] - std::sin(x[i])));
      ec = std::max(ec, std::abs(b.c[i] - std::cos(x[i])));
    }
    EXPECT_LE(es, tol) << "|x| <= " << range;
    EXPECT_LE(ec, tol) << "|x| <= " << range;
  }
}

TEST(SinCos, AtTheQuadrantsEdgesAndTinyAngles) {
  std::vector<double> x;
  for (int k = -400; k <= 400; ++k)
    for (double d : {0.0, 1e-12, -1e-12}) x.push_back(k * M_PI / 4 + d);
  const Batch b(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(b.s[i], std::sin(x[i]), 4e-16) << "x = " << x[i];
    EXPECT_NEAR(b.c[i], std::cos(x[i]), 4e-16) << "x = " << x[i];
  }
  const std::vector<double> tiny{0.0, 1e-300, -1e-300, 1e-9, -0.0};
  const Batch t(tiny);
  for (std::size_t i = 0; i < tiny.size(); ++i) {
    EXPECT_EQ(t.s[i], std::sin(tiny[i])) << tiny[i];
    EXPECT_EQ(t.c[i], std::cos(tiny[i])) << tiny[i];
  }
}

TEST(SinCos, BeyondItsRangeItIsGlibcs) {
  const std::vector<double> x{0.5, 1e5 + 1, -2e5, 1e300, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -0.5};
  const Batch b(x);
  for (std::size_t i = 1; i <= 3; ++i) {
    EXPECT_EQ(b.s[i], std::sin(x[i])) << x[i];
    EXPECT_EQ(b.c[i], std::cos(x[i])) << x[i];
  }
  for (std::size_t i : {4u, 5u}) EXPECT_TRUE(std::isnan(b.s[i]) && std::isnan(b.c[i])) << x[i];
  EXPECT_NEAR(b.s[0], std::sin(0.5), 2e-16);  // its neighbours in the batch are unharmed
  EXPECT_NEAR(b.s[6], std::sin(-0.5), 2e-16);
}

TEST(SinCos, AnAngleGivesTheSameBitsAnywhereInTheBatch) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-4, 4);
  std::vector<double> x(37);
  for (double& xi : x) xi = U(rng);
  const Batch whole(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Batch one({x[i]});
    EXPECT_EQ(one.s[0], whole.s[i]) << i;
    EXPECT_EQ(one.c[0], whole.c[i]) << i;
  }
}
