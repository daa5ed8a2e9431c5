// The message registry and the frame dispatcher.
#pragma once
#include <cstdint>

#include "skinwbc/proto/messages.hpp"

namespace skinwbc::proto {

template <class... Ts>
struct TypeList {
  static constexpr std::size_t size = sizeof...(Ts);
};

using AllMessages =
    TypeList<Sync, JointPosition, JointVelocity, JointTorque, TorqueCommand, FtForce, FtTorque, FtRawLo, FtRawHi, SkinTaxelsLo, SkinTaxelsHi,
             SkinTriangleAverage, SkinTrianglesFd, Ping, PingReply, GetSerial, SerialReply, SetAddress, AddressReply, SetTxMode, GetTxMode,
             TxModeReply, FtSetMatrix, FtGetMatrix, FtMatrixReply, FtSetFullScale, FtGetFullScale, FtFullScaleReply, FtSetTare, FtGetTare,
             FtTareReply, FtTareNow, SkinSetBoard, SkinGetBoard, SkinBoardReply, SkinSetTriangle, SkinGetTriangle, SkinTriangleReply, SaveConfig, Ack,
             Heartbeat, ErrorReply, BootEnter, BootGetState, BootState, BootBegin, BootData, BootQuery, BootAck, BootEnd, BootVerified, BootCommit,
             BootRollback, BootReboot, BootError>;

namespace detail {

// Every field fits the payload and no two fields overlap.
template <class M>
constexpr bool fields_disjoint(std::array<std::uint8_t, kFdMaxLen>& used, unsigned base, unsigned limit_bits) {
  bool ok = true;
  const M probe{};
  for_each_leaf<M>(probe, base, [&](const auto& f, const auto&, unsigned start) {
    if (start == kIdNibble) {
      ok = ok && f.width == 4 && f.min >= 0 && f.max <= 15;
      return;
    }
    if (f.width == 0 || f.width > 32 || start + f.width > limit_bits) {
      ok = false;
      return;
    }
    if (get_bits(used.data(), start, f.width) != 0) ok = false;
    put_bits(used.data(), start, f.width, ~0ull);
    const std::int64_t lo = f.min < 0 ? -(std::int64_t{1} << (f.width - 1)) : 0;
    const std::int64_t hi = f.min < 0 ? (std::int64_t{1} << (f.width - 1)) - 1 : (std::int64_t{1} << f.width) - 1;
    if (f.min < lo || f.max > hi || f.min > f.max) ok = false;
  });
  return ok;
}

template <class M>
constexpr bool layout_ok() {
  std::array<std::uint8_t, kFdMaxLen> used{};
  if (M::info.disc_bits) put_bits(used.data(), M::info.disc_bit, M::info.disc_bits, ~0ull);
  const bool len_ok = M::info.fd ? is_fd_length(M::info.len) : M::info.len <= kClassicMaxLen;
  const bool id_ok = is_polling(M::info.cls) || M::info.id_low == kAnyLow || M::info.id_low <= 15;
  return len_ok && id_ok && fields_disjoint<M>(used, 0, M::info.len * 8u);
}

template <class A, class B>
constexpr bool same_identity() {
  if (A::info.cls != B::info.cls) return false;
  if (!is_polling(A::info.cls) && A::info.id_low != kAnyLow && B::info.id_low != kAnyLow && A::info.id_low != B::info.id_low) return false;
  if (A::info.disc_bits && B::info.disc_bits) {
    // Distinct when the two discriminators disagree on a payload bit they both fix.
    const unsigned lo = A::info.disc_bit > B::info.disc_bit ? A::info.disc_bit : B::info.disc_bit;
    const unsigned ha = A::info.disc_bit + A::info.disc_bits, hb = B::info.disc_bit + B::info.disc_bits;
    const unsigned hi = ha < hb ? ha : hb;
    for (unsigned bit = lo; bit < hi; ++bit) {
      const unsigned a = (A::info.disc_value >> (bit - A::info.disc_bit)) & 1u;
      const unsigned b = (B::info.disc_value >> (bit - B::info.disc_bit)) & 1u;
      if (a != b) return false;
    }
  }
  return true;
}

template <class A, class... Rest>
constexpr bool unique_with() {
  return (!same_identity<A, Rest>() && ...);
}

template <class... Ts>
constexpr bool all_unique(TypeList<Ts...>) {
  constexpr std::size_t n = sizeof...(Ts);
  bool ok = true;
  std::size_t i = 0;
  // Pairwise over the list.
  (([&]<class A>(A*) {
     std::size_t j = 0;
     ((ok = ok && (j++ <= i || !same_identity<A, Ts>())), ...);
     ++i;
   }(static_cast<Ts*>(nullptr))),
   ...);
  return ok && n > 0;
}

template <class... Ts>
constexpr bool all_layouts_ok(TypeList<Ts...>) {
  return (layout_ok<Ts>() && ...);
}

}  // namespace detail

static_assert(detail::all_layouts_ok(AllMessages{}), "a message's fields overlap or leave its payload");
static_assert(detail::all_unique(AllMessages{}), "two messages share an identifier and discriminator");

// Decodes `f` as whichever message it is and calls `visit(const Decoded<M>&)`.
// Returns Error::none when a message was decoded, or why the frame was rejected.
template <class Visitor, class... Ts>
constexpr Error dispatch_in(const CanFrame& f, Visitor&& visit, TypeList<Ts...>) {
  if (const Error e = check_frame(f); e != Error::none) return e;
  Error result = Error::unknown_message;
  bool done = false;
  (([&] {
     if (done || !matches<Ts>(f)) return;
     done = true;
     const auto d = decode<Ts>(f);
     if (!d) {
       result = d.error();
       return;
     }
     visit(*d);
     result = Error::none;
   }()),
   ...);
  return result;
}

template <class Visitor>
constexpr Error dispatch(const CanFrame& f, Visitor&& visit) {
  return dispatch_in(f, visit, AllMessages{});
}

// Name of the message a frame is (by identifier and discriminator), or nullptr.
template <class... Ts>
constexpr const MessageInfo* identify_in(const CanFrame& f, TypeList<Ts...>) {
  const MessageInfo* info = nullptr;
  ((info == nullptr && matches<Ts>(f) ? (info = &Ts::info, 0) : 0), ...);
  return info;
}
constexpr const MessageInfo* identify(const CanFrame& f) { return identify_in(f, AllMessages{}); }

}  // namespace skinwbc::proto
