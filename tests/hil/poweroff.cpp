// skinwbc-uml-poweroff: syncs and powers the UML guest off (its init must never exit).
#include <sys/reboot.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::puts("usage: skinwbc-uml-poweroff   (inside the UML guest: sync, then reboot(RB_POWER_OFF))");
    return 0;
  }
  sync();
  reboot(RB_POWER_OFF);
  std::perror("skinwbc-uml-poweroff: reboot");
  return 1;
}
