// Test platform for on-target programs: text out through semihosting.
#include "semihost.hpp"
#include "skinwbc_test_platform.hpp"

void test_out(const char* s) { skinwbc::semihost::write(s); }
