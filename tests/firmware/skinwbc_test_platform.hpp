// What an on-target test program needs from its platform. The program defines test_main(); the
// platform (host: host_platform.cpp, QEMU: boards/qemu-mps2-an386) calls it and reports its status.
#pragma once
void test_out(const char* s);
int test_main();

#include <cstdint>
// A deterministic cycle-ish counter where the platform has one (QEMU: SysTick under -icount),
// and how many instructions one count is. Host: unavailable.
bool test_counter_available();
std::uint32_t test_counter();  // counts up
std::uint32_t test_instructions_per_count();
