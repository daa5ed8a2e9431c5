// Frame lengths on the wire, for bus-load accounting at a given bit rate.
//
// Classic frames (11-bit id): exact. SOF, id, RTR, IDE, r0, DLC, data and the CRC-15 are bit-stuffed
// (a complement bit after five equal bits, stuff bits counting toward the next run); then CRC
// delimiter, ACK slot, ACK delimiter, 7-bit EOF and 3-bit intermission, 13 bits unstuffed.
// CAN FD frames: an upper bound at the nominal rate (no bit-rate switch): header and data stuffed at
// worst case, CRC-17/21 with its fixed stuff bits.
#pragma once
#include <cstdint>

#include "skinwbc/proto/can_frame.hpp"

namespace skinwbc::proto {

namespace detail {
struct BitWriter {
  std::uint32_t bits = 0, stuffed = 0;
  int run = 0, last = -1;
  std::uint16_t crc = 0;
  bool crc_on = true;
  constexpr void put(int b) {
    if (crc_on) {  // CRC-15-CAN, polynomial 0x4599
      const int top = (crc >> 14) & 1;
      crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFF);
      if (top ^ b) crc ^= 0x4599;
    }
    emit(b);
  }
  constexpr void emit(int b) {
    ++bits;
    if (b == last) ++run;
    else run = 1, last = b;
    if (run == 5) {  // stuff bit
      ++bits;
      ++stuffed;
      last = !b;
      run = 1;
    }
  }
  constexpr void field(std::uint32_t v, int n) {
    for (int i = n - 1; i >= 0; --i) put(static_cast<int>((v >> i) & 1u));
  }
};
}  // namespace detail

constexpr std::uint32_t classic_frame_bits(const CanFrame& f) {
  detail::BitWriter w;
  w.put(0);                    // SOF
  w.field(f.id & 0x7FFu, 11);  // identifier
  w.put((f.flags & kFlagRtr) ? 1 : 0);
  w.put(0);  // IDE
  w.put(0);  // r0
  const std::uint32_t n = f.len > 8 ? 8 : f.len;
  w.field(n, 4);
  if (!(f.flags & kFlagRtr))
    for (std::uint32_t i = 0; i < n; ++i) w.field(f.data[i], 8);
  w.crc_on = false;
  const std::uint16_t crc = w.crc;
  for (int i = 14; i >= 0; --i) w.emit((crc >> i) & 1);
  return w.bits + 13;
}

constexpr std::uint32_t fd_frame_bits_upper(const CanFrame& f) {
  const std::uint32_t head = 1 + 11 + 1 + 1 + 1 + 1 + 1 + 1 + 4;  // SOF id RRS IDE FDF res BRS ESI DLC
  const std::uint32_t data = 8u * f.len;
  const std::uint32_t crc = f.len <= 16 ? 17 : 21;
  const std::uint32_t crc_field = 4 + crc + (4 + crc + 3) / 4;  // stuff count + CRC + fixed stuff bits
  return head + data + (head + data - 1) / 4 + crc_field + 13;
}

constexpr std::uint32_t frame_bits(const CanFrame& f) { return (f.flags & kFlagFd) ? fd_frame_bits_upper(f) : classic_frame_bits(f); }

}  // namespace skinwbc::proto
