// ARM semihosting (QEMU -semihosting-config enable=on): console output and exit status.
#pragma once
#include <cstdint>

namespace skinwbc::semihost {

inline std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* s) { call(0x04, s); }  // SYS_WRITE0

[[noreturn]] inline void exit(int code) {
  const std::uint32_t args[2] = {0x20026u, static_cast<std::uint32_t>(code)};  // ADP_Stopped_ApplicationExit
  call(0x20, args);                                                            // SYS_EXIT_EXTENDED
  for (;;) {}
}

}  // namespace skinwbc::semihost
