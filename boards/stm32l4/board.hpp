// The STM32L4 board's HAL objects, shared by the skin and F/T board configurations.
#pragma once
#include <cstdint>

#include "bxcan.hpp"
#include "clock.hpp"
#include "flash_nv.hpp"
#include "iwdg.hpp"
#include "skinwbc/fw/hal.hpp"

extern "C" std::uint8_t _nv_page[];

namespace skinwbc::stm32 {

inline constexpr std::uintptr_t kCan1 = 0x40006400, kIwdg = 0x40003000, kFlash = 0x40022000, kI2c1 = 0x40005400, kAdc1 = 0x50040000;
inline constexpr std::uint32_t kNvPageNumber = 127;

// Identity programmed at the factory in the last words of OTP would go here; a constant for now.
inline fw::hal::Identity identity(std::uint8_t default_address) {
  const std::uint32_t uid = at<std::uint32_t>(0x1FFF7590);  // 96-bit unique ID, first word
  return {uid, 1, 1, 0, 0, default_address};
}

}  // namespace skinwbc::stm32
