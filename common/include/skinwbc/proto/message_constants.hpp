// The protocol's constants and enums, shared by every message class (messages.hpp includes it).
#pragma once

#include <cstddef>
#include <cstdint>

namespace skinwbc::proto {

inline constexpr std::uint8_t kProtocolVersion = 2;  // 2: lock-step samples name their SYNC; skin samples mark their last triangle
inline constexpr std::size_t kTaxelsPerTriangle = 12;
inline constexpr std::size_t kTrianglesPerBoard = 16;
inline constexpr std::size_t kJointsPerFrame = 3;  // joints per motor-board frame (and per board)
inline constexpr std::size_t kFtChannels = 6;
inline constexpr std::size_t kFdTrianglesPerFrame = 4;

enum class BoardType : std::uint8_t { unknown = 0, skin = 1, ft = 2, motor = 3 };
// The one board-kind enum's names: the config's `type`, the tools' columns, the images' headers.
constexpr const char* board_type_name(BoardType t) {
  switch (t) {
    case BoardType::skin: return "skin";
    case BoardType::ft: return "ft";
    case BoardType::motor: return "motor";
    default: return "unknown";
  }
}
enum class BoardState : std::uint8_t { app = 0, bootloader = 1, safe = 2 };
// Skin boards: off, taxels (every taxel, ~50 Hz), average (one value per triangle, ~500 Hz).
// F/T boards: off (stop), calibrated, raw, both.
enum class TxMode : std::uint8_t { off = 0, taxels_or_calibrated = 1, average_or_raw = 2, both = 3 };
enum class BoardError : std::uint8_t {
  none = 0,
  unknown_command = 1,
  bad_argument = 2,
  not_supported = 3,
  nv_failure = 4,
  busy = 5,
  wrong_serial = 6,
};

// Skin taxel error bits.
inline constexpr std::uint8_t kSkinNotConnected = 1u << 0;
inline constexpr std::uint8_t kSkinNoAck = 1u << 1;

}  // namespace skinwbc::proto
