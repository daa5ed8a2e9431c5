#include <cstdio>

#include "skinwbc_test_platform.hpp"

void test_out(const char* s) { std::fputs(s, stdout); }

int main() { return test_main(); }
