#include "board.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace skinwbc::posix {

bool FileNv::read(std::uint8_t* buf, std::size_t n) {
  const int fd = open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const ssize_t r = ::read(fd, buf, n);
  close(fd);
  return r == static_cast<ssize_t>(n);
}

bool FileNv::write(const std::uint8_t* buf, std::size_t n) {
  const std::string tmp = path_ + ".tmp";
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool ok = ::write(fd, buf, n) == static_cast<ssize_t>(n) && fsync(fd) == 0;
  close(fd);
  return ok && std::rename(tmp.c_str(), path_.c_str()) == 0;
}

void enter_bootloader() {
  const char* exe = std::getenv("SKINWBC_BOOTLOADER");
  const char* args = std::getenv("SKINWBC_BOOTLOADER_ARGS");
  if (!exe || !args) return;
  std::vector<std::string> parts{exe, "--stay"};  // before the bootloader's "--" and the app's arguments
  std::string cur;
  for (const char* p = args; *p; ++p) {
    if (*p == '\x1f') parts.push_back(cur), cur.clear();
    else cur += *p;
  }
  std::vector<char*> argv;
  for (auto& s : parts) argv.push_back(s.data());
  argv.push_back(nullptr);
  std::fprintf(stderr, "board: entering the bootloader\n");
  execv(exe, argv.data());
  std::perror("board: exec bootloader");
}

}  // namespace skinwbc::posix
