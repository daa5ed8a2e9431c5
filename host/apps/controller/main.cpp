// skinwbc-controller: the host controller. Reads the CAN buses, checks its inputs, runs the task
// set with TSID (or UF, WBCF) and sends the joint torques: read -> check -> control -> write, at
// the configured rate or in lock step, where it is the SYNC master.
//
// Frame, COM and posture tasks, with references latched where the robot is when control starts and
// then set over DDS (validated first); skin contacts and their wrenches are estimated each cycle;
// everything is published on DDS from a side thread (docs/runtime.md). A contact force is controlled by
// control.force_law (§4.3.2). Stale inputs switch to the configured safe mode within the cycle; it resumes by itself when
// they return.
#include "skinwbc/cli.hpp"
#include <Eigen/Cholesky>
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include <atomic>
#include <csignal>
#include <thread>

#include "skinwbc/runtime/control_loop.hpp"
#include "dds_side.hpp"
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
  std::uint32_t law_cycle = 0;  // not 0: control.force_law took over at this cycle (SYNC number in lock step)
  bool script = false;          // with law_cycle: control.script started then
};
struct Status {
  double t_s = 0, wakeup_median_us = 0, read_median_us = 0, compute_median_us = 0;
  rt::LoopState state = rt::LoopState::safe;
  std::uint32_t cycles = 0;
  std::uint64_t limited = 0, non_finite = 0, sync_timeouts = 0, late_samples = 0, missed_samples = 0, qp_fallbacks = 0;
};
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The host controller: CAN in, task-space torque control, CAN out (see docs/runtime.md)."};
  std::string path;
  bool check = false;
  double seconds = 0;
  app.add_option("config", path, "the controller's YAML configuration")->required();
  app.add_flag("--check", check, "validate the configuration and the model, then exit");
  app.add_option("--seconds", seconds, "stop after this long (0: until SIGINT/SIGTERM)")->check(skinwbc::cli::non_negative);
  std::string mode;
  double rate_hz = 0;
  app.add_option("--mode", mode, "override rt.mode: periodic, sync (lock step, the SYNC master) or follow (lock step on the simulator's SYNC)")
      ->check(CLI::IsMember({"periodic", "sync", "follow"}));
  app.add_option("--rate-hz", rate_hz, "override rt.rate_hz")->check(CLI::Range(1.0, 10000.0));
  double sync_timeout_ms = 0;
  app.add_option("--sync-timeout-ms", sync_timeout_ms, "override rt.sync_timeout_ms (lock step)")->check(CLI::Range(0.1, 10000.0));
  skinwbc::cli::require_finite(app);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGINT, [](int) { g_stop = 1; });
  try {
    rt::ControllerConfig cfg = rt::load_config(path);
    if (!mode.empty()) cfg.rt.mode = mode == "sync" ? rt::LoopMode::sync : mode == "follow" ? rt::LoopMode::follow : rt::LoopMode::periodic;
    if (rate_hz > 0) cfg.rt.rate_hz = rate_hz;
    if (sync_timeout_ms > 0) cfg.rt.sync_timeout_ms = sync_timeout_ms;
    model::UrdfOptions uo;
    uo.floating_base = cfg.floating_base;
    const model::Model m = model::model_from_urdf_file(cfg.urdf, uo);
    {  // every link physical (the URDF loader) is not enough: a chain may still carry no inertia
      model::Data d(m);
      if (Eigen::LLT<Eigen::MatrixXd>(model::crba(m, d, m.neutral())).info() != Eigen::Success)
        throw model::ModelError(cfg.urdf + ": the mass matrix at the neutral posture is not positive definite (a joint that moves no inertia?)");
    }
    for (const auto& f : cfg.ft_sensors) m.frame_id(f.frame);
    for (const auto& s : cfg.skin) m.frame_id(s.frame);
    runtime::ControlLoop loop(cfg, m);
    rt::SensorHub& hub = loop.hub();
    if (check) {
      std::printf("%s: ok (%zu buses, %zu motor boards, %zu F/T sensors, %zu skin patches, %zu tasks, %d DoF%s)\n", path.c_str(), cfg.buses.size(),
                  hub.motors().size(), cfg.ft_sensors.size(), cfg.skin.size(), cfg.tasks.size(), m.nv, m.floating() ? ", floating base" : "");
      return 0;
    }
    std::vector<std::unique_ptr<io::CanBus>> buses;
    for (const auto& b : cfg.buses) {
      buses.push_back(std::make_unique<io::CanBus>(b.interface));
      // Kernel acceptance filters: only frames whose source is one of this bus's boards.
      std::vector<std::uint32_t> ids, masks;
      for (const auto& bd : b.boards) ids.push_back(proto::make_id(proto::MsgClass{}, bd.address, 0)), masks.push_back(0x0F0);
      // Following: the master's SYNCs too (the host side's, as a SYNC always is).
      if (cfg.rt.mode == rt::LoopMode::follow) ids.push_back(proto::make_id(proto::MsgClass::sync, proto::kHostAddress, 0)), masks.push_back(0x7F0);
      if (!buses.back()->set_filters(ids.data(), masks.data(), static_cast<int>(ids.size())))
        std::fprintf(stderr, "controller: warning: %s: acceptance filters refused; filtering in software\n", b.interface.c_str());
    }
    rt::RtOptions ro;
    ro.priority = cfg.rt.priority, ro.cpu = cfg.rt.cpu, ro.lock_memory = cfg.rt.lock_memory;
    ro.period_ns = static_cast<std::int64_t>(1e9 / cfg.rt.rate_hz);
    for (const auto& w : rt::configure_current_thread(ro)) std::fprintf(stderr, "controller: warning: %s\n", w.c_str());
    const rt::ThreadRt got = rt::current_thread_rt();  // read back from the kernel
    std::fprintf(stderr, "controller: real-time thread: %s, memory locked %ld kB\n",
                 got.fifo ? ("SCHED_FIFO priority " + std::to_string(got.priority)).c_str() : "normal scheduling", got.locked_kb);
    hub.set_sync_digest(proto::SyncDigest::window(std::getenv("SKINWBC_SYNC_DIGEST")));  // the HIL tests' oracle
    const bool follow = cfg.rt.mode == rt::LoopMode::follow;
    const bool lock_step = cfg.rt.mode == rt::LoopMode::sync || follow;
    rt::LoopStats stats;
    rt::PeriodicClock clock(ro.period_ns);
    std::uint32_t cycle = 0;
    std::uint64_t sync_timeouts = 0;
    const auto sync_timeout_ns = static_cast<std::int64_t>(cfg.rt.sync_timeout_ms * 1e6);
    const std::int64_t t0 = rt::now_ns();
    // In lock step, time is the SYNC count: frames are stamped, and inputs judged stale, in cycles
    // of the period, so a guest that stalls (UML) never makes an input look stale.
    auto sync_time = [&] { return t0 + static_cast<std::int64_t>(cycle) * ro.period_ns; };
    std::int64_t last_status = t0;
    std::printf("controller: %d DoF, %zu tasks, %s at %.0f Hz, %s\n", m.nv, cfg.tasks.size(), (loop.controller().floating ? "FloatingTsid" : loop.controller().solver->name()), cfg.rt.rate_hz,
                follow ? "lock step (following the SYNC master)" : lock_step ? "lock step (SYNC master)" : "periodic");
    std::fflush(stdout);
    // The side thread: prints state changes and the status, and runs the DDS side (publishes the
    // loop's snapshots, validates references). The loop never waits for it.
    rt::SpscQueue<StateChange, 64> changes;
    rt::Latest<Status> status;
    auto snapshots = std::make_unique<rt::Latest<runtime::Snapshot>>();
    rt::SpscQueue<rt::TaskReference, 64> references;
    std::unique_ptr<app::DdsSide> dds_side;
    if (cfg.dds.enabled) dds_side = std::make_unique<app::DdsSide>(cfg, m);
    const auto snapshot_ns = static_cast<std::int64_t>(1e9 / cfg.dds.rate_hz);  // on time: the lock step's rate varies
    std::int64_t last_snapshot = 0;
    std::atomic<bool> done{false};
    std::thread side([&] {
      StateChange c;
      Status st;
      auto snap = std::make_unique<runtime::Snapshot>();
      std::string last_message;
      auto print_changes = [&] {
        while (changes.pop(c))
          if (c.law_cycle) std::printf("controller: %s started at cycle %u (%.3f s)\n", c.script ? "script" : "force law", c.law_cycle, c.t_s);
          else std::printf("controller: state %s (stale mask 0x%x) at %.3f s\n", c.state == rt::LoopState::safe ? "SAFE" : "normal", c.stale_mask, c.t_s);
      };
      const auto period = std::chrono::microseconds(static_cast<long>(1e6 / cfg.dds.rate_hz));
      auto next = std::chrono::steady_clock::now();
      while (!done.load(std::memory_order_relaxed)) {
        print_changes();
        if (status.read(st))
          std::printf("controller: t=%.1f s state=%s cycles=%u wake-up median %.1f us read median %.1f us compute median %.1f us limited=%llu non-finite=%llu sync-timeouts=%llu late-samples=%llu missed-samples=%llu qp-fallbacks=%llu\n",
                      st.t_s, st.state == rt::LoopState::safe ? "SAFE" : "normal", st.cycles, st.wakeup_median_us, st.read_median_us,
                      st.compute_median_us, static_cast<unsigned long long>(st.limited), static_cast<unsigned long long>(st.non_finite), static_cast<unsigned long long>(st.sync_timeouts),
                      static_cast<unsigned long long>(st.late_samples), static_cast<unsigned long long>(st.missed_samples),
                      static_cast<unsigned long long>(st.qp_fallbacks));
        if (dds_side) {
          dds_side->take_references([&](const rt::TaskReference& r) { return references.push(r); });
          if (dds_side->message() != last_message) {
            last_message = dds_side->message();
            std::printf("controller: %s\n", last_message.c_str());
          }
          if (snapshots->read(*snap)) dds_side->publish(*snap);
        }
        std::fflush(stdout);
        next += period;
        std::this_thread::sleep_until(next);
        if (std::chrono::steady_clock::now() > next + 10 * period) next = std::chrono::steady_clock::now();
      }
      print_changes();
    });
    std::array<double, 4> wake_q{}, read_q{}, compute_q{};
    std::int64_t last_quantiles = 0;
    auto quantiles = [](const rt::Histogram& h, std::array<double, 4>& q) {
      q = {h.min_ns() / 1e3, h.quantile_us(0.5), h.quantile_us(0.99), h.max_ns() / 1e3};
    };
    rt::TaskReference ref;
    proto::CanFrame f;
    std::array<proto::CanFrame, 16> out;  // a bus's torque frames
    while (!g_stop && (seconds <= 0 || rt::now_ns() - t0 < static_cast<std::int64_t>(seconds * 1e9))) {
      // Read: in lock step, SYNC then every motor board's complete answer for this very cycle (a
      // late answer to an earlier SYNC does not count) and every due sensor's (its samples name
      // their SYNC), or rt.sync_timeout_ms: each cycle then sees the same inputs however UML
      // schedules the boards.
      std::int64_t woke;
      if (follow) {  // the master's next SYNC (its cycle number), frames before it taken in as they come
        bool synced = false;
        while (!synced && !g_stop && (seconds <= 0 || rt::now_ns() - t0 < static_cast<std::int64_t>(seconds * 1e9)))
          for (std::size_t b = 0; b < buses.size(); ++b) {
            if (!buses[b]->wait(buses.size() == 1 ? 100'000 : 200)) continue;
            while (buses[b]->receive(f))
              if (const auto s = proto::decode<proto::Sync>(f)) cycle = s->msg.cycle, synced = true, hub.on_sync(cycle);
              else hub.on_frame(static_cast<int>(b), f, sync_time());
          }
        if (!synced) break;
      }
      if (lock_step) {  // paced at the rate too: a SYNC per period, never faster
        woke = follow ? rt::now_ns() : clock.pace(stats);
        if (!follow) {
          ++cycle;
          hub.on_sync(cycle);
          for (auto& b : buses) b->send(*proto::encode(proto::Sync{cycle}, proto::kHostAddress));
        }
        const std::int64_t deadline = woke + sync_timeout_ns;
        for (;;) {
          if (hub.motors_complete(static_cast<std::uint8_t>(cycle)) && hub.sensors_answered()) break;
          if (rt::now_ns() > deadline) {
            ++sync_timeouts;
            break;
          }
          // One bus: block until a frame or the deadline (a frame wakes the poll; in UML a short
          // timeout costs a timer tick). Several: poll each briefly in turn.
          const auto left_us = static_cast<int>(std::clamp<std::int64_t>((deadline - rt::now_ns()) / 1000, 1, 1'000'000));
          for (std::size_t b = 0; b < buses.size(); ++b) {
            if (!buses[b]->wait(buses.size() == 1 ? left_us : 200)) continue;
            while (buses[b]->receive(f)) hub.on_frame(static_cast<int>(b), f, sync_time());
          }
        }
      } else {
        woke = clock.wait(stats);
        for (std::size_t b = 0; b < buses.size(); ++b)
          while (buses[b]->receive(f)) hub.on_frame(static_cast<int>(b), f, woke);
      }
      // References that the DDS side validated.
      while (references.pop(ref)) loop.apply(ref);
      // Check, estimate and control.
      const std::int64_t read_done = rt::now_ns();
      stats.read.add(read_done - woke);
      const std::int64_t stamp = lock_step ? sync_time() : read_done;
      loop.step(stamp);
      if (loop.changed()) changes.push({loop.state(), loop.stale_mask(), (rt::now_ns() - t0) / 1e9});
      if (loop.law_started()) changes.push({loop.state(), loop.stale_mask(), (rt::now_ns() - t0) / 1e9, cycle ? cycle : static_cast<std::uint32_t>(stats.cycles)});
      if (loop.script_started()) changes.push({loop.state(), loop.stale_mask(), (rt::now_ns() - t0) / 1e9, cycle ? cycle : static_cast<std::uint32_t>(stats.cycles), true});
      // Write.
      for (std::size_t b = 0; b < buses.size(); ++b) {  // one system call per bus
        int n = 0;
        for (std::size_t i = 0; i < loop.frames().size() && n < static_cast<int>(out.size()); ++i)
          if (loop.bus_of(i) == static_cast<int>(b)) out[static_cast<std::size_t>(n++)] = loop.frames()[i];
        if (n) buses[b]->send_batch(out.data(), n);
      }
      clock.done(stats, woke, read_done, !lock_step);  // lock step: no period to overrun (the master paces)
      if (dds_side && read_done - last_snapshot >= snapshot_ns) {
        last_snapshot = read_done;
        if (read_done - last_quantiles > 100'000'000) {  // 10 Hz: a pass over the histograms
          quantiles(stats.wakeup, wake_q), quantiles(stats.read, read_q), quantiles(stats.compute, compute_q);
          last_quantiles = read_done;
        }
        runtime::Snapshot& s = snapshots->back();
        loop.fill(s);
        s.t_ns = stamp, s.cycles = stats.cycles, s.overruns = stats.overruns, s.missed = stats.missed;
        s.wakeup_us = wake_q, s.read_us = read_q, s.compute_us = compute_q;
        s.timing = follow ? 2 : lock_step ? 1 : 0;
        snapshots->publish();
      }
      if (rt::now_ns() - last_status > 1'000'000'000) {  // once a second
        status.write({(rt::now_ns() - t0) / 1e9, stats.wakeup.quantile_us(0.5), stats.read.quantile_us(0.5), stats.compute.quantile_us(0.5), loop.state(),
                      cycle ? cycle : static_cast<std::uint32_t>(stats.cycles), loop.limited(), loop.non_finite(), sync_timeouts, hub.late_samples(),
                      hub.missed_samples(), loop.qp_fallbacks().total()});
        last_status = rt::now_ns();
      }
    }
    done = true;
    side.join();
    std::printf("controller: stopped after %u cycles; QP fallbacks to the equality law: %llu infeasible, %llu too large\n",
                cycle ? cycle : static_cast<std::uint32_t>(stats.cycles), static_cast<unsigned long long>(loop.qp_fallbacks().infeasible),
                static_cast<unsigned long long>(loop.qp_fallbacks().too_large));
    if (lock_step) {
      std::printf("controller: lock step: %llu sync timeouts, sensor samples %llu late and %llu missed\n", static_cast<unsigned long long>(sync_timeouts),
                  static_cast<unsigned long long>(hub.late_samples()), static_cast<unsigned long long>(hub.missed_samples()));
      auto digest = [](const char* what, const std::string& name, int address, const proto::SyncCycle& c) {
        if (c.digest.from != c.digest.to)
          std::printf("controller: sync digest %s %s board %d [%u, %u): %llu samples, sum %llu (%llu late)\n", what, name.c_str(), address, c.digest.from,
                      c.digest.to, static_cast<unsigned long long>(c.digest.count), static_cast<unsigned long long>(c.digest.sum),
                      static_cast<unsigned long long>(c.late()));
      };
      for (std::size_t i = 0; i < cfg.ft_sensors.size(); ++i) digest("ft", cfg.ft_sensors[i].name, cfg.ft_sensors[i].address, hub.ft()[i].sync);
      for (std::size_t p = 0; p < cfg.skin.size(); ++p)
        for (std::size_t b = 0; b < cfg.skin[p].addresses.size(); ++b) digest("skin", cfg.skin[p].name, cfg.skin[p].addresses[b], hub.skin()[p].board_sync[b]);
    }
  } catch (const std::exception& e) {  // every error names the configuration
    const std::string what = e.what();
    std::fprintf(stderr, "skinwbc-controller: %s%s\n", what.find(path) == std::string::npos ? (path + ": ").c_str() : "", what.c_str());
    return 1;
  }
  return 0;
}
