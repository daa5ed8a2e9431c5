// Turns fuzzer bytes into a CAN frame: [id lo, id hi | flags<<3, len, payload...].
#pragma once
#include <cstddef>
#include <cstdint>

#include "skinwbc/proto/can_frame.hpp"

inline bool frame_from_bytes(const std::uint8_t* d, std::size_t n, skinwbc::proto::CanFrame& f) {
  if (n < 3) return false;
  f.id = static_cast<std::uint32_t>(d[0] | ((d[1] & 0x07u) << 8)) | ((d[1] & 0x80u) ? 0x800u : 0u);
  f.flags = static_cast<std::uint8_t>((d[1] >> 3) & 0x0Fu);
  f.len = d[2];  // may be out of range on purpose; the payload array is always 64 bytes
  for (std::size_t i = 0; i < 64; ++i) f.data[i] = i + 3 < n ? d[i + 3] : 0;
  return true;
}
