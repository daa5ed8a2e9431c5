// CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320): NV config blocks and firmware images.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace skinwbc {

namespace detail {
constexpr std::array<std::uint32_t, 256> make_crc32_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> kCrc32Table = make_crc32_table();
}  // namespace detail

// Incremental: crc32_update(crc32_update(0, a), b) == crc32(a ++ b).
constexpr std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t n) {
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = detail::kCrc32Table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}
constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t n) { return crc32_update(0, data, n); }

}  // namespace skinwbc
