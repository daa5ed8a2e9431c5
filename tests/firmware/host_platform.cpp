#include <cstdio>

#include "skinwbc_test_platform.hpp"

void test_out(const char* s) { std::fputs(s, stdout); }

int main() { return test_main(); }

bool test_counter_available() { return false; }
std::uint32_t test_counter() { return 0; }
std::uint32_t test_instructions_per_count() { return 0; }
