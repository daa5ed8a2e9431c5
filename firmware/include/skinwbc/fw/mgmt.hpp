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

// Answers a command this board type does not implement.
template <class M, std::size_t N>
void not_supported(const BoardCommon& b, FrameQueue<N>& out) {
  if constexpr (M::info.cls == proto::MsgClass::board_mgmt && M::info.dir == proto::Direction::to_board)
    out.emit(proto::ErrorReply{M::info.disc_value, proto::BoardError::not_supported}, *b.address, proto::kHostAddress);
}

// Period bookkeeping: true once per elapsed period. A caller that woke late gets the missed
// periods one call at a time (up to kMaxCatchUp); further behind, the schedule restarts from now.
inline constexpr std::uint32_t kMaxCatchUp = 32;
inline bool due(std::uint32_t& next_us, std::uint32_t now_us, std::uint32_t period_us) {
  const std::int32_t late = static_cast<std::int32_t>(now_us - next_us);
  if (late < 0) return false;
  next_us = static_cast<std::uint32_t>(late) >= kMaxCatchUp * period_us ? now_us + period_us : next_us + period_us;
  return true;
}

}  // namespace skinwbc::fw
