// STM32L443 flash map (256 KiB, 2 KiB pages), shared by the bootloader and the apps:
//   0x08000000  bootloader         16 KiB
//   0x08004000  metadata records   2 x 2 KiB
//   0x08005000  execution region   76 KiB  (the apps are linked here; a copy of the active slot)
//   0x08018000  slot A             76 KiB  (image header + payload)
//   0x0802B000  slot B             76 KiB
//   0x0803F800  NV config page     2 KiB
// The slots are A/B as in the core; the bootloader copies the active one into the execution region
// when that copy is not the same image (after a commit, a rollback or a fallback). A power cut during
// the copy leaves the slot intact, so the next boot copies again: a board is never bricked.
#pragma once
#include <cstdint>

#include "bootloader/bootloader.hpp"
#include "regs.hpp"

namespace skinwbc::stm32 {

inline constexpr std::uintptr_t kFlashBase = 0x08000000;
inline constexpr std::uint32_t kFlashSize = 256u << 10;
inline constexpr std::uint32_t kExecOffset = 0x5000, kSlotSize = 76u << 10;
inline constexpr fw::FlashLayout kMcuLayout{{0x18000, 0x2B000}, kSlotSize, {0x4000, 0x4800}, 2048};
static_assert(kExecOffset + kSlotSize <= kMcuLayout.slot_offset[0]);
static_assert(kMcuLayout.slot_offset[1] + kSlotSize <= 0x3F800);

// A word at the start of RAM that survives a software reset: the app asks the bootloader to stay.
inline constexpr std::uintptr_t kBootRequestAddress = 0x20000000;
inline constexpr std::uint32_t kBootStayMagic = 0xB0075747u;

[[noreturn]] inline void system_reset() {
  asm volatile("dsb");
  at<std::uint32_t>(0xE000ED0C) = (0x5FAu << 16) | (1u << 2);  // AIRCR: SYSRESETREQ
  asm volatile("dsb");
  for (;;) {}
}

// BootEnter in an app: reset into the bootloader, which stays for flashing.
[[noreturn]] inline void enter_bootloader() {
  at<std::uint32_t>(kBootRequestAddress) = kBootStayMagic;
  system_reset();
}

}  // namespace skinwbc::stm32
