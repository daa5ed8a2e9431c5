// STM32L4 start-up: vector table, .data/.bss, FPU, clocks, then the board's firmware_main().
#include <cstdint>

#include "clock.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void Reset_Handler();
void Default_Handler();
void SysTick_Handler();
}
using Vector = void (*)();
extern const Vector kVectors[16];
[[noreturn]] void firmware_main();

namespace skinwbc::stm32 {
volatile std::uint32_t g_millis = 0;
}

extern "C" void SysTick_Handler() { skinwbc::stm32::g_millis = skinwbc::stm32::g_millis + 1; }

extern "C" void Default_Handler() {
  for (;;) {  // the watchdog resets the board
  }
}

extern "C" void Reset_Handler() {
  skinwbc::stm32::at<std::uint32_t>(0xE000ED08) = reinterpret_cast<std::uint32_t>(&kVectors);  // VTOR: ours
  for (std::uint32_t *s = &_sidata, *d = &_sdata; d < &_edata;) *d++ = *s++;
  for (std::uint32_t* d = &_sbss; d < &_ebss;) *d++ = 0;
  skinwbc::stm32::at<std::uint32_t>(0xE000ED88) = skinwbc::stm32::at<std::uint32_t>(0xE000ED88) | (0xFu << 20);  // FPU
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  skinwbc::stm32::clock_init();
  firmware_main();
}

__attribute__((section(".isr_vector"), used)) const Vector kVectors[16] = {reinterpret_cast<Vector>(&_stack_top),
                                                                           Reset_Handler,
                                                                           Default_Handler,
                                                                           Default_Handler,
                                                                           Default_Handler,
                                                                           Default_Handler,
                                                                           Default_Handler,
                                                                           nullptr,
                                                                           nullptr,
                                                                           nullptr,
                                                                           nullptr,
                                                                           Default_Handler,
                                                                           Default_Handler,
                                                                           nullptr,
                                                                           Default_Handler,
                                                                           SysTick_Handler};
