// Command-line options shared by the posix boards.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "skinwbc/fw/hal.hpp"
#include "skinwbc/fw/loop.hpp"

namespace skinwbc::posix {

struct BoardOptions {
  std::string can = "vcan0";
  int address = 1;
  std::uint32_t serial = 1;
  int hw_rev = 1;
  std::string nv;        // empty: no NV file (defaults every start)
  std::string stimulus;  // empty: resting values
  std::string sensors;   // the simulator's sensor channel (shared memory); empty: none
  bool lock_step = false;
  double seconds = 0;  // 0: run until SIGTERM

  void add_to(CLI::App& app) {
    app.add_option("--can", can, "SocketCAN interface (can0, vcan0, ...)")->capture_default_str();
    app.add_option("--address", address, "default CAN address (1-14), used when NV has none")->check(CLI::Range(1, 14))->capture_default_str();
    app.add_option("--serial", serial, "board serial number")->capture_default_str();
    app.add_option("--hw-rev", hw_rev, "hardware revision")->check(CLI::Range(0, 255));
    app.add_option("--nv", nv, "file holding the board's non-volatile config");
    app.add_option("--stimulus", stimulus, "scripted stimulus file (see boards/posix/stimulus.hpp)")->check(CLI::ExistingFile);
    app.add_option("--sensors", sensors, "read the front-end from the simulator's shared-memory channel (e.g. /skinwbc-sensors)")
        ->excludes(app.get_option("--stimulus"));
    app.add_flag("--lock-step", lock_step, "sample and send on SYNC frames (the bench's lock-step mode)");
    app.add_option("--version", version, "firmware version reported (MAJOR.MINOR.PATCH)")->capture_default_str();
    app.add_option("--seconds", seconds, "stop after this many seconds of wall time (0: run until SIGTERM)")->check(CLI::NonNegativeNumber);
  }
  std::string version = "1.0.0";  // what PingReply reports (a flashed image is built with its own)

  fw::hal::Identity identity() const {
    unsigned ma = 1, mi = 0, pa = 0;
    std::sscanf(version.c_str(), "%u.%u.%u", &ma, &mi, &pa);
    return {serial,
            static_cast<std::uint8_t>(hw_rev),
            static_cast<std::uint8_t>(ma),
            static_cast<std::uint8_t>(mi),
            static_cast<std::uint8_t>(pa),
            static_cast<std::uint8_t>(address)};
  }
};

}  // namespace skinwbc::posix
