// CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320): NV config blocks and firmware images.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace skinwbc {

namespace detail {
// A 16-entry (nibble) table: 64 bytes instead of 1 KiB, which matters on a 32 KiB flash budget.
constexpr std::array<std::uint32_t, 16> make_crc32_nibbles() {
  std::array<std::uint32_t, 16> t{};
  for (std::uint32_t i = 0; i < 16; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 4; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 16> kCrc32Nibbles = make_crc32_nibbles();
}  // namespace detail

// Incremental: crc32_update(crc32_update(0, a), b) == crc32(a ++ b).
constexpr std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t n) {
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) {
    crc = detail::kCrc32Nibbles[(crc ^ data[i]) & 0xFu] ^ (crc >> 4);
    crc = detail::kCrc32Nibbles[(crc ^ (data[i] >> 4)) & 0xFu] ^ (crc >> 4);
  }
  return ~crc;
}
constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t n) { return crc32_update(0, data, n); }

}  // namespace skinwbc
