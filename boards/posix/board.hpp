// The posix board's HAL pieces: clock, NV file, watchdog, identity flags.
#pragma once
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstdint>
#include <ctime>
#include <string>

#include "skinwbc/proto/sync_cycle.hpp"
#include "socketcan.hpp"

namespace skinwbc::posix {

class Clock {
 public:
  explicit Clock(SocketCan* wake = nullptr) : wake_(wake) { clock_gettime(CLOCK_MONOTONIC, &start_); }
  std::uint32_t now_us() const {
    timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<std::uint32_t>((t.tv_sec - start_.tv_sec) * 1000000 + (t.tv_nsec - start_.tv_nsec) / 1000);
  }
  // Sleeps to the next multiple of period_us since start; wakes early for CAN input when given a socket.
  void wait_tick(std::uint32_t period_us) {
    const std::uint32_t now = now_us();
    const std::uint32_t next = (now / period_us + 1) * period_us;
    if (wake_) {
      wake_->wait_readable(static_cast<int>(next - now));
      return;
    }
    timespec t = start_;
    t.tv_sec += next / 1000000;
    t.tv_nsec += static_cast<long>(next % 1000000) * 1000;
    if (t.tv_nsec >= 1000000000) t.tv_sec += 1, t.tv_nsec -= 1000000000;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr);
  }

 private:
  SocketCan* wake_;
  timespec start_{};
};

// NV storage in a file; written atomically (temp + rename).
class FileNv {
 public:
  explicit FileNv(std::string path) : path_(std::move(path)) {}
  bool read(std::uint8_t* buf, std::size_t n);
  bool write(const std::uint8_t* buf, std::size_t n);
  std::size_t capacity() const { return 2048; }

 private:
  std::string path_;
};

struct NoWatchdog {
  void kick() {}
};

// BootEnter on a posix board: exec the bootloader that started us (SKINWBC_BOOTLOADER and its
// arguments), telling it to stay. Without one, BootEnter is ignored.
void enter_bootloader();

// Lock step, for the HIL tests' oracle: the SYNC cycles this board answered in the window
// SKINWBC_SYNC_DIGEST=FROM:TO, printed when it stops (the host prints the cycles it filed them under).
struct AnsweredSyncs {
  proto::SyncDigest digest = proto::SyncDigest::window(std::getenv("SKINWBC_SYNC_DIGEST"));
  void print(const char* board) const {
    if (digest.from != digest.to)
      std::fprintf(stderr, "%s: sync digest [%u, %u): %llu samples, sum %llu\n", board, digest.from, digest.to,
                   static_cast<unsigned long long>(digest.count), static_cast<unsigned long long>(digest.sum));
  }
};

// SIGINT/SIGTERM end the loop.
inline volatile std::sig_atomic_t g_stop = 0;
inline void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = [](int) { g_stop = 1; };
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace skinwbc::posix
