// skinwbc-controller: the host controller. Reads the CAN buses, checks its inputs, runs the task
// set with TSID (or UF, WBCF) and sends the joint torques: read -> check -> control -> write, at
// the configured rate or in lock step, where it is the SYNC master.
//
// This first version controls frame, COM and posture tasks with references latched where the robot
// is when control starts; force tasks, skin contacts, estimation and the DDS side are still to come
// (docs/runtime.md). Stale inputs switch to the configured safe mode within the cycle; it resumes
// by itself when they return.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <thread>

#include "controller_loop.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/rt/spsc_queue.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;

// What the loop hands to the reporting thread: it never prints itself (no I/O in the loop).
struct StateChange {
  rt::LoopState state;
  std::uint32_t stale_mask;
  double t_s;
};
struct Status {
  double t_s = 0, wakeup_median_us = 0, read_median_us = 0, compute_median_us = 0;
  rt::LoopState state = rt::LoopState::safe;
  std::uint32_t cycles = 0;
  std::uint64_t limited = 0, non_finite = 0;
};
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The host controller: CAN in, task-space torque control, CAN out (see docs/runtime.md)."};
  std::string path;
  bool check = false;
  double seconds = 0;
  app.add_option("config", path, "the controller's YAML configuration")->required();
  app.add_flag("--check", check, "validate the configuration and the model, then exit");
  app.add_option("--seconds", seconds, "stop after this long (0: until SIGINT/SIGTERM)")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGINT, [](int) { g_stop = 1; });
  try {
    const rt::ControllerConfig cfg = rt::load_config(path);
    if (cfg.floating_base) throw rt::ConfigError(path + ": robot.floating_base: the floating-base controller is not in yet");
    const model::Model m = model::model_from_urdf_file(cfg.urdf);
    for (const auto& f : cfg.ft_sensors) m.frame_id(f.frame);
    for (const auto& s : cfg.skin) m.frame_id(s.frame);
    app::ControlLoop loop(cfg, m);
    rt::SensorHub& hub = loop.hub();
    if (check) {
      std::printf("%s: ok (%zu buses, %zu motor boards, %zu F/T sensors, %zu skin patches, %zu tasks, %d DoF)\n", path.c_str(), cfg.buses.size(),
                  hub.motors().size(), cfg.ft_sensors.size(), cfg.skin.size(), cfg.tasks.size(), m.nv);
      return 0;
    }
    std::vector<std::unique_ptr<io::CanBus>> buses;
    for (const auto& b : cfg.buses) buses.push_back(std::make_unique<io::CanBus>(b.interface));
    rt::RtOptions ro;
    ro.priority = cfg.rt.priority, ro.cpu = cfg.rt.cpu, ro.lock_memory = cfg.rt.lock_memory;
    ro.period_ns = static_cast<std::int64_t>(1e9 / cfg.rt.rate_hz);
    for (const auto& w : rt::configure_current_thread(ro)) std::fprintf(stderr, "controller: warning: %s\n", w.c_str());
    const bool lock_step = cfg.rt.mode == rt::LoopMode::sync;
    rt::LoopStats stats;
    rt::PeriodicClock clock(ro.period_ns);
    std::uint32_t cycle = 0;
    const std::int64_t t0 = rt::now_ns();
    std::int64_t last_status = t0;
    std::printf("controller: %d DoF, %zu tasks, %s at %.0f Hz, %s\n", m.nv, cfg.tasks.size(), loop.controller().solver->name(), cfg.rt.rate_hz,
                lock_step ? "lock step (SYNC master)" : "periodic");
    std::fflush(stdout);
    // The reporting thread (the DDS side will take this over).
    rt::SpscQueue<StateChange, 64> changes;
    rt::Latest<Status> status;
    std::atomic<bool> done{false};
    std::thread reporter([&] {
      StateChange c;
      Status st;
      while (!done.load(std::memory_order_relaxed)) {
        while (changes.pop(c))
          std::printf("controller: state %s (stale mask 0x%x) at %.3f s\n", c.state == rt::LoopState::safe ? "SAFE" : "normal", c.stale_mask, c.t_s);
        if (status.read(st))
          std::printf("controller: t=%.1f s state=%s cycles=%u wake-up median %.1f us read median %.1f us compute median %.1f us limited=%llu non-finite=%llu\n",
                      st.t_s, st.state == rt::LoopState::safe ? "SAFE" : "normal", st.cycles, st.wakeup_median_us, st.read_median_us,
                      st.compute_median_us,
                      static_cast<unsigned long long>(st.limited), static_cast<unsigned long long>(st.non_finite));
        std::fflush(stdout);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      while (changes.pop(c))
        std::printf("controller: state %s (stale mask 0x%x) at %.3f s\n", c.state == rt::LoopState::safe ? "SAFE" : "normal", c.stale_mask, c.t_s);
    });
    proto::CanFrame f;
    while (!g_stop && (seconds <= 0 || rt::now_ns() - t0 < static_cast<std::int64_t>(seconds * 1e9))) {
      // Read: in lock step, SYNC then the motor boards' answers for this cycle (or 5 periods).
      std::int64_t woke;
      if (lock_step) {  // paced at the rate too: a SYNC per period, never faster
        woke = clock.wait(stats);
        ++cycle;
        for (auto& b : buses) b->send(*proto::encode(proto::Sync{cycle}, proto::kHostAddress));
        const std::int64_t deadline = woke + 5 * ro.period_ns;
        for (;;) {
          bool all = true;
          for (const auto& mo : hub.motors()) all = all && mo.t_ns >= woke;
          if (all || rt::now_ns() > deadline) break;
          for (std::size_t b = 0; b < buses.size(); ++b) {
            if (!buses[b]->wait(200)) continue;
            while (buses[b]->receive(f)) hub.on_frame(static_cast<int>(b), f, rt::now_ns());
          }
        }
      } else {
        woke = clock.wait(stats);
        for (std::size_t b = 0; b < buses.size(); ++b)
          while (buses[b]->receive(f)) hub.on_frame(static_cast<int>(b), f, woke);
      }
      // Check and control.
      const std::int64_t read_done = rt::now_ns();
      stats.read.add(read_done - woke);
      loop.step(read_done);
      if (loop.changed()) changes.push({loop.state(), loop.stale_mask(), (rt::now_ns() - t0) / 1e9});
      // Write.
      for (std::size_t i = 0; i < loop.frames().size(); ++i) buses[static_cast<std::size_t>(loop.bus_of(i))]->send(loop.frames()[i]);
      clock.done(stats, woke, read_done);
      if (rt::now_ns() - last_status > 1'000'000'000) {  // once a second
        status.write({(rt::now_ns() - t0) / 1e9, stats.wakeup.quantile_us(0.5), stats.read.quantile_us(0.5), stats.compute.quantile_us(0.5), loop.state(),
                      cycle ? cycle : static_cast<std::uint32_t>(stats.cycles), loop.limited(), loop.non_finite()});
        last_status = rt::now_ns();
      }
    }
    done = true;
    reporter.join();
    std::printf("controller: stopped after %u cycles\n", cycle ? cycle : static_cast<std::uint32_t>(stats.cycles));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-controller: %s\n", e.what());
    return 1;
  }
  return 0;
}
