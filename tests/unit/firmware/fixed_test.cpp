// Fixed-point types bit for bit against a double-precision reference model.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skinwbc/fw/fixed.hpp"

using namespace skinwbc::fw;

namespace ref {
double clamp(double x, double lo, double hi) { return x < lo ? lo : x > hi ? hi : x; }
std::int16_t sat16(double x) { return static_cast<std::int16_t>(clamp(x, -32768, 32767)); }
std::int16_t mul_q15(std::int16_t a, std::int16_t b) { return sat16(std::floor(double(a) * b / 32768.0 + 0.5)); }
std::int32_t mul_q31(std::int32_t a, std::int32_t b) {
  // exact in long double? a*b needs 62 bits: use integer halves to stay exact in double
  const long double p = static_cast<long double>(a) * b / 2147483648.0L;
  return static_cast<std::int32_t>(clamp(static_cast<double>(std::floor(p + 0.5L)), -2147483648.0, 2147483647.0));
}
std::int16_t dot6(const std::int16_t* c, const std::int16_t* x) {
  double acc = 0;  // saturating accumulation, as the spec says
  for (int j = 0; j < 6; ++j) acc = clamp(acc + double(c[j]) * x[j], -2147483648.0, 2147483647.0);
  return sat16(std::floor(acc / 32768.0));
}
// The same filter in doubles: state y * 2^16, floor((x * 2^16 - state) * alpha / 2^15). Every
// intermediate is an integer below 2^53, so the double model is exact.
struct Iir {
  double state = 0;
  std::int16_t step(std::int16_t x, std::int16_t a) {
    state += std::floor((double(x) * 65536.0 - state) * a / 32768.0);
    return sat16(std::floor((state + 32768.0) / 65536.0));
  }
};
}  // namespace ref

TEST(Fixed, Saturation) {
  EXPECT_EQ(sat16(40000), 32767);
  EXPECT_EQ(sat16(-40000), -32768);
  EXPECT_EQ(add_sat(INT32_MAX, 1), INT32_MAX);
  EXPECT_EQ(add_sat(INT32_MIN, -1), INT32_MIN);
  EXPECT_EQ(sat_u8(-3), 0);
  EXPECT_EQ(sat_u8(300), 255);
  EXPECT_EQ(mul_q15(-32768, -32768), 32767);  // -1 * -1 saturates
}

TEST(Fixed, MulQ15BitForBit) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> d(-32768, 32767);
  for (int i = 0; i < 1000000; ++i) {
    const auto a = static_cast<std::int16_t>(d(rng)), b = static_cast<std::int16_t>(d(rng));
    ASSERT_EQ(mul_q15(a, b), ref::mul_q15(a, b)) << a << " * " << b;
  }
}

TEST(Fixed, MulQ31BitForBit) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<std::int32_t> d(INT32_MIN, INT32_MAX);
  for (int i = 0; i < 200000; ++i) {
    const auto a = d(rng), b = d(rng);
    ASSERT_EQ(mul_q31(a, b), ref::mul_q31(a, b)) << a << " * " << b;
  }
  EXPECT_EQ(mul_q31(INT32_MIN, INT32_MIN), INT32_MAX);
}

TEST(Fixed, Dot6SaturatesWherePlainInt32Overflows) {
  const std::int16_t c[6] = {-32768, -32768, -32768, -32768, -32768, -32768};
  const std::int16_t x[6] = {-32768, -32768, -32768, -32768, -32768, -32768};
  EXPECT_EQ(dot6_q15(c, x), 32767);
  EXPECT_EQ(dot6_q15(c, x), ref::dot6(c, x));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> d(-32768, 32767);
  for (int i = 0; i < 300000; ++i) {
    std::int16_t cc[6], xx[6];
    for (int j = 0; j < 6; ++j) cc[j] = static_cast<std::int16_t>(d(rng)), xx[j] = static_cast<std::int16_t>(d(rng));
    ASSERT_EQ(dot6_q15(cc, xx), ref::dot6(cc, xx));
  }
}

TEST(Fixed, IirBitForBitAndReachesTheInput) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> d(-32768, 32767), alpha(0, 32767);
  for (int run = 0; run < 200; ++run) {
    IirQ15 f;
    ref::Iir r;
    const auto a = static_cast<std::int16_t>(alpha(rng));
    for (int k = 0; k < 2000; ++k) {
      const auto x = static_cast<std::int16_t>(d(rng));
      ASSERT_EQ(f.step(x, a), r.step(x, a)) << "alpha " << a << " step " << k;
    }
  }
  // No dead band: the filter reaches a step from either side.
  for (int target : {1000, -1000, 32767, -32768}) {
    IirQ15 f;
    for (int k = 0; k < 3000; ++k) f.step(static_cast<std::int16_t>(target), 3277);
    EXPECT_EQ(f.output(), target);
  }
}
