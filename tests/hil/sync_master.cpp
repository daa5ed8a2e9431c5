// sync-master: the bench's clock master until the simulator exists. Sends N SYNC frames; after
// each, waits for the F/T sample of that cycle from --wait-ft boards (lock-step) or for the period
// (free-running).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <set>
#include <thread>

#include "skinwbc/proto/assemble.hpp"
#include "socketcan.hpp"

using namespace skinwbc;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  CLI::App app{"Sends SYNC frames in lock step with the F/T boards (the bench's clock master)."};
  std::string can = "vcan0";
  std::uint32_t cycles = 1000;
  std::set<int> wait_ft;
  int timeout_ms = 200;
  app.add_option("--can", can);
  app.add_option("--cycles", cycles, "SYNC frames to send")->check(CLI::Range(1u, 10000000u));
  app.add_option("--wait-ft", wait_ft, "F/T board addresses to wait for after each SYNC");
  app.add_option("--timeout-ms", timeout_ms, "per-cycle wait");
  CLI11_PARSE(app, argc, argv);
  try {
    posix::SocketCan bus(can);
    long late = 0;
    proto::CanFrame f;
    for (std::uint32_t k = 1; k <= cycles; ++k) {
      bus.send(*proto::encode(proto::Sync{k}, proto::kHostAddress));
      std::set<int> pending = wait_ft;
      const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
      while (!pending.empty() && Clock::now() < deadline)
        if (bus.wait_readable(2000))
          while (bus.receive(f))
            if (proto::id_class(f.id) == proto::MsgClass::ft_periodic && proto::id_low(f.id) == 0xB) pending.erase(proto::id_source(f.id));
      if (!pending.empty()) ++late;
      if (wait_ft.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::printf("sync-master: %u SYNCs, %ld cycles without every F/T answer\n", cycles, late);
    return late ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sync-master: %s\n", e.what());
    return 1;
  }
}
