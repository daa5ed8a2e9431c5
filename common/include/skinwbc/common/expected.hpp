// A minimal expected<T, E> for freestanding code (GCC 12 has no std::expected).
// T and E must be default-constructible and trivially copyable: packets are.
#pragma once
#include <type_traits>

namespace skinwbc {

template <class E>
struct Unexpected {
  E error;
};
template <class E>
constexpr Unexpected<E> unexpected(E e) {
  return {e};
}

template <class T, class E>
class Expected {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_copyable_v<E>);

 public:
  constexpr Expected(const T& v) : value_(v), ok_(true) {}              // NOLINT: implicit like std::expected
  constexpr Expected(Unexpected<E> u) : error_(u.error), ok_(false) {}  // NOLINT

  constexpr bool has_value() const { return ok_; }
  constexpr explicit operator bool() const { return ok_; }
  constexpr const T& value() const { return value_; }
  constexpr T& value() { return value_; }
  constexpr const T& operator*() const { return value_; }
  constexpr const T* operator->() const { return &value_; }
  constexpr E error() const { return error_; }

 private:
  T value_{};
  E error_{};
  bool ok_;
};

}  // namespace skinwbc
