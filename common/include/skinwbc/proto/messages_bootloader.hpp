// Class 7: the bootloader (flashing over CAN).
#pragma once

#include <array>
#include <cstdint>
#include <tuple>

#include "skinwbc/proto/message_constants.hpp"
#include "skinwbc/proto/schema.hpp"

namespace skinwbc::proto {

// ---------------------------------------------------------------------------------------------------
// Class 7: bootloader (flashing over CAN). Payload byte 0: opcode (< 0x40), data frame (0x40 | seq),
// or reply (0x80 | opcode). The data frame carries 7 bytes of image. The host sends up to
// kBootWindow data frames and a BootQuery; the board programs the window and answers with its next
// expected offset (go-back-N: frames after a gap are ignored).
#define SKINWBC_BOOT(Name, Op, Dir, Len, Doc) \
  static constexpr MessageInfo info { Name, MsgClass::bootloader, 0, Op, 8, 0, Len, false, Direction::Dir, "while flashing", Doc }

inline constexpr std::uint32_t kBootUnlock = 0xB007F1A5u;
inline constexpr std::uint8_t kBootWindow = 32;
inline constexpr std::uint8_t kBootDataBytes = 7;
enum class BootPhase : std::uint8_t { idle = 0, receiving = 1, verified = 2, failed = 3 };
enum class BootResult : std::uint8_t {
  ok = 0,
  bad_unlock = 1,
  too_large = 2,
  wrong_board = 3,
  bad_header = 4,
  crc_mismatch = 5,
  not_verified = 6,
  flash_error = 7,
  sequence = 8,
  truncated = 9,
  hw_incompatible = 10,
};

struct BootEnter {
  std::uint32_t unlock = 0;
  SKINWBC_BOOT("BootEnter", 0x01, to_board, 5, "Running app: reboot into the bootloader and stay. Needs kBootUnlock.");
  static constexpr auto schema() { return std::tuple{field(&BootEnter::unlock, "unlock", 8, 32, 0, UINT32_MAX, "0xB007F1A5")}; }
};
struct BootGetState {
  SKINWBC_BOOT("BootGetState", 0x02, to_board, 1, "Ask for the bootloader state. Answered by BootState.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootState {
  BoardState mode = BoardState::bootloader;
  BootPhase phase = BootPhase::idle;
  std::uint8_t active_slot = 0;
  std::uint8_t valid_slots = 0;                                          // bit s: slot s holds a valid image
  std::uint8_t version_major = 0, version_minor = 0, version_patch = 0;  // of the active image
  SKINWBC_BOOT("BootState", 0x82, to_host, 8, "Bootloader or app state, active slot and its version. Sent at boot too.");
  static constexpr auto schema() {
    return std::tuple{field(&BootState::mode, "mode", 8, 8, 0, 2, "0 app, 1 bootloader"),
                      field(&BootState::phase, "phase", 16, 8, 0, 3, "0 idle, 1 receiving, 2 verified, 3 failed"),
                      field(&BootState::active_slot, "active_slot", 24, 8, 0, 1, "A = 0, B = 1"),
                      field(&BootState::valid_slots, "valid_slots", 32, 8, 0, 3, "bit s: slot s valid"),
                      field(&BootState::version_major, "version_major", 40, 8, 0, 255, "active image version"),
                      field(&BootState::version_minor, "version_minor", 48, 8, 0, 255, ""),
                      field(&BootState::version_patch, "version_patch", 56, 8, 0, 255, "")};
  }
};
struct BootBegin {
  std::uint32_t size = 0;  // image bytes, header included
  std::uint32_t crc = 0;   // CRC-32 of the whole image
  SKINWBC_BOOT("BootBegin", 0x03, to_board, 8, "Start writing an image into the inactive slot. Answered by BootAck (offset 0) or BootError.");
  static constexpr auto schema() {
    return std::tuple{field(&BootBegin::size, "size", 8, 24, 1, 0xFFFFFF, "image bytes"),
                      field(&BootBegin::crc, "crc", 32, 32, 0, UINT32_MAX, "CRC-32 of the image")};
  }
};
struct BootData {
  std::uint8_t seq = 0;
  std::array<std::uint8_t, kBootDataBytes> data{};
  static constexpr MessageInfo info{"BootData",
                                    MsgClass::bootloader,
                                    0,
                                    1,
                                    2,
                                    6,
                                    8,
                                    false,
                                    Direction::to_board,
                                    "while flashing",
                                    "7 image bytes at offset 7 x n; seq = n mod 64 (a resent window never passes for the next)."};
  static constexpr auto schema() {
    return std::tuple{field(&BootData::seq, "seq", 0, 6, 0, 63, "(offset / 7) mod 64"),
                      field(&BootData::data, "data", 8, 8, 0, 255, "image bytes (the last frame is zero-padded)")};
  }
};
struct BootQuery {
  SKINWBC_BOOT("BootQuery", 0x04, to_board, 1, "Closes a window (and resumes after loss): program it, answer with BootAck.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootAck {
  std::uint32_t next_offset = 0;
  std::uint8_t window = kBootWindow;
  SKINWBC_BOOT("BootAck", 0x84, to_host, 5, "Everything before next_offset is written; send the next window from there.");
  static constexpr auto schema() {
    return std::tuple{field(&BootAck::next_offset, "next_offset", 8, 24, 0, 0xFFFFFF, "bytes written"),
                      field(&BootAck::window, "window", 32, 8, 1, 63, "frames per window")};
  }
};
struct BootEnd {
  SKINWBC_BOOT("BootEnd", 0x05, to_board, 1, "All sent: verify what was written. Answered by BootVerified or BootError.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootVerified {
  std::uint32_t crc = 0;
  std::uint8_t slot = 0;
  SKINWBC_BOOT("BootVerified", 0x85, to_host, 6, "The board's CRC over the written slot matches.");
  static constexpr auto schema() {
    return std::tuple{field(&BootVerified::crc, "crc", 8, 32, 0, UINT32_MAX, "CRC-32 the board computed"),
                      field(&BootVerified::slot, "slot", 40, 8, 0, 1, "slot written")};
  }
};
struct BootCommit {
  SKINWBC_BOOT("BootCommit", 0x06, to_board, 1, "Make the verified slot the active one. Answered by BootState.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootRollback {
  SKINWBC_BOOT("BootRollback", 0x07, to_board, 1, "Make the other valid slot active again. Answered by BootState.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootReboot {
  SKINWBC_BOOT("BootReboot", 0x08, to_board, 1, "Boot the active image now.");
  static constexpr auto schema() { return std::tuple{}; }
};
struct BootError {
  std::uint8_t opcode = 0;
  BootResult result = BootResult::ok;
  std::uint32_t detail = 0;
  SKINWBC_BOOT("BootError", 0xFF, to_host, 7, "A bootloader command failed; detail: offset, size or CRC as fits (too large: the slot's size).");
  static constexpr auto schema() {
    return std::tuple{field(&BootError::opcode, "opcode", 8, 8, 0, 63, "the command's opcode"),
                      field(&BootError::result, "result", 16, 8, 1, 10,
                            "1 bad unlock, 2 too large, 3 wrong board, 4 bad header, 5 CRC mismatch, 6 not verified, 7 flash error, "
                            "8 sequence, 9 truncated, 10 hardware incompatible"),
                      field(&BootError::detail, "detail", 24, 32, 0, UINT32_MAX, "offset, size or CRC")};
  }
};
#undef SKINWBC_BOOT

}  // namespace skinwbc::proto
