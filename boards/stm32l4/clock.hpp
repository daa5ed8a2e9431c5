// SysTick time base (1 kHz interrupt, sub-millisecond from the counter) and the 80 MHz clock tree.
#pragma once
#include "regs.hpp"

namespace skinwbc::stm32 {

inline constexpr std::uint32_t kCoreHz = 80000000;
extern volatile std::uint32_t g_millis;  // incremented by SysTick_Handler

class SysTickClock {
 public:
  static void start() {
    at<std::uint32_t>(0xE000E014) = kCoreHz / 1000 - 1;  // RVR
    at<std::uint32_t>(0xE000E018) = 0;                   // CVR
    at<std::uint32_t>(0xE000E010) = 0x7;                 // core clock, interrupt, enable
  }
  std::uint32_t now_us() const {
    std::uint32_t ms, cvr;
    do {
      ms = g_millis;
      cvr = at<std::uint32_t>(0xE000E018);
    } while (ms != g_millis);
    return ms * 1000u + (kCoreHz / 1000 - 1 - cvr) / (kCoreHz / 1000000);
  }
  void wait_tick(std::uint32_t period_us) {
    const std::uint32_t target = (now_us() / period_us + 1) * period_us;
    while (static_cast<std::int32_t>(now_us() - target) < 0) asm volatile("wfi");
  }
};

// MSI 4 MHz -> PLL x40 / 2 = 80 MHz, flash 4 wait states; clocks for GPIOA, CAN1, I2C1, ADC.
inline void clock_init() {
  auto& rcc = at<RccRegs>(0x40021000);
  if (((rcc.CFGR >> 2) & 0x3u) != 0x3u) {                                          // not yet on the PLL (the bootloader may have done it)
    at<std::uint32_t>(0x40022000) = (at<std::uint32_t>(0x40022000) & ~0x7u) | 4u;  // FLASH_ACR latency
    rcc.PLLCFGR = (1u << 24) | (40u << 8) | (0u << 4) | 1u;                        // PLLREN, PLLN 40, PLLM /1, source MSI
    rcc.CR = rcc.CR | (1u << 24);                                                  // PLLON
    wait_for([&] { return (rcc.CR & (1u << 25)) != 0; });                          // PLLRDY
    rcc.CFGR = (rcc.CFGR & ~0x3u) | 0x3u;                                          // SYSCLK = PLL
    wait_for([&] { return ((rcc.CFGR >> 2) & 0x3u) == 0x3u; });
  }
  rcc.AHB2ENR = rcc.AHB2ENR | (1u << 0) | (1u << 13);     // GPIOA, ADC
  rcc.APB1ENR1 = rcc.APB1ENR1 | (1u << 25) | (1u << 21);  // CAN1, I2C1
  auto& gpioa = at<GpioRegs>(0x48000000);
  // PA11/PA12: CAN1 RX/TX (AF9); PA9/PA10: I2C1 SCL/SDA (AF4, open drain).
  gpioa.MODER = (gpioa.MODER & ~(0xFFu << 18)) | (0xAAu << 18);
  gpioa.OTYPER = gpioa.OTYPER | (3u << 9);
  gpioa.AFR[1] = (gpioa.AFR[1] & ~0xFFFF0u) | (4u << 4) | (4u << 8) | (9u << 12) | (9u << 16);
}

}  // namespace skinwbc::stm32
