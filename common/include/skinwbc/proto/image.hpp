// Firmware image format: a 64-byte header, then the payload. The header names the board type, the
// hardware revisions it runs on, the version and the payload's size and CRC, and has its own CRC.
#pragma once
#include <cstdint>
#include <cstring>

#include "skinwbc/common/crc32.hpp"
#include "skinwbc/proto/messages.hpp"

namespace skinwbc::proto {

inline constexpr std::uint32_t kImageMagic = 0x42574B53u;  // "SKWB"
inline constexpr std::uint8_t kImageFlagPosix = 1u << 0;   // payload is a Linux executable

struct ImageHeader {
  std::uint32_t magic = kImageMagic;
  std::uint16_t header_version = 1;
  std::uint8_t board_type = 0;    // proto::BoardType
  std::uint8_t hw_compat = 0xFF;  // bit r: runs on hardware revision r (0xFF: any)
  std::uint8_t major = 0, minor = 0, patch = 0, flags = 0;
  std::uint32_t payload_size = 0;
  std::uint32_t payload_crc = 0;
  std::uint8_t build_id[16] = {};
  std::uint8_t reserved[24] = {};
  std::uint32_t header_crc = 0;  // CRC-32 of the 60 bytes before it

  std::uint32_t compute_crc() const { return crc32(reinterpret_cast<const std::uint8_t*>(this), 60); }
  bool self_consistent() const { return magic == kImageMagic && header_version == 1 && header_crc == compute_crc(); }
  bool runs_on(BoardType t, std::uint8_t hw_rev) const {
    return board_type == static_cast<std::uint8_t>(t) && (hw_rev >= 8 || (hw_compat & (1u << hw_rev)));
  }
};
static_assert(sizeof(ImageHeader) == 64);

}  // namespace skinwbc::proto
