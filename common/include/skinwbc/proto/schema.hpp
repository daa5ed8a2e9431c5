// The packet schema: every message is a plain struct plus a constexpr table that says where each
// member lives on the wire. The CAN codec, the DDS IDL generator and docs/protocol.md all read
// these tables, so the wire formats cannot drift apart.
//
// Layout: payload bits are numbered little-endian (bit b is bit b%8 of byte b/8); multi-bit fields
// are little-endian. Signed fields are two's complement. A field may instead sit in the identifier's
// low nibble (kIdNibble), e.g. the skin triangle index.
#pragma once
#include <array>
#include <cstdint>
#include <tuple>
#include <string_view>
#include <type_traits>

#include "skinwbc/common/expected.hpp"
#include "skinwbc/proto/can_frame.hpp"

namespace skinwbc::proto {

enum class Error : std::uint8_t {
  none = 0,
  extended_id,      // 29-bit identifier: the protocol is 11-bit only
  remote_frame,     // RTR frames are not used
  error_frame,      // a controller error frame, not a packet
  reserved_class,   // identifier class 6
  unknown_message,  // class is valid but no message matches type/opcode
  bad_length,       // payload length differs from the message's length
  reserved_bits,    // a bit that no field covers is set
  out_of_range,     // a field value is outside its documented range
  bad_address,      // source/destination not allowed for this message
  fd_mismatch,      // FD message in a classic frame or the reverse
  wrong_message,    // decode<M> called on a frame that is another message
};

constexpr const char* to_string(Error e) {
  switch (e) {
    case Error::none: return "none";
    case Error::extended_id: return "extended_id";
    case Error::remote_frame: return "remote_frame";
    case Error::error_frame: return "error_frame";
    case Error::reserved_class: return "reserved_class";
    case Error::unknown_message: return "unknown_message";
    case Error::bad_length: return "bad_length";
    case Error::reserved_bits: return "reserved_bits";
    case Error::out_of_range: return "out_of_range";
    case Error::bad_address: return "bad_address";
    case Error::fd_mismatch: return "fd_mismatch";
    case Error::wrong_message: return "wrong_message";
  }
  return "?";
}

enum class Direction : std::uint8_t {
  to_board,  // source is the host (0); destination a board (1..14) or broadcast (15)
  to_host,   // source is a board (1..14); destination the host (0) for polling classes
};

inline constexpr std::uint16_t kIdNibble = 0xFFFF;  // Field::bit value: field is ID[3:0]
inline constexpr std::uint8_t kAnyLow = 0xFF;       // MessageInfo::id_low: a field holds ID[3:0]

struct MessageInfo {
  const char* name;
  MsgClass cls;
  std::uint8_t id_low;      // periodic classes: fixed ID[3:0], or kAnyLow
  std::uint8_t disc_value;  // value of the discriminator (opcode or kind) bits
  std::uint8_t disc_bits;   // width of the discriminator (0 = none)
  std::uint8_t disc_bit;    // payload bit offset of the discriminator
  std::uint8_t len;         // payload bytes
  bool fd;                  // CAN FD only
  Direction dir;
  const char* rate;  // when it is sent
  const char* doc;
};

// One wire field. `lsb` and `unit` document the physical value of one count.
template <class M, class T>
struct Field {
  T M::*member;
  const char* name;
  std::uint16_t bit;   // payload bit offset, or kIdNibble
  std::uint8_t width;  // bits per element
  std::int64_t min;    // valid raw range, inclusive
  std::int64_t max;
  double lsb;  // physical value of one count (0: not a physical quantity)
  const char* unit;
  const char* doc;
};

template <class M, class T>
constexpr Field<M, T> field(T M::*m, const char* name, std::uint16_t bit, std::uint8_t width, std::int64_t min, std::int64_t max, const char* doc,
                            double lsb = 0.0, const char* unit = "") {
  return {m, name, bit, width, min, max, lsb, unit, doc};
}

namespace detail {

template <class T>
struct ArrayTraits {
  static constexpr bool is_array = false;
  using elem = T;
  static constexpr std::size_t size = 1;
};
template <class T, std::size_t N>
struct ArrayTraits<std::array<T, N>> {
  static constexpr bool is_array = true;
  using elem = T;
  static constexpr std::size_t size = N;
};

template <class T>
concept Record = requires {
  T::schema();
  T::kBits;
};

template <class T>
constexpr std::int64_t to_raw(T v) {
  if constexpr (std::is_enum_v<T>) return static_cast<std::int64_t>(static_cast<std::underlying_type_t<T>>(v));
  else return static_cast<std::int64_t>(v);
}
template <class T>
constexpr T from_raw(std::int64_t v) {
  if constexpr (std::is_same_v<T, bool>) return v != 0;
  else if constexpr (std::is_enum_v<T>) return static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
  else return static_cast<T>(v);
}

constexpr void put_bits(std::uint8_t* d, unsigned bit, unsigned width, std::uint64_t v) {
  for (unsigned i = 0; i < width;) {
    const unsigned pos = bit + i, byte = pos / 8, off = pos % 8;
    const unsigned n = (8 - off) < (width - i) ? (8 - off) : (width - i);
    const auto mask = static_cast<std::uint8_t>(((1u << n) - 1u) << off);
    const auto chunk = static_cast<std::uint8_t>(((v >> i) << off) & mask);
    d[byte] = static_cast<std::uint8_t>((d[byte] & ~mask) | chunk);
    i += n;
  }
}
constexpr std::uint64_t get_bits(const std::uint8_t* d, unsigned bit, unsigned width) {
  std::uint64_t v = 0;
  for (unsigned i = 0; i < width;) {
    const unsigned pos = bit + i, byte = pos / 8, off = pos % 8;
    const unsigned n = (8 - off) < (width - i) ? (8 - off) : (width - i);
    v |= static_cast<std::uint64_t>((d[byte] >> off) & ((1u << n) - 1u)) << i;
    i += n;
  }
  return v;
}
constexpr std::int64_t sign_extend(std::uint64_t v, unsigned width) {
  const std::uint64_t sign = 1ull << (width - 1);
  return static_cast<std::int64_t>((v ^ sign) - sign);
}

struct Packed {
  std::array<std::uint8_t, kFdMaxLen> data{};
  std::uint8_t id_low = 0;
};

// Walks the fields of a message or record at payload bit `base`.
template <class M, class Fn>
constexpr void for_each_field(Fn&& fn) {
  std::apply([&](const auto&... f) { (fn(f), ...); }, M::schema());
}

// The one walk over a wire layout: every scalar of `m` (a message or record; const or not), arrays
// element by element and records field by field, as leaf(field, element, payload bit) — the bit
// is kIdNibble for the identifier's nibble. The codec's encode, decode and layout checks are leaves.
template <class M, class Obj, class Leaf>
constexpr void for_each_leaf(Obj& m, unsigned base, Leaf&& leaf) {
  for_each_field<M>([&](const auto& f) {
    using T = std::remove_cvref_t<decltype(m.*(f.member))>;
    using AT = ArrayTraits<T>;
    using E = typename AT::elem;
    for (std::size_t i = 0; i < AT::size; ++i) {
      auto& e = [&]() -> auto& {
        if constexpr (AT::is_array) return (m.*(f.member))[i];
        else return m.*(f.member);
      }
      ();
      if constexpr (Record<E>) for_each_leaf<E>(e, base + f.bit + static_cast<unsigned>(i * E::kBits), leaf);
      else leaf(f, e, f.bit == kIdNibble ? unsigned{kIdNibble} : base + f.bit + static_cast<unsigned>(i * f.width));
    }
  });
}

template <class M>
constexpr bool encode_fields(const M& m, Packed& out, unsigned base) {
  bool ok = true;
  for_each_leaf<M>(m, base, [&](const auto& f, const auto& e, unsigned bit) {
    const std::int64_t raw = to_raw(e);
    if (raw < f.min || raw > f.max) ok = false;
    const auto u = static_cast<std::uint64_t>(raw) & ((1ull << f.width) - 1ull);
    if (bit == kIdNibble) out.id_low = static_cast<std::uint8_t>(u);
    else put_bits(out.data.data(), bit, f.width, u);
  });
  return ok;
}

template <class M>
constexpr bool decode_fields(M& m, const std::uint8_t* data, std::uint8_t id_low, unsigned base) {
  bool ok = true;
  for_each_leaf<M>(m, base, [&](const auto& f, auto& e, unsigned bit) {
    const std::uint64_t u = bit == kIdNibble ? id_low : get_bits(data, bit, f.width);
    const std::int64_t raw = f.min < 0 ? sign_extend(u, f.width) : static_cast<std::int64_t>(u);
    if (raw < f.min || raw > f.max) ok = false;
    e = from_raw<std::remove_cvref_t<decltype(e)>>(raw);
  });
  return ok;
}

// Payload bits that some field (or the discriminator) covers.
template <class M>
constexpr void mark_fields(std::array<std::uint8_t, kFdMaxLen>& used, unsigned base) {
  const M probe{};
  for_each_leaf<M>(probe, base, [&](const auto& f, const auto&, unsigned bit) {
    if (bit != kIdNibble) put_bits(used.data(), bit, f.width, ~0ull);
  });
}

template <class M>
constexpr std::array<std::uint8_t, kFdMaxLen> used_mask() {
  std::array<std::uint8_t, kFdMaxLen> used{};
  if (M::info.disc_bits) put_bits(used.data(), M::info.disc_bit, M::info.disc_bits, ~0ull);
  mark_fields<M>(used, 0);
  return used;
}

template <class M>
inline constexpr std::array<std::uint8_t, kFdMaxLen> kUsedMask = used_mask<M>();

template <class M>
concept HasValidate = requires(const M& m) {
  { M::validate(m) } -> std::same_as<bool>;
};

template <class M>
constexpr bool extra_valid(const M& m) {
  if constexpr (HasValidate<M>) return M::validate(m);
  else return true;
}

}  // namespace detail

// The physical value of one count of M's field `name`, from its schema (0 when it has none), so
// that no caller types a unit conversion by hand.
template <class M>
constexpr double lsb_of(std::string_view name) {
  double lsb = 0.0;
  detail::for_each_field<M>([&](const auto& f) {
    if (std::string_view(f.name) == name) lsb = f.lsb;
  });
  return lsb;
}

// True when every wire field of a and b is equal (records recursively).
template <class M>
constexpr bool fields_equal(const M& a, const M& b) {
  bool eq = true;
  detail::for_each_field<M>([&](const auto& f) {
    using T = std::remove_cvref_t<decltype(a.*(f.member))>;
    using AT = detail::ArrayTraits<T>;
    if constexpr (AT::is_array) {
      for (std::size_t i = 0; i < AT::size; ++i) {
        if constexpr (detail::Record<typename AT::elem>) eq = eq && fields_equal((a.*(f.member))[i], (b.*(f.member))[i]);
        else eq = eq && (a.*(f.member))[i] == (b.*(f.member))[i];
      }
    } else {
      eq = eq && a.*(f.member) == b.*(f.member);
    }
  });
  return eq;
}

template <class M>
struct Decoded {
  M msg{};
  std::uint8_t src = 0;
  std::uint8_t dst = kBroadcastAddress;  // polling classes only
};

// Address rules of a message's direction. dst matters for polling classes only.
template <class M>
constexpr bool valid_addresses(std::uint8_t src, std::uint8_t dst) {
  const bool polling = is_polling(M::info.cls);
  if (M::info.dir == Direction::to_board) return src == kHostAddress && (!polling || dst >= kMinBoardAddress);
  return src >= kMinBoardAddress && src <= kMaxBoardAddress && (!polling || dst == kHostAddress);
}

// Frame-level identity checks: identifier class/type and discriminator, ignoring the payload.
template <class M>
constexpr bool matches(const CanFrame& f) {
  if (id_class(f.id) != M::info.cls) return false;
  if (!is_polling(M::info.cls) && M::info.id_low != kAnyLow && id_low(f.id) != M::info.id_low) return false;
  if (M::info.disc_bits) {
    if (f.len * 8u < M::info.disc_bit + M::info.disc_bits) return false;
    const auto d = detail::get_bits(f.data.data(), M::info.disc_bit, M::info.disc_bits);
    if (d != M::info.disc_value) return false;
  }
  return true;
}

// Encodes one message. `dst` is used by polling classes (board_mgmt, motor_polling, bootloader).
template <class M>
constexpr Expected<CanFrame, Error> encode(const M& m, std::uint8_t src, std::uint8_t dst = kBroadcastAddress) {
  if (!valid_addresses<M>(src, dst)) return unexpected(Error::bad_address);
  detail::Packed p;
  if (M::info.disc_bits) detail::put_bits(p.data.data(), M::info.disc_bit, M::info.disc_bits, M::info.disc_value);
  if (!detail::encode_fields(m, p, 0) || !detail::extra_valid(m)) return unexpected(Error::out_of_range);
  CanFrame f;
  const std::uint8_t low = is_polling(M::info.cls) ? dst : (M::info.id_low == kAnyLow ? p.id_low : M::info.id_low);
  f.id = make_id(M::info.cls, src, low);
  f.len = M::info.len;
  f.flags = M::info.fd ? kFlagFd : 0;
  for (std::size_t i = 0; i < M::info.len; ++i) f.data[i] = p.data[i];
  return f;
}

// Checks that hold for every packet, whatever its message.
constexpr Error check_frame(const CanFrame& f) {
  if (f.flags & kFlagErr) return Error::error_frame;
  if ((f.flags & kFlagEff) || f.id > 0x7FFu) return Error::extended_id;
  if (f.flags & kFlagRtr) return Error::remote_frame;
  if (f.len > ((f.flags & kFlagFd) ? kFdMaxLen : kClassicMaxLen)) return Error::bad_length;
  if ((f.flags & kFlagFd) && !is_fd_length(f.len)) return Error::bad_length;
  if (id_class(f.id) == MsgClass::reserved) return Error::reserved_class;
  return Error::none;
}

// Decodes a frame known (or expected) to be M.
template <class M>
constexpr Expected<Decoded<M>, Error> decode(const CanFrame& f) {
  if (const Error e = check_frame(f); e != Error::none) return unexpected(e);
  if (!matches<M>(f)) return unexpected(Error::wrong_message);
  if (((f.flags & kFlagFd) != 0) != M::info.fd) return unexpected(Error::fd_mismatch);
  if (f.len != M::info.len) return unexpected(Error::bad_length);
  const auto& used = detail::kUsedMask<M>;
  for (std::size_t i = 0; i < f.len; ++i)
    if (f.data[i] & ~used[i]) return unexpected(Error::reserved_bits);
  Decoded<M> d;
  d.src = id_source(f.id);
  d.dst = is_polling(M::info.cls) ? id_low(f.id) : kBroadcastAddress;
  if (!valid_addresses<M>(d.src, d.dst)) return unexpected(Error::bad_address);
  if (!detail::decode_fields(d.msg, f.data.data(), id_low(f.id), 0) || !detail::extra_valid(d.msg)) return unexpected(Error::out_of_range);
  return d;
}

}  // namespace skinwbc::proto
