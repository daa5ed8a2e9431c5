// The simulator -> posix boards sensor channel: one POSIX shared-memory object holding, per CAN
// address, the raw front-end readings a board samples (skin: 16 triangles x 12 taxels of raw
// capacitance counts; F/T: 6 raw strain-gauge ADC counts). The simulator writes, the boards read,
// each slot under a seqlock (an odd sequence number while it is written). Freestanding: the
// layout and the protocol only; mapping the object is the OS side's.
// Each address has two slots, by the parity of the reading's cycle, so that in lock step a board
// answering SYNC k reads the physics of cycle k - 1 (complete before SYNC k was sent) however the
// simulator's step for k and the board's wake-up are scheduled: the bench stays deterministic.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>

namespace skinwbc::simshm {

inline constexpr std::uint32_t kMagic = 0x53484b53;  // "SKHS"
inline constexpr std::uint32_t kVersion = 2;
inline constexpr int kSlots = 16;  // CAN addresses 0..15
inline constexpr int kSkinValues = 16 * 12;
inline constexpr const char* kDefaultName = "/skinwbc-sensors";

struct Reading {
  std::uint32_t cycle = 0;                        // lock step: the SYNC cycle whose step wrote it; else the step count
  std::array<std::uint16_t, kSkinValues> skin{};  // triangle-major
  std::array<std::uint16_t, 6> strain{};
};

struct Slot {
  std::atomic<std::uint32_t> seq{0};  // 0: never written; odd: being written
  Reading r;
};

struct Layout {
  std::uint32_t magic = kMagic, version = kVersion, size = sizeof(Layout), slots = kSlots;
  std::array<std::array<Slot, 2>, kSlots> slot;  // [address][cycle & 1]
};

// The writer's side (one writer per slot).
inline void write(Slot& s, const Reading& r) {
  const std::uint32_t q = s.seq.load(std::memory_order_relaxed);
  s.seq.store(q + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  s.r = r;
  std::atomic_thread_fence(std::memory_order_release);
  s.seq.store(q + 2, std::memory_order_release);
}

// The reader's side: a consistent copy, or false (never written, or still torn after `tries`).
inline bool read(const Slot& s, Reading& out, int tries = 64) {
  for (int k = 0; k < tries; ++k) {
    const std::uint32_t a = s.seq.load(std::memory_order_acquire);
    if (a == 0) return false;
    if (a & 1u) continue;
    out = s.r;
    std::atomic_thread_fence(std::memory_order_acquire);
    if (s.seq.load(std::memory_order_relaxed) == a) return true;
  }
  return false;
}

// An address's latest reading (the newer of its two slots, wrap-aware), or false.
inline bool read_latest(const std::array<Slot, 2>& s, Reading& out) {
  Reading a, b;
  const bool ha = read(s[0], a), hb = read(s[1], b);
  if (!ha && !hb) return false;
  out = !hb || (ha && static_cast<std::int32_t>(a.cycle - b.cycle) > 0) ? a : b;
  return true;
}

// The reading of exactly `cycle`, or false (not written yet, or overwritten by a later one).
inline bool read_cycle(const std::array<Slot, 2>& s, std::uint32_t cycle, Reading& out) { return read(s[cycle & 1u], out) && out.cycle == cycle; }

}  // namespace skinwbc::simshm
