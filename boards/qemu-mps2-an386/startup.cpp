// Minimal start-up for QEMU mps2-an386: vector table, .data/.bss init, FPU on, main, semihosting exit.
#include <cstdint>

#include "semihost.hpp"
#include "skinwbc_test_platform.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

void Reset_Handler();
void Fault_Handler();
}

extern "C" void Reset_Handler() {
  for (std::uint32_t *s = &_sidata, *d = &_sdata; d < &_edata;) *d++ = *s++;
  for (std::uint32_t* d = &_sbss; d < &_ebss;) *d++ = 0;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88) |= 0xFu << 20;  // CPACR: CP10, CP11 full access
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  skinwbc::semihost::exit(test_main());
}

extern "C" void Fault_Handler() {
  skinwbc::semihost::write("FAULT\n");
  skinwbc::semihost::exit(99);
}

using Vector = void (*)();
__attribute__((section(".isr_vector"), used)) const Vector kVectors[16] = {reinterpret_cast<Vector>(&_stack_top),
                                                                           Reset_Handler,
                                                                           Fault_Handler,
                                                                           Fault_Handler,
                                                                           Fault_Handler,
                                                                           Fault_Handler,
                                                                           Fault_Handler,
                                                                           nullptr,
                                                                           nullptr,
                                                                           nullptr,
                                                                           nullptr,
                                                                           Fault_Handler,
                                                                           Fault_Handler,
                                                                           nullptr,
                                                                           Fault_Handler,
                                                                           Fault_Handler};
