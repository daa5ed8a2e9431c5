// What an on-target test program needs from its platform. The program defines test_main(); the
// platform (host: host_platform.cpp, QEMU: boards/qemu-mps2-an386) calls it and reports its status.
#pragma once
void test_out(const char* s);
int test_main();
