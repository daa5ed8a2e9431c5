// Random, valid messages drawn from the schema's ranges (for property tests and fuzz seeds).
#pragma once
#include <random>

#include "skinwbc/proto/codec.hpp"

namespace skinwbc::proto::testing {

template <class M>
void random_fill(M& m, std::mt19937_64& rng) {
  detail::for_each_field<M>([&](const auto& f) {
    using T = std::remove_cvref_t<decltype(m.*(f.member))>;
    using AT = detail::ArrayTraits<T>;
    using E = typename AT::elem;
    for (std::size_t i = 0; i < AT::size; ++i) {
      E* e;
      if constexpr (AT::is_array) e = &(m.*(f.member))[i];
      else e = &(m.*(f.member));
      if constexpr (detail::Record<E>) {
        random_fill(*e, rng);
      } else {
        std::uniform_int_distribution<std::int64_t> d(f.min, f.max);
        *e = detail::from_raw<E>(d(rng));
      }
    }
  });
}

inline void sanitize(SkinTrianglesFd& m) {
  for (std::size_t i = m.count; i < kFdTrianglesPerFrame; ++i) m.tri[i] = SkinFdTriangle{};
}
template <class M>
void sanitize(M&) {}

template <class M>
M random_message(std::mt19937_64& rng) {
  M m{};
  random_fill(m, rng);
  sanitize(m);
  return m;
}

// A random source/destination pair allowed for M's direction.
template <class M>
std::pair<std::uint8_t, std::uint8_t> random_addresses(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> board(kMinBoardAddress, kMaxBoardAddress);
  std::uniform_int_distribution<int> dst(kMinBoardAddress, kBroadcastAddress);
  if (M::info.dir == Direction::to_board) return {kHostAddress, static_cast<std::uint8_t>(dst(rng))};
  return {static_cast<std::uint8_t>(board(rng)), kHostAddress};
}

}  // namespace skinwbc::proto::testing
