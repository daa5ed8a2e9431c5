// skinwbc-controller's whole run: the configuration and the model checked, then read -> update ->
// write on the buses at the configured rate or in lock step (read_mode.hpp), the references the DDS
// side validated applied between cycles; a side thread prints state changes and the status and
// runs the DDS side (docs/runtime.md). The loop never waits for it, prints nothing and allocates
// nothing.
#pragma once
#include <csignal>
#include <string>

namespace skinwbc::runtime {

struct RunOptions {
  std::string config;                       // the YAML configuration
  bool check = false;                       // validate the configuration and the model, then return
  double seconds = 0;                       // 0: until stop
  std::string mode;                         // overrides rt.mode: periodic, sync or follow
  double rate_hz = 0, sync_timeout_ms = 0;  // override rt.rate_hz, rt.sync_timeout_ms (0: keep)
  std::string interface;                    // overrides the one bus's interface (a robot's config on the bench's vcan0)
};

// The exit status: 0, or 1 after printing an error that names the configuration.
int run_controller(const RunOptions& o, const volatile std::sig_atomic_t& stop);

}  // namespace skinwbc::runtime
