// CAN frame, 11-bit identifier layout and addresses (classic CAN 2.0A and CAN FD).
#pragma once
#include <array>
#include <cstdint>

namespace skinwbc::proto {

// Identifier bits [10:8].
enum class MsgClass : std::uint8_t {
  motor_polling = 0,   // host -> motor board, [3:0] = destination
  motor_periodic = 1,  // motor board -> host, [3:0] = message type
  board_mgmt = 2,      // sensor-board management, [3:0] = destination
  ft_periodic = 3,     // F/T board -> host, [3:0] = message type
  skin_periodic = 4,   // skin board -> host, [3:0] = triangle
  sync = 5,            // clock master -> all, [3:0] = message type
  reserved = 6,
  bootloader = 7,  // [3:0] = destination; messages come with the [flash] issue
};

inline constexpr std::uint8_t kHostAddress = 0;
inline constexpr std::uint8_t kBroadcastAddress = 15;
inline constexpr std::uint8_t kMinBoardAddress = 1;
inline constexpr std::uint8_t kMaxBoardAddress = 14;

constexpr bool is_polling(MsgClass c) { return c == MsgClass::motor_polling || c == MsgClass::board_mgmt || c == MsgClass::bootloader; }

inline constexpr std::uint8_t kFlagFd = 1u << 0;   // CAN FD frame
inline constexpr std::uint8_t kFlagRtr = 1u << 1;  // remote transmission request
inline constexpr std::uint8_t kFlagErr = 1u << 2;  // error frame
inline constexpr std::uint8_t kFlagEff = 1u << 3;  // 29-bit extended identifier
inline constexpr std::uint8_t kFlagBrs = 1u << 4;  // FD bit-rate switch

inline constexpr std::uint8_t kClassicMaxLen = 8;
inline constexpr std::uint8_t kFdMaxLen = 64;

struct CanFrame {
  std::uint32_t id = 0;  // 11-bit identifier
  std::uint8_t len = 0;  // payload bytes
  std::uint8_t flags = 0;
  std::array<std::uint8_t, kFdMaxLen> data{};
};

constexpr std::uint32_t make_id(MsgClass c, std::uint8_t src, std::uint8_t low) {
  return (static_cast<std::uint32_t>(c) << 8) | (static_cast<std::uint32_t>(src & 0xFu) << 4) | (low & 0xFu);
}
constexpr MsgClass id_class(std::uint32_t id) { return static_cast<MsgClass>((id >> 8) & 0x7u); }
constexpr std::uint8_t id_source(std::uint32_t id) { return static_cast<std::uint8_t>((id >> 4) & 0xFu); }
constexpr std::uint8_t id_low(std::uint32_t id) { return static_cast<std::uint8_t>(id & 0xFu); }

// Valid CAN FD payload lengths.
constexpr bool is_fd_length(std::uint8_t n) { return n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64; }
constexpr std::uint8_t fd_round_up(std::uint8_t n) {
  constexpr std::uint8_t sizes[] = {8, 12, 16, 20, 24, 32, 48, 64};
  if (n <= 8) return n;
  for (std::uint8_t s : sizes)
    if (n <= s) return s;
  return 64;
}

}  // namespace skinwbc::proto
