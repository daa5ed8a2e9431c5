// Board-management commands that every sensor board answers the same way.
#pragma once
#include <cstdint>
#include <type_traits>

#include "skinwbc/fw/frame_queue.hpp"
#include "skinwbc/fw/hal.hpp"

namespace skinwbc::fw {

inline constexpr std::uint32_t kHeartbeatPeriodUs = 100000;

struct BoardCommon {
  proto::BoardType type = proto::BoardType::unknown;
  hal::Identity id{};
  std::uint8_t* address = nullptr;  // lives in the app's config (saved with it)
  proto::BoardState state = proto::BoardState::app;
  bool save_requested = false;
  void (*enter_bootloader)() = nullptr;  // the board's way into its bootloader (BootEnter); null: none
  std::uint32_t next_heartbeat_us = 0;
};

// True when the frame is a management command for this board (its address or broadcast).
inline bool addressed_to(const proto::CanFrame& f, std::uint8_t address) {
  if (proto::id_class(f.id) != proto::MsgClass::board_mgmt || proto::id_source(f.id) != proto::kHostAddress) return false;
  const std::uint8_t dst = proto::id_low(f.id);
  return dst == address || dst == proto::kBroadcastAddress;
}

// Handles the commands common to every board. Returns true when `d` was one of them.
template <class D, std::size_t N>
bool handle_common(const D& d, BoardCommon& b, FrameQueue<N>& out) {
  using M = decltype(D::msg);
  using namespace proto;
  const std::uint8_t me = *b.address;
  if constexpr (std::is_same_v<M, Ping>) {
    out.emit(PingReply{b.type, kProtocolVersion, b.id.fw_major, b.id.fw_minor, b.id.fw_patch, b.state}, me, kHostAddress);
    return true;
  } else if constexpr (std::is_same_v<M, GetSerial>) {
    out.emit(SerialReply{b.id.serial, b.id.hw_rev}, me, kHostAddress);
    return true;
  } else if constexpr (std::is_same_v<M, SetAddress>) {
    if (d.msg.serial != b.id.serial) {
      if (d.dst != kBroadcastAddress) out.emit(ErrorReply{SetAddress::info.disc_value, BoardError::wrong_serial}, me, kHostAddress);
      return true;  // another board's
    }
    *b.address = d.msg.address;
    out.emit(AddressReply{d.msg.address}, d.msg.address, kHostAddress);
    return true;
  } else if constexpr (std::is_same_v<M, SaveConfig>) {
    b.save_requested = true;  // the loop writes NV and answers Ack or ErrorReply
    return true;
  } else {
    return false;
  }
}

template <std::size_t N>
void heartbeat(BoardCommon& b, std::uint32_t now_us, std::uint8_t can_errors, FrameQueue<N>& out) {
  if (static_cast<std::int32_t>(now_us - b.next_heartbeat_us) < 0) return;
  b.next_heartbeat_us = now_us + kHeartbeatPeriodUs;
  out.emit(proto::Heartbeat{b.state, now_us / 1000u, can_errors}, *b.address, proto::kHostAddress);
}

// Decodes a management frame addressed to this board against the board's own command list, and
// answers anything else with ErrorReply: not supported (a command of another board type), unknown
// command, or bad argument (malformed). Only the listed commands' decoders are instantiated.
template <class Commands, class Handle, std::size_t N>
void dispatch_commands(const proto::CanFrame& f, const BoardCommon& b, FrameQueue<N>& out, Handle&& handle) {
  if (!addressed_to(f, *b.address)) return;
  const proto::Error e = proto::dispatch_in(f, handle, Commands{});
  if (e == proto::Error::none || f.len == 0) return;
  const auto opcode = static_cast<std::uint8_t>(f.data[0] & 0x7Fu);
  if (f.data[0] & 0x80u) return;  // a reply from another board: not for us to answer
  proto::BoardError why = proto::BoardError::bad_argument;
  if (e == proto::Error::unknown_message) {
    const proto::MessageInfo* info = proto::identify(f);
    why = info ? proto::BoardError::not_supported : proto::BoardError::unknown_command;
  }
  out.emit(proto::ErrorReply{opcode, why}, *b.address, proto::kHostAddress);
}

// Period bookkeeping: true once per elapsed period. A caller that woke late gets the missed
// periods one call at a time (up to kMaxCatchUp); further behind, the schedule restarts from now.
// In lock step (`skip_late`) time is the SYNC count: a period whose SYNC was lost is skipped, and
// the schedule keeps its phase, so every sample answers a SYNC on its grid.
inline constexpr std::uint32_t kMaxCatchUp = 64;
inline bool due(std::uint32_t& next_us, std::uint32_t now_us, std::uint32_t period_us, bool skip_late = false) {
  const std::int32_t late = static_cast<std::int32_t>(now_us - next_us);
  if (late < 0) return false;
  if (skip_late) {
    next_us += (static_cast<std::uint32_t>(late) / period_us + 1) * period_us;
    return static_cast<std::uint32_t>(late) % period_us == 0;  // on the grid
  }
  next_us = static_cast<std::uint32_t>(late) >= kMaxCatchUp * period_us ? now_us + period_us : next_us + period_us;
  return true;
}

// A periodic schedule that starts at its first call (so the first step after a start or a mode
// change samples at once instead of catching up from time 0).
struct Schedule {
  std::uint32_t next_us = 0;
  bool started = false;
  bool due_at(std::uint32_t now_us, std::uint32_t period_us, bool skip_late = false) {
    if (!started) next_us = now_us, started = true;
    return due(next_us, now_us, period_us, skip_late);
  }
  void restart() { started = false; }
};

}  // namespace skinwbc::fw
