// The HAL the board apps call, as C++20 concepts: each board (boards/*) supplies types that model
// them, and the app loops are templates over those types. Static binding: no vtables, no heap,
// everything inlines on a 64 KiB MCU, and the host tests plug in fakes the same way.
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "skinwbc/proto/can_frame.hpp"

namespace skinwbc::fw::hal {

using proto::CanFrame;

enum class BusState : std::uint8_t { active, passive, bus_off };

struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  // 1 bits must match
};

// CAN port: classic and FD frames, acceptance filters, error state.
template <class T>
concept CanPort = requires(T& c, const CanFrame& tx, CanFrame& rx, const CanFilter& f, std::size_t i) {
  { c.send(tx) } -> std::same_as<bool>;     // false: TX mailbox/queue full
  { c.receive(rx) } -> std::same_as<bool>;  // false: nothing pending
  { c.set_filter(i, f) } -> std::same_as<bool>;
  { c.state() } -> std::same_as<BusState>;
  { c.error_count() } -> std::same_as<std::uint8_t>;
  { c.fd_capable() } -> std::same_as<bool>;
};

// Time: a free-running microsecond clock and a periodic tick to wait on.
template <class T>
concept Clock = requires(T& c, std::uint32_t period_us) {
  { c.now_us() } -> std::same_as<std::uint32_t>;
  { c.wait_tick(period_us) } -> std::same_as<void>;  // sleeps until the next multiple of period_us
};

// Capacitive front-end (one AD7147-class chip per triangle, 12 stages).
struct TriangleReading {
  std::uint16_t raw[12];  // CDC counts
  bool connected;
  bool acked;
};
template <class T>
concept CapacitiveFrontEnd = requires(T& fe, std::uint8_t triangle, TriangleReading& r) {
  { fe.read(triangle, r) } -> std::same_as<void>;
};

// Strain front-end: 6 raw 16-bit ADC channels, and a per-channel offset DAC.
template <class T>
concept StrainFrontEnd = requires(T& fe, std::uint16_t (&raw)[6], std::uint8_t ch, std::uint16_t dac) {
  { fe.read(raw) } -> std::same_as<void>;
  { fe.set_offset_dac(ch, dac) } -> std::same_as<void>;
};

// Non-volatile config block; the apps add magic, version and CRC (config_store.hpp).
template <class T>
concept NvStore = requires(T& nv, std::uint8_t* buf, const std::uint8_t* cbuf, std::size_t n) {
  { nv.read(buf, n) } -> std::same_as<bool>;
  { nv.write(cbuf, n) } -> std::same_as<bool>;
  { nv.capacity() } -> std::same_as<std::size_t>;
};

template <class T>
concept Watchdog = requires(T& w) {
  { w.kick() } -> std::same_as<void>;
};

struct Identity {
  std::uint32_t serial = 0;
  std::uint8_t hw_rev = 0;
  std::uint8_t fw_major = 0, fw_minor = 0, fw_patch = 0;
  std::uint8_t default_address = 1;
};

}  // namespace skinwbc::fw::hal
