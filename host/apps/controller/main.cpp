// skinwbc-controller: the host controller. Reads the CAN buses, checks its inputs, runs the task
// set with TSID (or UF, WBCF) and sends the joint torques: read -> check -> control -> write, at
// the configured rate or in lock step, where it is the SYNC master.
//
// Frame, COM and posture tasks, with references latched where the robot is when control starts and
// then set over DDS (validated first); skin contacts and their wrenches are estimated each cycle;
// everything is published on DDS from a side thread (docs/runtime.md). A contact force is controlled by
// control.force_law (§4.3.2). Stale inputs switch to the configured safe mode within the cycle; it resumes by itself when
// they return. This file parses the options; the run is runtime::run_controller (host/runtime).
#include <csignal>

#include "skinwbc/cli.hpp"
#include "skinwbc/runtime/runner.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The host controller: CAN in, task-space torque control, CAN out (see docs/runtime.md)."};
  skinwbc::runtime::RunOptions o;
  app.add_option("config", o.config, "the controller's YAML configuration")->required();
  app.add_flag("--check", o.check, "validate the configuration and the model, then exit");
  app.add_option("--seconds", o.seconds, "stop after this long (0: until SIGINT/SIGTERM)")->check(skinwbc::cli::non_negative);
  app.add_option("--mode", o.mode, "override rt.mode: periodic, sync (lock step, the SYNC master) or follow (lock step on the simulator's SYNC)")
      ->check(CLI::IsMember({"periodic", "sync", "follow"}));
  app.add_option("--rate-hz", o.rate_hz, "override rt.rate_hz")->check(CLI::Range(1.0, 10000.0));
  app.add_option("--sync-timeout-ms", o.sync_timeout_ms, "override rt.sync_timeout_ms (lock step)")->check(CLI::Range(0.1, 10000.0));
  app.add_option("--interface", o.interface, "override the bus's CAN interface (a configuration with one bus: the robot's on a bench)");
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  skinwbc::cli::stop_on_signals(g_stop);
  return skinwbc::runtime::run_controller(o, g_stop);
}
