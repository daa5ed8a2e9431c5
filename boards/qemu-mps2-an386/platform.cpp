// Test platform for on-target programs: text out through semihosting, SysTick as a counter.
// Under -icount shift=0 QEMU runs one instruction per virtual nanosecond, so SysTick (CPU clock,
// 25 MHz on mps2-an386) advances once every 40 instructions, deterministically.
#include <cstdint>

#include "semihost.hpp"
#include "skinwbc_test_platform.hpp"

namespace {
volatile std::uint32_t& reg(std::uint32_t a) { return *reinterpret_cast<volatile std::uint32_t*>(a); }
constexpr std::uint32_t kSystCsr = 0xE000E010, kSystRvr = 0xE000E014, kSystCvr = 0xE000E018;
std::uint32_t g_wraps = 0, g_last = 0;
bool g_started = false;
}  // namespace

void test_out(const char* s) { skinwbc::semihost::write(s); }

bool test_counter_available() { return true; }

std::uint32_t test_counter() {
  if (!g_started) {
    reg(kSystRvr) = 0x00FFFFFF;
    reg(kSystCvr) = 0;
    reg(kSystCsr) = 0x5;  // processor clock, enabled, no interrupt
    g_started = true;
  }
  const std::uint32_t v = reg(kSystCvr) & 0x00FFFFFFu;  // counts down
  if (v > g_last) ++g_wraps;
  g_last = v;
  return g_wraps * 0x01000000u + (0x00FFFFFFu - v);
}

// Calibrated once against a loop of known length (2 instructions per iteration).
std::uint32_t test_instructions_per_count() {
  static std::uint32_t ipc = 0;
  if (ipc) return ipc;
  constexpr std::uint32_t kIter = 200000;
  const std::uint32_t t0 = test_counter();
  std::uint32_t n = kIter;
  asm volatile("1: subs %0, %0, #1\n bne 1b" : "+r"(n) : : "cc");
  const std::uint32_t counts = test_counter() - t0;
  ipc = counts ? (2 * kIter + counts / 2) / counts : 1;
  return ipc;
}
