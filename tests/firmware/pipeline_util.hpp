// Helpers for the on-target pipeline programs: deterministic numbers and frame printing.
#pragma once
#include <cstdint>

#include "skinwbc/proto/can_frame.hpp"
#include "skinwbc_test_platform.hpp"

namespace pipeline {

inline std::uint32_t g_rng = 12345u;
inline std::uint32_t next() {  // xorshift32
  g_rng ^= g_rng << 13;
  g_rng ^= g_rng >> 17;
  g_rng ^= g_rng << 5;
  return g_rng;
}

inline void put_hex(char*& p, std::uint32_t v, int digits) {
  for (int i = digits - 1; i >= 0; --i) *p++ = "0123456789abcdef"[(v >> (4 * i)) & 0xFu];
}
inline void put_dec(char*& p, std::uint32_t v) {
  char tmp[12];
  int n = 0;
  do tmp[n++] = static_cast<char>('0' + v % 10);
  while ((v /= 10) != 0);
  while (n) *p++ = tmp[--n];
}

inline void print_frame(const skinwbc::proto::CanFrame& f) {
  static char line[160];
  char* p = line;
  put_hex(p, f.id, 3);
  *p++ = ' ';
  for (std::size_t i = 0; i < f.len; ++i) put_hex(p, f.data[i], 2);
  *p++ = '\n';
  *p = '\0';
  test_out(line);
}

// "# name: N instructions per call (mean of calls)" lines; the host has no counter and prints none.
inline void print_cost(const char* name, std::uint32_t counts, std::uint32_t calls) {
  if (!test_counter_available() || calls == 0) return;
  static char line[120];
  char* p = line;
  *p++ = '#', *p++ = ' ';
  for (const char* s = name; *s;) *p++ = *s++;
  *p++ = ':', *p++ = ' ';
  put_dec(p, static_cast<std::uint32_t>(static_cast<std::uint64_t>(counts) * test_instructions_per_count() / calls));
  const char* tail = " instructions per call\n";
  for (const char* s = tail; *s;) *p++ = *s++;
  *p = '\0';
  test_out(line);
}

}  // namespace pipeline
