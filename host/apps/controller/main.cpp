// skinwbc-controller: the host controller. Reads the CAN buses, checks its inputs, runs the task
// set with TSID (or UF, WBCF) and sends the joint torques: read -> check -> control -> write, at
// the configured rate or in lock step, where it is the SYNC master.
//
// This first version controls frame, COM and posture tasks with references latched where the robot
// is when control starts; force tasks, skin contacts, estimation and the DDS side are still to come
// (docs/runtime.md). Stale inputs switch to the configured safe mode within the cycle; it resumes
// by itself when they return.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <memory>

#include "skinwbc/control/solvers.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/safety.hpp"
#include "skinwbc/rt/sensor_hub.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;

struct Controller {
  const rt::ControllerConfig& cfg;
  const model::Model& m;
  model::Data d{m};
  std::vector<std::unique_ptr<control::Task>> owned;
  control::TaskSet tasks;
  control::PostureTask posture{m};
  std::unique_ptr<control::TaskSolver> solver;

  Controller(const rt::ControllerConfig& c, const model::Model& model) : cfg(c), m(model) {
    for (const auto& t : c.tasks) {
      if (t.kind == rt::TaskKind::force_rigid || t.kind == rt::TaskKind::force_soft)
        throw rt::ConfigError(c.path + ": task '" + t.name + "': force tasks are not in the controller yet");
      if (t.kind == rt::TaskKind::frame) {
        auto ft = std::make_unique<control::FrameTask>(t.name, m, m.frame_id(t.frame), t.axes);
        ft->kp = t.kp, ft->kd = t.kd;
        owned.push_back(std::move(ft));
      } else {
        auto ct = std::make_unique<control::ComTask>(t.name, m, std::array<bool, 3>{t.axes[0], t.axes[1], t.axes[2]});
        ct->kp = t.kp, ct->kd = t.kd;
        owned.push_back(std::move(ct));
      }
      tasks.add(*owned.back(), t.priority);
    }
    posture.kp = c.posture_kp, posture.kd = c.posture_kd;
    tasks.set_posture(posture);
    if (c.solver == rt::SolverKind::tsid) solver = std::make_unique<control::Tsid>();
    else if (c.solver == rt::SolverKind::uf) solver = std::make_unique<control::UnifiedFramework>();
    else solver = std::make_unique<control::Wbcf>();
  }
  // References where the robot is now (on entering normal control).
  void latch(const model::VectorX& q) {
    model::forward_kinematics(m, d, q);
    for (auto& t : owned) {
      if (auto* f = dynamic_cast<control::FrameTask*>(t.get())) {
        const model::SE3 X = model::frame_placement(m, d, f->frame());
        f->set_reference(X.p);
        f->R_r = X.R;
      } else if (auto* c = dynamic_cast<control::ComTask*>(t.get())) {
        c->p_r = model::center_of_mass(m, d);
      }
    }
    posture.q_r = q;
  }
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
    Controller ctl(cfg, m);
    rt::SensorHub hub(cfg);
    if (hub.joints() < m.nv)
      throw rt::ConfigError(path + ": " + std::to_string(hub.motors().size()) + " motor boards drive " + std::to_string(hub.joints()) +
                            " joints; the model has " + std::to_string(m.nv));
    if (check) {
      std::printf("%s: ok (%zu buses, %zu motor boards, %zu F/T sensors, %zu skin patches, %zu tasks, %d DoF)\n", path.c_str(), cfg.buses.size(),
                  hub.motors().size(), cfg.ft_sensors.size(), cfg.skin.size(), cfg.tasks.size(), m.nv);
      return 0;
    }
    std::vector<std::unique_ptr<io::CanBus>> buses;
    for (const auto& b : cfg.buses) buses.push_back(std::make_unique<io::CanBus>(b.interface));
    rt::StaleSupervisor sup;
    for (std::size_t i = 0; i < cfg.ft_sensors.size(); ++i) sup.add_source(static_cast<std::int64_t>(cfg.safety.stale_ft_ms * 1e6));
    for (std::size_t i = 0; i < hub.motors().size(); ++i) sup.add_source(static_cast<std::int64_t>(cfg.safety.stale_board_ms * 1e6));
    rt::RtOptions ro;
    ro.priority = cfg.rt.priority, ro.cpu = cfg.rt.cpu, ro.lock_memory = cfg.rt.lock_memory;
    ro.period_ns = static_cast<std::int64_t>(1e9 / cfg.rt.rate_hz);
    for (const auto& w : rt::configure_current_thread(ro)) std::fprintf(stderr, "controller: warning: %s\n", w.c_str());
    const double dt = 1.0 / cfg.rt.rate_hz;
    const bool lock_step = cfg.rt.mode == rt::LoopMode::sync;
    const rt::TorqueLimits limits{cfg.safety.torque_limit, cfg.safety.torque_rate_limit};
    model::VectorX q(m.nv), v(m.nv), tau = model::VectorX::Zero(m.nv), prev = tau, safe = tau;
    rt::LoopStats stats;
    rt::PeriodicClock clock(ro.period_ns);
    rt::LoopState state = rt::LoopState::safe;
    std::uint32_t cycle = 0;
    std::uint8_t seq = 0;
    std::uint64_t limited = 0, non_finite = 0;
    const std::int64_t t0 = rt::now_ns();
    std::int64_t last_status = t0;
    std::printf("controller: %d DoF, %zu tasks, %s at %.0f Hz, %s\n", m.nv, cfg.tasks.size(), ctl.solver->name(), cfg.rt.rate_hz,
                lock_step ? "lock step (SYNC master)" : "periodic");
    std::fflush(stdout);
    proto::CanFrame f;
    while (!g_stop && (seconds <= 0 || rt::now_ns() - t0 < static_cast<std::int64_t>(seconds * 1e9))) {
      // Read: in lock step, SYNC then the motor boards' answers for this cycle (or the period).
      std::int64_t woke;
      if (lock_step) {
        woke = rt::now_ns();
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
      // Check: staleness.
      for (std::size_t i = 0; i < hub.ft().size(); ++i) sup.seen(static_cast<int>(i), hub.ft()[i].t_ns);
      for (std::size_t i = 0; i < hub.motors().size(); ++i) sup.seen(static_cast<int>(hub.ft().size() + i), hub.motors()[i].t_ns);
      const rt::LoopState now_state = sup.update(rt::now_ns());
      q = hub.q().head(m.nv);
      v = hub.v().head(m.nv);
      if (now_state != state) {
        std::printf("controller: state %s (stale mask 0x%x) at %.3f s\n", now_state == rt::LoopState::safe ? "SAFE" : "normal", sup.stale_mask(),
                    (rt::now_ns() - t0) / 1e9);
        std::fflush(stdout);
        if (now_state == rt::LoopState::normal) ctl.latch(q);
        state = now_state;
      }
      // Control.
      if (cfg.safety.safe_mode == rt::SafeMode::gravity_damping) {
        safe = model::gravity_torques(m, ctl.d, q);
        safe.noalias() -= cfg.safety.damping * v;
      } else {
        safe.setZero();
      }
      if (state == rt::LoopState::normal) tau = ctl.solver->solve(m, ctl.d, control::RobotState{q, v}, ctl.tasks);
      else tau = safe;
      const rt::LimitReport lr = rt::limit_torques(tau, prev, safe, dt, limits);
      limited += static_cast<std::uint64_t>(lr.clamped + lr.rate_limited);
      non_finite += lr.non_finite;
      prev = tau;
      // Write: 3 joints a motor board.
      ++seq;
      for (int i = 0; i < static_cast<int>(hub.motors().size()); ++i) {
        proto::TorqueCommand c;
        c.seq = seq;
        for (int j = 0; j < 3; ++j) {
          const int k = 3 * i + j;
          if (k < m.nv) c.torque[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::clamp(std::lround(tau[k] / 1e-2), -32767L, 32767L));
        }
        buses[static_cast<std::size_t>(hub.motor_bus(i))]->send(*proto::encode(c, proto::kHostAddress, hub.motor_address(i)));
      }
      if (!lock_step) clock.done(stats, woke);
      if (rt::now_ns() - last_status > 1'000'000'000) {  // the DDS side will take this over
        std::printf("controller: t=%.1f s state=%s cycles=%u wake-up median %.1f us compute median %.1f us limited=%llu non-finite=%llu\n",
                    (rt::now_ns() - t0) / 1e9, state == rt::LoopState::safe ? "SAFE" : "normal", cycle ? cycle : static_cast<std::uint32_t>(stats.cycles),
                    stats.wakeup.quantile_us(0.5), stats.compute.quantile_us(0.5), static_cast<unsigned long long>(limited),
                    static_cast<unsigned long long>(non_finite));
        std::fflush(stdout);
        last_status = rt::now_ns();
      }
    }
    std::printf("controller: stopped after %u cycles\n", cycle ? cycle : static_cast<std::uint32_t>(stats.cycles));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-controller: %s\n", e.what());
    return 1;
  }
  return 0;
}
