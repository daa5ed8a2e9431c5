// Human-readable text of any decoded packet, from its schema: "FtForce 5->* value=[1,2,3] seq=9".
#pragma once
#include <cstdio>
#include <string>
#include <type_traits>

#include "skinwbc/proto/codec.hpp"

namespace skinwbc::io {

namespace detail {
template <class M>
void describe_fields(const M& m, std::string& out) {
  proto::detail::for_each_field<M>([&](const auto& f) {
    using T = std::remove_cvref_t<decltype(m.*(f.member))>;
    using AT = proto::detail::ArrayTraits<T>;
    using E = typename AT::elem;
    out += ' ';
    out += f.name;
    out += '=';
    if constexpr (AT::is_array) out += '[';
    for (std::size_t i = 0; i < AT::size; ++i) {
      const E* e;
      if constexpr (AT::is_array) e = &(m.*(f.member))[i];
      else e = &(m.*(f.member));
      if (i) out += ',';
      if constexpr (proto::detail::Record<E>) {
        out += '{';
        describe_fields(*e, out);
        out += " }";
      } else {
        out += std::to_string(proto::detail::to_raw(*e));
      }
    }
    if constexpr (AT::is_array) out += ']';
  });
}
}  // namespace detail

inline std::string address_text(std::uint8_t a) {
  return a == proto::kBroadcastAddress ? "*" : a == proto::kHostAddress ? "host" : std::to_string(a);
}

template <class M>
std::string describe(const proto::Decoded<M>& d) {
  std::string s = M::info.name;
  s += ' ';
  s += address_text(d.src);
  s += "->";
  s += proto::is_polling(M::info.cls) ? address_text(d.dst) : "*";
  detail::describe_fields(d.msg, s);
  return s;
}

// The frame as text, or why it does not decode (with its bytes).
inline std::string describe(const proto::CanFrame& f) {
  std::string s;
  const proto::Error e = proto::dispatch(f, [&](const auto& d) { s = describe(d); });
  if (e == proto::Error::none) return s;
  s = std::string("<") + proto::to_string(e) + "> ";
  char b[4];
  for (std::size_t i = 0; i < f.len && i < 64; ++i) {
    std::snprintf(b, sizeof b, "%02X", f.data[i]);
    s += b;
  }
  return s;
}

}  // namespace skinwbc::io
