// skinwbc-motor-sim: the robot's motor boards on CAN. Each board drives 3 joints (in the model's
// joint order, boards by address); commanded torques (TorqueCommand) drive the plant: our dynamics
// (fixed base, --plant ours) or MuJoCo in a scene (--plant mujoco: §4.3.1's 40 Hz motors, and the
// skin and F/T physics written to the posix boards' shared-memory channel, the truth to CSV).
// Joint states go out after every SYNC (lock step) or at --free-run-hz. A board whose commands
// stop for --watchdog-ms zeroes its torques and flags a fault until commands return.
// --scene wall-push or stand: the floating robot (its joints on the boards; the base is the plant's).
// In lock step, time is the SYNC count: after a lost SYNC the plant steps twice. With
// --sync-master the simulator is the clock (the controller follows: rt.mode follow). --drop loses
// received frames at random (the fault scenarios).
#include "skinwbc/cli.hpp"
#include <csignal>
#include <filesystem>
#include <memory>
#include <cstdio>
#include <random>

#include "skinwbc/control/experiments.hpp"
#include "skinwbc/control/simulator.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/sim_robot.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;

// Our simulator or the MuJoCo robot, behind one face.
class Plant {
 public:
  Plant(const model::Model& m, const model::VectorX& q, const sim::SimRobotOptions* mujoco) : ours_(m, 1e-4) {
    if (mujoco) robot_ = std::make_unique<sim::SimRobot>(m, q, *mujoco);
    else ours_.reset(q, model::VectorX::Zero(m.nv));
  }
  // 1 ms; the sensor readings of the step carry `sync_cycle` (0: the step count).
  void advance(const model::VectorX& tau, std::uint32_t sync_cycle) { robot_ ? robot_->step(tau, sync_cycle) : ours_.advance(tau, 1e-3); }
  const model::VectorX& q() const { return robot_ ? robot_->q() : ours_.q(); }
  const model::VectorX& v() const { return robot_ ? robot_->v() : ours_.v(); }
  double time() const { return robot_ ? robot_->time() : ours_.time(); }

 private:
  control::Simulator ours_;
  std::unique_ptr<sim::SimRobot> robot_;
};
}  // namespace

int main(int argc, char** argv) {
  // As skinwbc-sim (a link to this program), the plant simulator of [scenarios]: MuJoCo by default.
  const bool as_sim = std::filesystem::path(argv[0]).filename() == "skinwbc-sim";
  CLI::App app{as_sim ? "The plant simulator: MuJoCo's robot in a scene as the motor boards on CAN (torque commands in, joint states out), "
                        "its skin and F/T physics to the posix boards' sensor channel, the truth to CSV."
                      : "Simulated motor boards on CAN: torque commands in, joint states out, with a torque watchdog."};
  std::string can = "vcan0", urdf = std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf";
  std::vector<int> addresses;
  double watchdog_ms = 50, free_hz = 0;
  std::vector<double> q0;
  app.add_option("--can", can)->capture_default_str();
  app.add_option("--urdf", urdf)->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--addresses", addresses, "motor board addresses, 3 joints each in model order")
      ->required()
      ->delimiter(',')
      ->check(CLI::Range(1, 14));
  app.add_option("--watchdog-ms", watchdog_ms, "zero a board's torque when its commands stop this long")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--free-run-hz", free_hz, "send states at this rate instead of on SYNC (0: lock step)")->capture_default_str();
  app.add_option("--q0", q0, "initial joint positions (rad), model order")->delimiter(',');
  bool arms_forward = false;
  app.add_flag("--arms-forward", arms_forward, "start in Table 5.3's posture (arms forward and bent: gravity loads them)");
  std::string plant = as_sim ? "mujoco" : "ours";
  sim::SimRobotOptions so;
  so.twin = std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.xml";
  app.add_option("--plant", plant, "ours (our dynamics) or mujoco (MuJoCo in --scene, with sensor physics)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ours", "mujoco"}));
  app.add_option(
         "--scene", so.scene,
         "mujoco: empty, forearm-press, forearm-rope, forearm-bar or forearm-tripod (forearm-force's objects; the robot starts in its pose); floating: wall-push, stand (switch-support)")
      ->capture_default_str();
  app.add_option("--twin", so.twin, "mujoco: the robot's MJCF twin")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--press-depth", so.press_depth, "forearm-press: how deep the bar is pressed into the skin (m)")->capture_default_str();
  app.add_option("--sensors", so.sensors, "mujoco: write the boards' sensor channel (e.g. /skinwbc-sensors)");
  app.add_option("--skin-board", so.skin_board, "mujoco: the forearm skin board's address")->check(CLI::Range(1, 14));
  app.add_option("--ft-board", so.ft_board, "mujoco: the upper-arm F/T board's address")->check(CLI::Range(1, 14));
  app.add_option("--truth", so.truth, "mujoco: write the true forearm contact to this CSV every 10 ms");
  app.add_option("--motor-cutoff-hz", so.plant.motor_cutoff_hz, "mujoco: the motors' first-order low-pass (§4.3.1; 0: ideal)")->capture_default_str();
  bool sync_master = false;
  double master_hz = 1000, master_timeout_ms = 400;
  app.add_flag("--sync-master", sync_master,
               "be the lock step's clock: send SYNC, step, wait for every board's command (the controller follows: rt.mode follow)");
  app.add_option("--rate-hz", master_hz, "--sync-master: at most this many cycles a second")->capture_default_str()->check(CLI::Range(1.0, 10000.0));
  app.add_option("--sync-timeout-ms", master_timeout_ms, "--sync-master: how long a cycle waits for the commands")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  double drop = 0;
  app.add_option("--drop", drop, "lose this fraction of received frames at random (torque commands and SYNCs)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  skinwbc::cli::require_finite(app);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGINT, [](int) { g_stop = 1; });
  try {
    if (sync_master && free_hz > 0) throw std::runtime_error("--sync-master and --free-run-hz: one clock or the other");
    const bool floating = so.scene == "wall-push" || so.scene == "stand";
    if (floating && plant != "mujoco") throw std::runtime_error("--scene " + so.scene + " needs --plant mujoco");
    if (floating && !app.count("--twin")) so.twin = std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23_floating.xml";
    model::UrdfOptions uo;
    uo.floating_base = floating;
    const model::Model m = model::model_from_urdf_file(urdf, uo);
    const int nj = floating ? m.nv - 6 : m.nv, nq0 = floating ? 7 : 0, nv0 = floating ? 6 : 0;  // the boards' joints, where they start in q and v
    if (static_cast<int>(addresses.size()) * 3 < nj)
      throw std::runtime_error(std::to_string(addresses.size()) + " boards drive " + std::to_string(3 * addresses.size()) +
                               " joints; the model has " + std::to_string(nj));
    model::VectorX q = arms_forward ? control::table53_posture(m) : m.neutral();
    if (plant == "mujoco" && (so.scene == "forearm-rope" || so.scene == "forearm-bar")) q = sim::forearm_force_posture(m);
    if (floating) q = so.scene == "stand" ? control::standing_posture(m) : sim::wall_push_posture(m);
    if (!q0.empty()) {
      if (static_cast<int>(q0.size()) != m.nq) throw std::runtime_error("--q0 needs " + std::to_string(m.nq) + " values");
      for (int i = 0; i < m.nq; ++i) q[i] = q0[static_cast<std::size_t>(i)];
    }
    Plant sim(m, q, plant == "mujoco" ? &so : nullptr);
    if (plant == "mujoco")
      std::fprintf(stderr, "motor-sim: MuJoCo plant, scene %s%s%s\n", so.scene.c_str(), so.sensors.empty() ? "" : ", sensors on ",
                   so.sensors.c_str());
    const model::VectorX q_start = q;
    model::VectorX q_first = q;  // where the first torque command found the robot (free-running, it sags before)
    double held = 0;             // max |q - q_first| since then, rad
    // No acceptance filter: with one (host frames only) the demo's UML guest stalled; not understood yet.
    io::CanBus bus(can);
    const std::size_t nb = addresses.size();
    model::VectorX tau_cmd = model::VectorX::Zero(nj), tau = tau_cmd;
    std::mt19937 rng(12345);
    std::bernoulli_distribution lose(drop);
    std::uint64_t dropped = 0, catch_up = 0;
    std::uint32_t last_sync = 0;
    std::vector<std::int64_t> last_cmd(nb, rt::kNever);
    std::vector<bool> tripped(nb, true);
    std::uint32_t cycle = 0;
    std::int64_t next_free = rt::now_ns(), last_status = rt::now_ns();
    std::uint64_t steps = 0, commands = 0, status_step = 0;
    std::fprintf(stderr, "motor-sim: %zu boards, %d joints, watchdog %.0f ms, %s\n", nb, m.nv, watchdog_ms,
                 free_hz > 0 ? "free-running" : "lock step on SYNC");
    // The watchdog runs on wall time, SYNC or not (a dead host stops the SYNCs too).
    auto check_watchdog = [&] {
      const std::int64_t now = rt::now_ns();
      for (std::size_t b = 0; b < nb; ++b) {
        const bool dead = last_cmd[b] == rt::kNever || now - last_cmd[b] > static_cast<std::int64_t>(watchdog_ms * 1e6);
        if (dead && !tripped[b]) std::printf("motor-sim: board %d watchdog: torque zeroed\n", addresses[b]), std::fflush(stdout);
        if (!dead && tripped[b]) std::printf("motor-sim: board %d commands resumed\n", addresses[b]), std::fflush(stdout);
        tripped[b] = dead;
        for (int j = 0; j < 3; ++j) {
          const int k = static_cast<int>(3 * b) + j;
          if (k < nj) tau[k] = dead ? 0.0 : tau_cmd[k];
        }
      }
    };
    // Once a second of wall time, and once a second of simulated time (a starved lock step may
    // run slower than real time): also from inside the drain loop, which a busy bus keeps full.
    auto status = [&] {
      const std::int64_t now = rt::now_ns();
      if (now - last_status <= 1'000'000'000 && steps < status_step + 1000) return;
      status_step = steps;
      std::printf("motor-sim: t=%.3f s, max |q - q0| = %.2f deg, since the first command %.2f deg, %llu commands%s\n", sim.time(),
                  (sim.q() - q_start).tail(nj).cwiseAbs().maxCoeff() * 180 / M_PI, held * 180 / M_PI, static_cast<unsigned long long>(commands),
                  drop > 0 ? (", " + std::to_string(dropped) + " frames dropped, " + std::to_string(catch_up) + " catch-up steps").c_str() : "");
      std::fflush(stdout);
      last_status = now;
    };
    auto advance = [&](std::uint32_t cyc) {
      check_watchdog();
      status();
      sim.advance(tau, cyc);
      if (commands > 0) held = std::max(held, (sim.q() - q_first).tail(nj).cwiseAbs().maxCoeff());
      ++steps;
      status();
    };
    auto send_states = [&](std::uint32_t cyc) {
      std::array<proto::CanFrame, 3 * 14> out;
      int no = 0;
      for (std::size_t b = 0; b < nb; ++b) {
        proto::JointPosition p;
        proto::JointVelocity v;
        proto::JointTorque t;
        p.cycle = v.cycle = t.cycle = static_cast<std::uint8_t>(cyc);
        for (int j = 0; j < 3; ++j) {
          const int k = static_cast<int>(3 * b) + j;
          if (k >= nj) continue;
          const auto sat = [](double x) { return static_cast<std::int16_t>(std::clamp(std::lround(x), -32767L, 32767L)); };
          p.value[static_cast<std::size_t>(j)] = sat(sim.q()[nq0 + k] / 1e-4);
          v.value[static_cast<std::size_t>(j)] = sat(sim.v()[nv0 + k] / 1e-3);
          t.value[static_cast<std::size_t>(j)] = sat(tau[k] / 1e-2);
          p.valid_mask = v.valid_mask = t.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
        }
        p.fault = v.fault = t.fault = tripped[b];
        const auto addr = static_cast<std::uint8_t>(addresses[b]);
        out[static_cast<std::size_t>(no++)] = *proto::encode(p, addr);
        out[static_cast<std::size_t>(no++)] = *proto::encode(v, addr);
        out[static_cast<std::size_t>(no++)] = *proto::encode(t, addr);
      }
      bus.send_batch(out.data(), no);  // one system call
    };
    auto step_and_send = [&](std::uint32_t cyc) {
      advance(cyc);
      send_states(cyc);
    };
    proto::CanFrame f;
    // Torque commands in (and, as a follower, SYNCs); --drop loses some first.
    auto drain = [&](auto on_sync) {
      while (bus.receive(f)) {
        if (drop > 0 && lose(rng)) {
          ++dropped;
          continue;
        }
        proto::dispatch(f, [&](const auto& d) {
          using M = std::remove_cvref_t<decltype(d.msg)>;
          if constexpr (std::is_same_v<M, proto::TorqueCommand>) {
            for (std::size_t b = 0; b < nb; ++b)
              if (d.dst == addresses[b]) {
                for (int j = 0; j < 3; ++j)
                  if (static_cast<int>(3 * b) + j < nj) tau_cmd[static_cast<int>(3 * b) + j] = d.msg.torque[static_cast<std::size_t>(j)] * 1e-2;
                last_cmd[b] = rt::now_ns();
                if (commands++ == 0) q_first = sim.q();
              }
          } else if constexpr (std::is_same_v<M, proto::Sync>) {
            on_sync(d.msg.cycle);
          }
        });
      }
    };
    if (sync_master) {
      // The clock: SYNC k, a step under the last commands, the states of cycle k; then every
      // board's command (newer than the SYNC) or the timeout. Until the first command, SYNC 1 again
      // every 100 ms without a step (the controller is not up yet: the robot must not fall first).
      rt::PeriodicClock clock(static_cast<std::int64_t>(1e9 / master_hz));
      rt::LoopStats ls;
      std::uint32_t k = 1;
      std::uint64_t timeouts = 0;
      bool running = false;
      std::fprintf(stderr, "motor-sim: the SYNC master at up to %.0f Hz, waiting up to %.0f ms for the commands\n", master_hz, master_timeout_ms);
      while (!g_stop) {
        clock.pace(ls);
        bus.send(*proto::encode(proto::Sync{k}, proto::kHostAddress));  // the host side's clock
        if (running) advance(k);
        send_states(k);
        const std::int64_t sent = rt::now_ns(), deadline = sent + static_cast<std::int64_t>((running ? master_timeout_ms : 100) * 1e6);
        bool all = false;
        while (!g_stop) {
          all = true;
          for (std::size_t b = 0; b < nb; ++b) all = all && last_cmd[b] != rt::kNever && last_cmd[b] >= sent;
          const std::int64_t now = rt::now_ns();
          if (all || now >= deadline) break;
          if (bus.wait(static_cast<int>(std::min<std::int64_t>((deadline - now) / 1000 + 1, 100'000)))) drain([](std::uint32_t) {});
        }
        check_watchdog();
        status();
        if (all) running = true;
        if (running) ++k;
        if (running && !all) ++timeouts;
      }
      std::printf("motor-sim: %llu steps, %llu commands, %llu cycles without every command in time\n", static_cast<unsigned long long>(steps),
                  static_cast<unsigned long long>(commands), static_cast<unsigned long long>(timeouts));
      return 0;
    }
    // Each turn: drain the bus first (a torque command waiting in the socket is not a silent host),
    // then the watchdog, then the free-running step when it is due.
    while (!g_stop) {
      const bool readable = bus.wait(free_hz > 0 ? 500 : 1000);
      if (readable)
        drain([&](std::uint32_t cyc) {
          if (free_hz > 0) return;
          // SYNCs lost since the last: the plant keeps time with the SYNC count (a few at most).
          const std::uint32_t gap = last_sync && cyc > last_sync ? cyc - last_sync : 1;
          for (std::uint32_t k = 1; k < gap && k < 10; ++k) sim.advance(tau, last_sync + k), ++steps, ++catch_up;
          last_sync = cyc;
          step_and_send(cyc);
        });
      check_watchdog();
      const std::int64_t now = rt::now_ns();
      if (free_hz > 0 && now >= next_free) {
        step_and_send(++cycle);
        const auto period = static_cast<std::int64_t>(1e9 / free_hz);
        next_free += period;
        if (now - next_free > 5 * period) next_free = now + period;  // after a stall: resynchronise, no burst of steps
      }
      status();
    }
    std::printf("motor-sim: %llu steps, %llu commands\n", static_cast<unsigned long long>(steps), static_cast<unsigned long long>(commands));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-motor-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
