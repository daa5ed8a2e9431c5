// Fills every wire field of a message with draw(min, max) (freestanding: used on QEMU too).
#pragma once
#include <cstdint>

#include "skinwbc/proto/codec.hpp"

namespace skinwbc::proto::testing {

template <class M, class Draw>
void fill_fields(M& m, Draw&& draw) {
  detail::for_each_field<M>([&](const auto& f) {
    using T = std::remove_cvref_t<decltype(m.*(f.member))>;
    using AT = detail::ArrayTraits<T>;
    using E = typename AT::elem;
    for (std::size_t i = 0; i < AT::size; ++i) {
      E* e;
      if constexpr (AT::is_array) e = &(m.*(f.member))[i];
      else e = &(m.*(f.member));
      if constexpr (detail::Record<E>) fill_fields(*e, draw);
      else *e = detail::from_raw<E>(draw(f.min, f.max));
    }
  });
}

// Unused FD slots must be zero to be valid.
inline void sanitize(SkinTrianglesFd& m) {
  for (std::size_t i = m.count; i < kFdTrianglesPerFrame; ++i) m.tri[i] = SkinFdTriangle{};
}
template <class M>
void sanitize(M&) {}

}  // namespace skinwbc::proto::testing
