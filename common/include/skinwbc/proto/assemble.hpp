// Logical samples that span several frames: a skin triangle (2 classic frames) and an F/T wrench
// (force + torque frames). Split and join, with loss detection through the shared sequence counter.
#pragma once
#include <array>
#include <cstdint>

#include "skinwbc/proto/codec.hpp"

namespace skinwbc::proto {

struct SkinTriangleSample {
  std::uint8_t triangle = 0;
  std::uint8_t seq = 0;  // 6 bits
  std::array<std::uint8_t, kTaxelsPerTriangle> taxel{};
  std::uint16_t out_of_range = 0;
  std::uint8_t errors = 0;
  bool last = false;  // the board's sample ends with this triangle
};

struct SkinFramePair {
  SkinTaxelsLo lo;
  SkinTaxelsHi hi;
};

constexpr SkinFramePair split(const SkinTriangleSample& s) {
  SkinFramePair p;
  p.lo.triangle = p.hi.triangle = s.triangle;
  p.lo.seq = p.hi.seq = s.seq;
  for (std::size_t i = 0; i < 7; ++i) p.lo.taxel[i] = s.taxel[i];
  for (std::size_t i = 0; i < 5; ++i) p.hi.taxel[i] = s.taxel[7 + i];
  p.hi.out_of_range = s.out_of_range;
  p.hi.errors = s.errors;
  p.hi.last = s.last;
  return p;
}

// Joins Lo/Hi frames of the triangles of one board. Feed frames in any order; a sample is complete
// when both halves with the same seq have arrived. A half replaced before its partner came counts
// as lost.
class SkinAssembler {
 public:
  // Returns true and fills `out` when this frame completes a triangle.
  constexpr bool push(const SkinTaxelsLo& lo, SkinTriangleSample& out) {
    Slot& s = slots_[lo.triangle];
    if (s.have_lo) ++lost_;
    s.lo = lo;
    s.have_lo = true;
    return try_join(s, out);
  }
  constexpr bool push(const SkinTaxelsHi& hi, SkinTriangleSample& out) {
    Slot& s = slots_[hi.triangle];
    if (s.have_hi) ++lost_;
    s.hi = hi;
    s.have_hi = true;
    return try_join(s, out);
  }
  constexpr std::uint32_t lost_halves() const { return lost_; }

 private:
  struct Slot {
    SkinTaxelsLo lo{};
    SkinTaxelsHi hi{};
    bool have_lo = false, have_hi = false;
  };
  constexpr bool try_join(Slot& s, SkinTriangleSample& out) {
    if (!s.have_lo || !s.have_hi) return false;
    if (s.lo.seq != s.hi.seq) {  // keep the newer half, drop the older one
      const bool lo_newer = static_cast<std::uint8_t>((s.lo.seq - s.hi.seq) & 63u) < 32u;
      (lo_newer ? s.have_hi : s.have_lo) = false;
      ++lost_;
      return false;
    }
    out.triangle = s.lo.triangle;
    out.seq = s.lo.seq;
    for (std::size_t i = 0; i < 7; ++i) out.taxel[i] = s.lo.taxel[i];
    for (std::size_t i = 0; i < 5; ++i) out.taxel[7 + i] = s.hi.taxel[i];
    out.out_of_range = s.hi.out_of_range;
    out.errors = s.hi.errors;
    out.last = s.hi.last;
    s.have_lo = s.have_hi = false;
    return true;
  }
  std::array<Slot, kTrianglesPerBoard> slots_{};
  std::uint32_t lost_ = 0;
};

struct FtSample {
  std::array<std::int16_t, 6> q15{};  // Fx Fy Fz Tx Ty Tz, Q15 of full scale
  std::uint8_t seq = 0;
  std::uint8_t saturated = 0;  // bit i: axis i
};

struct FtFramePair {
  FtForce force;
  FtTorque torque;
};

constexpr FtFramePair split(const FtSample& s) {
  FtFramePair p;
  for (std::size_t i = 0; i < 3; ++i) {
    p.force.value[i] = s.q15[i];
    p.torque.value[i] = s.q15[3 + i];
  }
  p.force.seq = p.torque.seq = s.seq;
  p.force.saturated = static_cast<std::uint8_t>(s.saturated & 7u);
  p.torque.saturated = static_cast<std::uint8_t>((s.saturated >> 3) & 7u);
  return p;
}

// Pairs force and torque frames of one sensor by seq, and counts samples lost on the way
// (gaps in seq between consecutive complete samples).
class FtAssembler {
 public:
  constexpr bool push(const FtForce& f, FtSample& out) {
    force_ = f;
    have_force_ = true;
    return try_join(out);
  }
  constexpr bool push(const FtTorque& t, FtSample& out) {
    torque_ = t;
    have_torque_ = true;
    return try_join(out);
  }
  constexpr std::uint32_t lost() const { return lost_; }
  constexpr std::uint32_t samples() const { return samples_; }

 private:
  constexpr bool try_join(FtSample& out) {
    if (!have_force_ || !have_torque_ || force_.seq != torque_.seq) return false;
    if (samples_ > 0) lost_ += static_cast<std::uint8_t>(force_.seq - last_seq_ - 1u);
    last_seq_ = force_.seq;
    ++samples_;
    for (std::size_t i = 0; i < 3; ++i) {
      out.q15[i] = force_.value[i];
      out.q15[3 + i] = torque_.value[i];
    }
    out.seq = force_.seq;
    out.saturated = static_cast<std::uint8_t>(force_.saturated | (torque_.saturated << 3));
    have_force_ = have_torque_ = false;
    return true;
  }
  FtForce force_{};
  FtTorque torque_{};
  bool have_force_ = false, have_torque_ = false;
  std::uint8_t last_seq_ = 0;
  std::uint32_t lost_ = 0, samples_ = 0;
};

}  // namespace skinwbc::proto
