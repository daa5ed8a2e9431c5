#include "skinwbc/runtime/runner.hpp"

#include <Eigen/Cholesky>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/rt/spsc_queue.hpp"
#include "skinwbc/runtime/control_loop.hpp"
#include "skinwbc/runtime/dds_side.hpp"
#include "skinwbc/runtime/model_binding.hpp"
#include "skinwbc/runtime/read_mode.hpp"

namespace skinwbc::runtime {

namespace {

// What the loop hands to the reporting thread: it never prints itself (no I/O in the loop).
struct StateChange {
  rt::LoopState state;
  std::uint32_t stale_mask;
  double t_s;
  std::uint32_t law_cycle = 0;  // not 0: control.force_law took over at this cycle (SYNC number in lock step)
  bool script = false;          // with law_cycle: control.script started then
};
struct Status {
  double t_s = 0, wakeup_median_us = 0, read_median_us = 0, read_p99_us = 0, compute_median_us = 0;
  rt::LoopState state = rt::LoopState::safe;
  std::uint32_t cycles = 0;
  std::uint64_t limited = 0, non_finite = 0, sync_timeouts = 0, late_samples = 0, missed_samples = 0, qp_fallbacks = 0;
};

// The configuration with the command line's overrides.
rt::ControllerConfig load(const RunOptions& o) {
  rt::ControllerConfig cfg = rt::load_config(o.config);
  if (!o.mode.empty()) cfg.rt.mode = o.mode == "sync" ? rt::LoopMode::sync : o.mode == "follow" ? rt::LoopMode::follow : rt::LoopMode::periodic;
  if (o.rate_hz > 0) cfg.rt.rate_hz = o.rate_hz;
  if (o.sync_timeout_ms > 0) cfg.rt.sync_timeout_ms = o.sync_timeout_ms;
  if (!o.interface.empty()) {
    if (cfg.buses.size() != 1)
      throw rt::ConfigError(o.config + ": --interface needs one bus; this configuration has " + std::to_string(cfg.buses.size()));
    const std::string was = cfg.buses.front().interface;  // and every sensor on it
    cfg.buses.front().interface = o.interface;
    for (auto& f : cfg.ft_sensors)
      if (f.bus == was) f.bus = o.interface;
    for (auto& p : cfg.skin)
      if (p.bus == was) p.bus = o.interface;
  }
  return cfg;
}

// The model, physical (the URDF loader) and moving inertia at every joint; the configuration bound
// to it (the URDF's sensors, skinGui's layouts, every frame it names).
model::Model load_model(rt::ControllerConfig& cfg) {
  model::UrdfOptions uo;
  uo.floating_base = cfg.floating_base;
  model::Model m = model::model_from_urdf_file(cfg.urdf, uo);
  {  // every link physical (the URDF loader) is not enough: a chain may still carry no inertia
    model::Data d(m);
    if (Eigen::LLT<Eigen::MatrixXd>(model::crba(m, d, m.neutral())).info() != Eigen::Success)
      throw model::ModelError(cfg.urdf + ": the mass matrix at the neutral posture is not positive definite (a joint that moves no inertia?)");
  }
  bind_to_model(cfg, m);
  return m;
}

// The side thread: prints state changes and the status, and runs the DDS side (publishes the
// loop's snapshots, validates references). The loop never waits for it.
class SideThread {
 public:
  SideThread(const rt::ControllerConfig& cfg, const model::Model& m) : cfg_(cfg) {
    if (cfg.dds.enabled) dds_ = std::make_unique<DdsSide>(cfg, m);
  }
  ~SideThread() { stop(); }
  bool dds() const { return dds_ != nullptr; }
  void start() {
    thread_ = std::thread([this] { run(); });
  }
  void stop() {
    done_ = true;
    if (thread_.joinable()) thread_.join();
  }
  // The loop's ends of the queues.
  rt::SpscQueue<StateChange, 64> changes;
  rt::Latest<Status> status;
  std::unique_ptr<rt::Latest<Snapshot>> snapshots = std::make_unique<rt::Latest<Snapshot>>();
  rt::SpscQueue<rt::TaskReference, 64> references;

 private:
  void print_changes() {
    StateChange c;
    while (changes.pop(c))
      if (c.law_cycle) std::printf("controller: %s started at cycle %u (%.3f s)\n", c.script ? "script" : "force law", c.law_cycle, c.t_s);
      else std::printf("controller: state %s (stale mask 0x%x) at %.3f s\n", c.state == rt::LoopState::safe ? "SAFE" : "normal", c.stale_mask, c.t_s);
  }
  void print_status(const Status& st) {
    std::printf(
        "controller: t=%.1f s state=%s cycles=%u wake-up median %.1f us read median %.1f us p99 %.1f us compute median %.1f us limited=%llu non-finite=%llu sync-timeouts=%llu late-samples=%llu missed-samples=%llu qp-fallbacks=%llu\n",
        st.t_s, st.state == rt::LoopState::safe ? "SAFE" : "normal", st.cycles, st.wakeup_median_us, st.read_median_us, st.read_p99_us,
        st.compute_median_us, static_cast<unsigned long long>(st.limited), static_cast<unsigned long long>(st.non_finite),
        static_cast<unsigned long long>(st.sync_timeouts), static_cast<unsigned long long>(st.late_samples),
        static_cast<unsigned long long>(st.missed_samples), static_cast<unsigned long long>(st.qp_fallbacks));
  }
  void run() {
    Status st;
    auto snap = std::make_unique<Snapshot>();
    std::string last_message;
    const auto period = std::chrono::microseconds(static_cast<long>(1e6 / cfg_.dds.rate_hz));
    auto next = std::chrono::steady_clock::now();
    while (!done_.load(std::memory_order_relaxed)) {
      print_changes();
      if (status.read(st)) print_status(st);
      if (dds_) {
        dds_->take_references([&](const rt::TaskReference& r) { return references.push(r); });
        if (dds_->message() != last_message) {
          last_message = dds_->message();
          std::printf("controller: %s\n", last_message.c_str());
        }
        if (snapshots->read(*snap)) dds_->publish(*snap);
      }
      std::fflush(stdout);
      next += period;
      std::this_thread::sleep_until(next);
      if (std::chrono::steady_clock::now() > next + 10 * period) next = std::chrono::steady_clock::now();
    }
    print_changes();
  }

  const rt::ControllerConfig& cfg_;
  std::unique_ptr<DdsSide> dds_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

// The real-time thread's settings, as the kernel reports them back.
void configure_rt_thread(const rt::ControllerConfig& cfg) {
  rt::RtOptions ro;
  ro.priority = cfg.rt.priority, ro.cpu = cfg.rt.cpu, ro.lock_memory = cfg.rt.lock_memory;
  ro.period_ns = static_cast<std::int64_t>(1e9 / cfg.rt.rate_hz);
  for (const auto& w : rt::configure_current_thread(ro)) std::fprintf(stderr, "controller: warning: %s\n", w.c_str());
  const rt::ThreadRt got = rt::current_thread_rt();  // read back from the kernel
  std::fprintf(stderr, "controller: real-time thread: %s, memory locked %ld kB\n",
               got.fifo ? ("SCHED_FIFO priority " + std::to_string(got.priority)).c_str() : "normal scheduling", got.locked_kb);
}

// After a lock-step run: the sync timeouts, the late and missed samples, and each sensor's digest
// of the SYNCs its samples were filed under (the HIL tests' oracle).
void print_lock_step_summary(const rt::ControllerConfig& cfg, const rt::SensorHub& hub, std::uint64_t sync_timeouts) {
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
    for (std::size_t b = 0; b < cfg.skin[p].addresses.size(); ++b)
      digest("skin", cfg.skin[p].name, cfg.skin[p].addresses[b], hub.skin()[p].board_sync[b]);
}

// read -> update -> write until the mode's run ends.
void run_loop(const rt::ControllerConfig& cfg, ControlLoop& loop, CanBuses& buses, ReadMode& mode, SideThread& side) {
  rt::SensorHub& hub = loop.hub();
  rt::LoopStats stats;
  const std::int64_t t0 = mode.t0();
  const auto snapshot_ns = static_cast<std::int64_t>(1e9 / cfg.dds.rate_hz);  // on time: the lock step's rate varies
  std::int64_t last_snapshot = 0, last_status = t0, last_quantiles = 0;
  std::array<double, 4> wake_q{}, read_q{}, compute_q{};
  auto quantiles = [](const rt::Histogram& h, std::array<double, 4>& q) {
    q = {h.min_ns() / 1e3, h.quantile_us(0.5), h.quantile_us(0.99), h.max_ns() / 1e3};
  };
  auto cycles = [&] { return mode.cycle() ? mode.cycle() : static_cast<std::uint32_t>(stats.cycles); };
  rt::TaskReference ref;
  while (mode.running()) {
    if (!mode.read(buses, hub, stats)) break;          // read
    while (side.references.pop(ref)) loop.apply(ref);  // references that the DDS side validated
    const std::int64_t read_done = rt::now_ns();
    stats.read.add(read_done - mode.woke());
    const std::int64_t stamp = mode.stamp(read_done);
    loop.step(stamp);  // check, estimate and control
    const double t_s = (rt::now_ns() - t0) / 1e9;
    if (loop.changed()) side.changes.push({loop.state(), loop.stale_mask(), t_s});
    if (loop.law_started()) side.changes.push({loop.state(), loop.stale_mask(), t_s, cycles()});
    if (loop.script_started()) side.changes.push({loop.state(), loop.stale_mask(), t_s, cycles(), true});
    buses.write(loop);            // write
    mode.done(stats, read_done);  // lock step: no period to overrun (the master paces)
    if (side.dds() && read_done - last_snapshot >= snapshot_ns) {
      last_snapshot = read_done;
      if (read_done - last_quantiles > 100'000'000) {  // 10 Hz: a pass over the histograms
        quantiles(stats.wakeup, wake_q), quantiles(stats.read, read_q), quantiles(stats.compute, compute_q);
        last_quantiles = read_done;
      }
      Snapshot& s = side.snapshots->back();
      loop.fill(s);
      s.t_ns = stamp, s.cycles = stats.cycles, s.overruns = stats.overruns, s.missed = stats.missed;
      s.wakeup_us = wake_q, s.read_us = read_q, s.compute_us = compute_q;
      s.timing = cfg.rt.mode == rt::LoopMode::follow ? 2 : mode.lock_step() ? 1 : 0;
      side.snapshots->publish();
    }
    if (rt::now_ns() - last_status > 1'000'000'000) {  // once a second
      side.status.write({(rt::now_ns() - t0) / 1e9, stats.wakeup.quantile_us(0.5), stats.read.quantile_us(0.5), stats.read.quantile_us(0.99),
                         stats.compute.quantile_us(0.5), loop.state(), cycles(), loop.limited(), loop.non_finite(), mode.sync_timeouts(),
                         hub.late_samples(), hub.missed_samples(), loop.qp_fallbacks().total()});
      last_status = rt::now_ns();
    }
  }
  side.stop();
  std::printf("controller: stopped after %u cycles; QP fallbacks to the equality law: %llu infeasible, %llu too large\n", cycles(),
              static_cast<unsigned long long>(loop.qp_fallbacks().infeasible), static_cast<unsigned long long>(loop.qp_fallbacks().too_large));
}

}  // namespace

int run_controller(const RunOptions& o, const volatile std::sig_atomic_t& stop) {
  try {
    rt::ControllerConfig cfg = load(o);
    const model::Model m = load_model(cfg);
    ControlLoop loop(cfg, m);
    if (o.check) {
      std::string ifs;
      for (const auto& b : cfg.buses) ifs += (ifs.empty() ? "" : " ") + b.interface;
      std::printf("%s: ok (%zu buses: %s, %zu motor boards, %zu F/T sensors, %zu skin patches, %zu tasks, %d DoF%s)\n", o.config.c_str(),
                  cfg.buses.size(), ifs.c_str(), loop.hub().motors().size(), cfg.ft_sensors.size(), cfg.skin.size(), cfg.tasks.size(), m.nv,
                  m.floating() ? ", floating base" : "");
      return 0;
    }
    std::vector<std::string> warnings;
    CanBuses buses(cfg, warnings);
    for (const auto& w : warnings) std::fprintf(stderr, "controller: warning: %s\n", w.c_str());
    configure_rt_thread(cfg);
    loop.hub().set_sync_digest(proto::SyncDigest::window(std::getenv("SKINWBC_SYNC_DIGEST")));  // the HIL tests' oracle
    const std::unique_ptr<ReadMode> mode = make_read_mode(cfg, stop, o.seconds);
    std::printf("controller: %d DoF, %zu tasks, %s at %.0f Hz, %s\n", m.nv, cfg.tasks.size(),
                (loop.controller().floating ? "FloatingTsid" : loop.controller().solver->name()), cfg.rt.rate_hz, mode->name());
    std::fflush(stdout);
    SideThread side(cfg, m);
    side.start();
    run_loop(cfg, loop, buses, *mode, side);
    if (mode->lock_step()) print_lock_step_summary(cfg, loop.hub(), mode->sync_timeouts());
  } catch (const std::exception& e) {  // every error names the configuration
    const std::string what = e.what();
    std::fprintf(stderr, "skinwbc-controller: %s%s\n", what.find(o.config) == std::string::npos ? (o.config + ": ").c_str() : "", what.c_str());
    return 1;
  }
  return 0;
}

}  // namespace skinwbc::runtime
