// Random, valid messages drawn from the schema's ranges (for property tests and fuzz seeds).
#pragma once
#include <random>

#include "../../common/schema_fill.hpp"

namespace skinwbc::proto::testing {

template <class M>
M random_message(std::mt19937_64& rng) {
  M m{};
  fill_fields(m, [&](std::int64_t lo, std::int64_t hi) { return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng); });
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
