// Saturating fixed-point arithmetic for the board loops: Q15 (int16, 15 fractional bits) and Q31
// (int32). No floating point, no UB on overflow: every operation saturates.
#pragma once
#include <cstdint>

namespace skinwbc::fw {

constexpr std::int16_t sat16(std::int32_t x) {
  return x > INT16_MAX ? std::int16_t{INT16_MAX} : x < INT16_MIN ? std::int16_t{INT16_MIN} : static_cast<std::int16_t>(x);
}
constexpr std::int32_t sat32(std::int64_t x) { return x > INT32_MAX ? INT32_MAX : x < INT32_MIN ? INT32_MIN : static_cast<std::int32_t>(x); }
constexpr std::uint8_t sat_u8(std::int32_t x) { return x > 255 ? std::uint8_t{255} : x < 0 ? std::uint8_t{0} : static_cast<std::uint8_t>(x); }

// a + b, saturated (ARM QADD).
constexpr std::int32_t add_sat(std::int32_t a, std::int32_t b) { return sat32(static_cast<std::int64_t>(a) + b); }

// Q15 product, rounded to nearest, saturated (-1 * -1 -> 0x7FFF).
constexpr std::int16_t mul_q15(std::int16_t a, std::int16_t b) { return sat16((static_cast<std::int32_t>(a) * b + (1 << 14)) >> 15); }

// Q31 product, rounded, saturated.
constexpr std::int32_t mul_q31(std::int32_t a, std::int32_t b) { return sat32((static_cast<std::int64_t>(a) * b + (std::int64_t{1} << 30)) >> 31); }

// Sum of six Q15 x int16 products with saturating int32 accumulation, then back to int16:
// y = sat16(sum_j c_j * x_j >> 15). Six (-32768)*(-32768) products overflow a plain int32.
constexpr std::int16_t dot6_q15(const std::int16_t* c, const std::int16_t* x) {
  std::int32_t acc = 0;
  for (int j = 0; j < 6; ++j) acc = add_sat(acc, static_cast<std::int32_t>(c[j]) * x[j]);
  return sat16(acc >> 15);
}

// First-order IIR low-pass: y += alpha * (x - y), alpha in Q15. The state keeps 16 fractional bits
// below the int16 output, so the filter has no dead band and reaches a constant input.
struct IirQ15 {
  std::int32_t state = 0;  // y * 2^16

  std::int16_t step(std::int16_t x, std::int16_t alpha) {
    const std::int64_t err = (static_cast<std::int64_t>(x) << 16) - state;
    const std::int64_t next = state + ((err * alpha) >> 15);  // floor
    state = static_cast<std::int32_t>(next);
    return output();
  }
  std::int16_t output() const { return sat16((state + 0x8000) >> 16); }
  void reset(std::int16_t y) { state = static_cast<std::int32_t>(y) * 65536; }
};

}  // namespace skinwbc::fw
