// skinwbc-reference: sends one task reference to the controller over DDS and reports its verdict,
// read from the controller status (accepted, or rejected and why).
#include "skinwbc/cli.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "skinwbc/io/dds.hpp"

using namespace skinwbc;
namespace dds = skinwbc::io::dds;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  CLI::App app{
      "Send a task reference to skinwbc-controller (DDS topic skinwbc/task_reference) and print its verdict.\n"
      "Exit status: 0 accepted, 2 rejected, 1 no controller answered."};
  int domain = 0;
  std::string task;
  std::vector<double> position, velocity, acceleration;
  double kp = NAN, kd = NAN, timeout = 5;
  bool enable = false, disable = false;
  app.add_option("task", task, "the task's name in the controller's configuration")->required();
  app.add_option("--position", position, "set point on the task's axes (a force task: its force)")->expected(1, 6);
  app.add_option("--velocity", velocity, "velocity reference on the task's axes")->expected(1, 6);
  app.add_option("--acceleration", acceleration, "acceleration reference on the task's axes")->expected(1, 6);
  app.add_option("--kp", kp, "proportional gain (with --kd)");
  app.add_option("--kd", kd, "derivative gain (with --kp)");
  app.add_flag("--enable", enable, "enable the task");
  app.add_flag("--disable", disable, "disable the task");
  app.add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--timeout", timeout, "seconds to wait for the controller")
      ->check(CLI::Range(0.1, 600.0))
      ->check(skinwbc::cli::finite)
      ->capture_default_str();
  // No skinwbc::cli::require_finite here: a non-finite set point goes to the controller, whose own
  // check rejects it (exit 2, "not finite"; hil_controller_dds_*).
  CLI11_PARSE(app, argc, argv);
  if (enable && disable) {
    std::fprintf(stderr, "skinwbc-reference: --enable or --disable, not both\n");
    return 1;
  }
  try {
    dds::Participant p(static_cast<dds_domainid_t>(domain));
    dds::Writer<msg::TaskReference> w(p, dds::Qos::reliable(16));
    dds::Reader<msg::ControllerStatus> status(p, dds::Qos::reliable(16));
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
    // The controller's counts before we send: the verdict is the one that moves.
    bool have = false;
    std::uint32_t accepted = 0, rejected = 0;
    while (Clock::now() < deadline && (w.matched() == 0 || !have)) {
      status.take_each([&](const msg::ControllerStatus& s) { have = true, accepted = s.accepted_references, rejected = s.rejected_references; });
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!have) {
      std::fprintf(stderr, "skinwbc-reference: no controller on domain %d\n", domain);
      return 1;
    }
    msg::TaskReference r{};
    dds::set_string(r.task, task.c_str());
    r.action = enable ? 1 : disable ? 2 : 0;
    auto seq = [](std::vector<double>& v) {
      return dds_sequence_double{static_cast<std::uint32_t>(v.size()), static_cast<std::uint32_t>(v.size()), v.empty() ? nullptr : v.data(), false};
    };
    std::vector<double> kpv, kdv;
    if (!std::isnan(kp)) kpv.push_back(kp);
    if (!std::isnan(kd)) kdv.push_back(kd);
    r.position = seq(position), r.velocity = seq(velocity), r.acceleration = seq(acceleration), r.kp = seq(kpv), r.kd = seq(kdv);
    if (!w.write(r)) throw std::runtime_error("DDS refused the sample");
    while (Clock::now() < deadline) {
      int verdict = -1;
      std::string message;
      status.take_each([&](const msg::ControllerStatus& s) {
        if (s.accepted_references > accepted) verdict = 0, message = s.message;
        else if (s.rejected_references > rejected) verdict = 2, message = s.message;
      });
      if (verdict >= 0) {
        std::printf("skinwbc-reference: %s\n", message.c_str());
        return verdict;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::fprintf(stderr, "skinwbc-reference: the controller did not answer within %.1f s\n", timeout);
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-reference: %s\n", e.what());
    return 1;
  }
}
