// Encodes and decodes a deterministic stream of random messages and prints every frame. Built for
// the host and for QEMU: the two outputs must be identical bit for bit.
#include <cstdint>

#include "../common/schema_fill.hpp"
#include "skinwbc_test_platform.hpp"

using namespace skinwbc::proto;

namespace {
std::uint64_t g_state = 0x5EED5EEDu;
std::uint64_t next() {  // splitmix64
  std::uint64_t z = (g_state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
std::int64_t in_range(std::int64_t lo, std::int64_t hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1u;
  return lo + static_cast<std::int64_t>(next() % span);
}

char g_line[256];
void put_hex(char*& p, unsigned v, int digits) {
  for (int i = digits - 1; i >= 0; --i) *p++ = "0123456789abcdef"[(v >> (4 * i)) & 0xFu];
}

int g_failures = 0;

template <class M>
void emit(int n) {
  for (int k = 0; k < n; ++k) {
    M m{};
    testing::fill_fields(m, in_range);
    testing::sanitize(m);
    const bool to_board = M::info.dir == Direction::to_board;
    const auto src = to_board ? kHostAddress : static_cast<std::uint8_t>(in_range(1, 14));
    const auto dst = to_board ? static_cast<std::uint8_t>(in_range(1, 15)) : kHostAddress;
    const auto f = encode(m, src, dst);
    char* p = g_line;
    if (!f) {
      ++g_failures;
      continue;
    }
    const auto d = decode<M>(*f);
    if (!d || !fields_equal(d->msg, m)) ++g_failures;
    put_hex(p, f->id, 3);
    *p++ = ' ';
    put_hex(p, f->len, 2);
    *p++ = ' ';
    for (std::size_t i = 0; i < f->len; ++i) put_hex(p, f->data[i], 2);
    *p++ = '\n';
    *p = '\0';
    test_out(g_line);
  }
}
template <class... Ts>
void emit_all(TypeList<Ts...>) {
  (emit<Ts>(8), ...);
}
}  // namespace

int test_main() {
  emit_all(AllMessages{});
  test_out(g_failures == 0 ? "round trips: ok\n" : "round trips: FAILED\n");
  return g_failures == 0 ? 0 : 1;
}
