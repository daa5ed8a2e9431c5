#include "skinwbc/model/sin_cos.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>

namespace skinwbc::model {

namespace {
// sin r = r + r z (c3 + z (c5 + ... + z c17)), cos r = 1 + z (c2 + z (c4 + ... + z c16)), z = r^2
constexpr double kSin[] = {1.0 / 355687428096000.0, -1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0,
                           1.0 / 362880.0,          -1.0 / 5040.0,          1.0 / 120.0,        -1.0 / 6.0};
constexpr double kCos[] = {1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0,
                           1.0 / 40320.0,          -1.0 / 720.0,         1.0 / 24.0,        -0.5};
}  // namespace

// x = k pi/2 + r, |r| <= pi/4 (Cody-Waite: pi/2 = C1 + C2, C1 of 33 bits, so k C1 is exact for
// |k| < 2^20); k rounded by adding 1.5 2^52, whose low mantissa bits are then k mod 4. Taylor
// series to r^17 and r^16, whose next terms are under 1e-17. No branch: the quadrant's swap and
// signs are bit masks, so the loop vectorises.
void sin_cos(const double* __restrict x, double* __restrict s, double* __restrict c, std::size_t n) {
  constexpr double C1 = 1.5707963267341256, C2 = 6.077100506506192e-11, two_over_pi = 0.6366197723675814, round = 6755399441055744.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = x[i] * two_over_pi + round, k = t - round;
    const double r = (x[i] - k * C1) - k * C2, z = r * r;
    double ps = kSin[0], pc = kCos[0];  // Horner, highest power first
    for (std::size_t e = 1; e < std::size(kSin); ++e) ps = ps * z + kSin[e];
    for (std::size_t e = 1; e < std::size(kCos); ++e) pc = pc * z + kCos[e];
    const double sr = r + r * z * ps, cr = 1.0 + z * pc;
    const auto q = std::bit_cast<std::uint64_t>(t);  // its low bits: k mod 4
    const std::uint64_t swap = (q & 1u) * ~std::uint64_t{0}, bs = std::bit_cast<std::uint64_t>(sr), bc = std::bit_cast<std::uint64_t>(cr);
    const std::uint64_t ss = bs ^ ((bs ^ bc) & swap), cc = bc ^ ((bs ^ bc) & swap);
    s[i] = std::bit_cast<double>(ss ^ ((q & 2u) << 62));
    c[i] = std::bit_cast<double>(cc ^ (((q + 1u) & 2u) << 62));
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::abs(x[i]) <= 1e5)) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
}

}  // namespace skinwbc::model
