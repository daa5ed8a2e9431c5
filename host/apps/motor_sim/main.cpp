// skinwbc-motor-sim: the robot's motor boards on CAN. Each board drives 3 joints (in the model's
// joint order, boards by address); commanded torques (TorqueCommand) drive the plant: our dynamics
// (fixed base, --plant ours) or MuJoCo in a scene (--plant mujoco: §4.3.1's 40 Hz motors, and the
// skin and F/T physics written to the posix boards' shared-memory channel, the truth to CSV).
// Joint states go out after every SYNC (lock step) or at --free-run-hz. A board whose commands
// stop for --watchdog-ms zeroes its torques and flags a fault until commands return. Until the
// first command the robot is held still where it started (time passes; Plant::hold).
// --scene wall-push or stand: the floating robot (its joints on the boards; the base is the plant's).
// In lock step, time is the SYNC count: after a lost SYNC the plant steps twice. With
// --sync-master the simulator is the clock (the controller follows: rt.mode follow). --drop loses
// received frames at random (the fault scenarios).
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <csignal>
#include <filesystem>
#include <memory>
#include <cstdio>
#include <random>

#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/plant.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;

struct Options {
  std::string can = "vcan0", urdf = cli::data_dir("robots") + "/humanoid23.urdf", plant = "ours";
  std::vector<int> addresses;
  double watchdog_ms = 50, free_hz = 0, master_hz = 1000, master_timeout_ms = 400, drop = 0;
  std::vector<double> q0;
  bool arms_forward = false, sync_master = false;
  sim::SimRobotOptions so;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--can", o.can)->capture_default_str();
  app.add_option("--urdf", o.urdf)->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--addresses", o.addresses, "motor board addresses, 3 joints each in model order")
      ->required()
      ->delimiter(',')
      ->check(CLI::Range(1, 14));
  app.add_option("--watchdog-ms", o.watchdog_ms, "zero a board's torque when its commands stop this long")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--free-run-hz", o.free_hz, "send states at this rate instead of on SYNC (0: lock step)")->capture_default_str();
  app.add_option("--q0", o.q0, "initial joint positions (rad), model order")->delimiter(',');
  app.add_flag("--arms-forward", o.arms_forward, "start in Table 5.3's posture (arms forward and bent: gravity loads them)");
  app.add_option("--plant", o.plant, "ours (our dynamics) or mujoco (MuJoCo in --scene, with sensor physics)")
      ->capture_default_str()
      ->check(CLI::IsMember({"ours", "mujoco"}));
  app.add_option(
         "--scene", o.so.scene,
         "mujoco: empty, forearm-press, forearm-rope, forearm-bar or forearm-tripod (forearm-force's objects; the robot starts in its pose); floating: wall-push, stand (switch-support)")
      ->capture_default_str();
  app.add_option("--twin", o.so.twin, "mujoco: the robot's MJCF twin (default: ROBOT.xml, or ROBOT_floating.xml, beside --urdf)")
      ->check(CLI::ExistingFile);
  app.add_option("--press-depth", o.so.press_depth, "forearm-press: how deep the bar is pressed into the skin (m)")->capture_default_str();
  app.add_option("--sensors", o.so.sensors, "mujoco: write the boards' sensor channel (e.g. /skinwbc-sensors)");
  app.add_option("--skin-board", o.so.skin_boards, "mujoco: the forearm skin boards' addresses, taxel slot s on the (s / 192)th (A,B,...)")
      ->delimiter(',')
      ->check(CLI::Range(1, 14));
  app.add_option("--skin-taxels", o.so.skin_taxels,
                 "mujoco, forearm-rope/-bar/-tripod: the forearm's patch, a positions file (skinGui's format, in the stance's forearm frame; "
                 "default: the generated patch)")
      ->check(CLI::ExistingFile);
  app.add_option("--ft-board", o.so.ft_board, "mujoco: the upper-arm F/T board's address")->check(CLI::Range(1, 14));
  app.add_option("--truth", o.so.truth, "mujoco: write the true forearm contact to this CSV every 10 ms");
  app.add_option("--motor-cutoff-hz", o.so.plant.motor_cutoff_hz, "mujoco: the motors' first-order low-pass (§4.3.1; 0: ideal)")
      ->capture_default_str();
  app.add_flag("--sync-master", o.sync_master,
               "be the lock step's clock: send SYNC, step, wait for every board's command (the controller follows: rt.mode follow)");
  app.add_option("--rate-hz", o.master_hz, "--sync-master: at most this many cycles a second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  app.add_option("--sync-timeout-ms", o.master_timeout_ms, "--sync-master: how long a cycle waits for the commands")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  app.add_option("--drop", o.drop, "lose this fraction of received frames at random (torque commands and SYNCs)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
}

bool is_floating(const Options& o) { return o.so.scene == "wall-push" || o.so.scene == "stand"; }

// The start posture: the scene's, Table 5.3's, or --q0.
model::VectorX start_posture(const Options& o, const model::Model& m) {
  model::VectorX q = o.arms_forward ? sim::table53_posture(m, sim::stance_for(o.urdf).arms_forward) : m.neutral();
  if (o.plant == "mujoco" && (o.so.scene == "forearm-rope" || o.so.scene == "forearm-bar" || o.so.scene == "forearm-tripod"))
    q = sim::skin_arm_posture(m, o.so.stance.forearm);                                                      // forearm-force's pose
  if (is_floating(o)) q = sim::standing_posture(m, sim::stance_for(o.urdf), 0, o.so.scene == "wall-push");  // ROBOT.stance.yaml
  if (!o.q0.empty()) {
    if (static_cast<int>(o.q0.size()) != m.nq) throw std::runtime_error("--q0 needs " + std::to_string(m.nq) + " values");
    for (int i = 0; i < m.nq; ++i) q[i] = o.q0[static_cast<std::size_t>(i)];
  }
  return q;
}

// The boards given must drive every joint (before the plant or the bus is opened).
std::size_t checked_boards(std::size_t nb, int nj) {
  if (static_cast<int>(nb) * 3 < nj)
    throw std::runtime_error(std::to_string(nb) + " boards drive " + std::to_string(3 * nb) + " joints; the model has " + std::to_string(nj));
  return nb;
}

// The motor boards over one plant: torque commands in, joint states out, a watchdog per board.
class MotorBoards {
 public:
  MotorBoards(const Options& o, const model::Model& m, const model::VectorX& q)
      : o_(o),
        floating_(is_floating(o)),
        nj_(floating_ ? m.nv - 6 : m.nv),
        nq0_(floating_ ? 7 : 0),
        nv0_(floating_ ? 6 : 0),
        nb_(checked_boards(o.addresses.size(), nj_)),
        sim_(sim::make_plant(m, q, o.plant == "mujoco" ? &o.so : nullptr)),
        q_start_(q),
        q_first_(q),
        bus_(o.can),  // no acceptance filter: with one (host frames only) the demo's UML guest stalled; not understood yet
        tau_cmd_(model::VectorX::Zero(nj_)),
        tau_(tau_cmd_),
        lose_(o.drop),
        last_cmd_(nb_, rt::kNever),
        tripped_(nb_, true) {
    if (o.plant == "mujoco")
      std::fprintf(stderr, "motor-sim: MuJoCo plant, scene %s%s%s\n", o.so.scene.c_str(), o.so.sensors.empty() ? "" : ", sensors on ",
                   o.so.sensors.c_str());
    std::fprintf(stderr, "motor-sim: %zu boards, %d joints, watchdog %.0f ms, %s\n", nb_, m.nv, o.watchdog_ms,
                 o.free_hz > 0 ? "free-running" : "lock step on SYNC");
  }

  // The clock: SYNC k, a step under the last commands, the states of cycle k; then every board's
  // command (newer than the SYNC) or the timeout. Until the first command, SYNC 1 again every
  // 100 ms without a step (the controller is not up yet: the robot must not fall first).
  void run_sync_master() {
    rt::PeriodicClock clock(static_cast<std::int64_t>(1e9 / o_.master_hz));
    rt::LoopStats ls;
    std::uint32_t k = 1;
    std::uint64_t timeouts = 0;
    bool running = false;
    std::fprintf(stderr, "motor-sim: the SYNC master at up to %.0f Hz, waiting up to %.0f ms for the commands\n", o_.master_hz, o_.master_timeout_ms);
    while (!g_stop) {
      clock.pace(ls);
      bus_.send(*proto::encode(proto::Sync{k}, proto::kHostAddress));  // the host side's clock
      if (running) advance(k);
      send_states(k);
      const std::int64_t sent = rt::now_ns(), deadline = sent + static_cast<std::int64_t>((running ? o_.master_timeout_ms : 100) * 1e6);
      bool all = false;
      while (!g_stop) {
        all = true;
        for (std::size_t b = 0; b < nb_; ++b) all = all && last_cmd_[b] != rt::kNever && last_cmd_[b] >= sent;
        const std::int64_t now = rt::now_ns();
        if (all || now >= deadline) break;
        if (bus_.wait(static_cast<int>(std::min<std::int64_t>((deadline - now) / 1000 + 1, 100'000)))) drain([](std::uint32_t) {});
      }
      check_watchdog();
      status();
      if (all) running = true;
      if (running) ++k;
      if (running && !all) ++timeouts;
    }
    std::printf("motor-sim: %llu steps, %llu commands, %llu cycles without every command in time\n", static_cast<unsigned long long>(steps_),
                static_cast<unsigned long long>(commands_), static_cast<unsigned long long>(timeouts));
  }

  // Each turn: drain the bus first (a torque command waiting in the socket is not a silent host),
  // then the watchdog, then the free-running step when it is due.
  void run_on_sync_or_free() {
    std::uint32_t last_sync = 0, cycle = 0;
    std::int64_t next_free = rt::now_ns();
    while (!g_stop) {
      const bool readable = bus_.wait(o_.free_hz > 0 ? 500 : 1000);
      if (readable)
        drain([&](std::uint32_t cyc) {
          if (o_.free_hz > 0) return;
          // SYNCs lost since the last: the plant keeps time with the SYNC count (a few at most).
          const std::uint32_t gap = last_sync && cyc > last_sync ? cyc - last_sync : 1;
          for (std::uint32_t k = 1; k < gap && k < 10; ++k) plant_period(last_sync + k), ++steps_, ++catch_up_;
          last_sync = cyc;
          advance(cyc);
          send_states(cyc);
        });
      check_watchdog();
      const std::int64_t now = rt::now_ns();
      if (o_.free_hz > 0 && now >= next_free) {
        advance(++cycle);
        send_states(cycle);
        const auto period = static_cast<std::int64_t>(1e9 / o_.free_hz);
        next_free += period;
        if (now - next_free > 5 * period) next_free = now + period;  // after a stall: resynchronise, no burst of steps
      }
      status();
    }
    std::printf("motor-sim: %llu steps, %llu commands\n", static_cast<unsigned long long>(steps_), static_cast<unsigned long long>(commands_));
  }

 private:
  // The watchdog runs on wall time, SYNC or not (a dead host stops the SYNCs too).
  void check_watchdog() {
    const std::int64_t now = rt::now_ns();
    for (std::size_t b = 0; b < nb_; ++b) {
      const bool dead = last_cmd_[b] == rt::kNever || now - last_cmd_[b] > static_cast<std::int64_t>(o_.watchdog_ms * 1e6);
      if (dead && !tripped_[b]) std::printf("motor-sim: board %d watchdog: torque zeroed\n", o_.addresses[b]), std::fflush(stdout);
      if (!dead && tripped_[b]) std::printf("motor-sim: board %d commands resumed\n", o_.addresses[b]), std::fflush(stdout);
      tripped_[b] = dead;
      for (int j = 0; j < 3; ++j) {
        const int k = static_cast<int>(3 * b) + j;
        if (k < nj_) tau_[k] = dead ? 0.0 : tau_cmd_[k];
      }
    }
  }

  // Once a second of wall time, and once a second of simulated time (a starved lock step may run
  // slower than real time): also from inside the drain loop, which a busy bus keeps full.
  void status() {
    const std::int64_t now = rt::now_ns();
    if (now - last_status_ <= 1'000'000'000 && steps_ < status_step_ + 1000) return;
    status_step_ = steps_;
    std::printf("motor-sim: t=%.3f s, max |q - q0| = %.2f deg, since the first command %.2f deg, %llu commands%s\n", sim_->time(),
                (sim_->q() - q_start_).tail(nj_).cwiseAbs().maxCoeff() * 180 / M_PI, held_ * 180 / M_PI, static_cast<unsigned long long>(commands_),
                o_.drop > 0 ? (", " + std::to_string(dropped_) + " frames dropped (" + std::to_string(dropped_syncs_) + " SYNCs), " +
                               std::to_string(catch_up_) + " catch-up steps")
                                  .c_str()
                            : "");
    std::fflush(stdout);
    last_status_ = now;
  }

  void advance(std::uint32_t cyc) {
    check_watchdog();
    status();
    plant_period(cyc);
    if (commands_ > 0) held_ = std::max(held_, (sim_->q() - q_first_).tail(nj_).cwiseAbs().maxCoeff());
    ++steps_;
    status();
  }

  // Until the first torque command the robot is held where it started (on its stand, as a real
  // robot's boards hold it before the host takes over): how long the controller takes to start
  // does not change the run.
  void plant_period(std::uint32_t cyc) {
    if (commands_ == 0) sim_->hold(cyc);
    else sim_->advance(tau_, cyc);
  }

  void send_states(std::uint32_t cyc) {
    std::array<proto::CanFrame, 3 * 14> out;
    int no = 0;
    const auto sat = [](double x) { return static_cast<std::int16_t>(std::clamp(std::lround(x), -32767L, 32767L)); };
    for (std::size_t b = 0; b < nb_; ++b) {
      proto::JointPosition p;
      proto::JointVelocity v;
      proto::JointTorque t;
      p.cycle = v.cycle = t.cycle = static_cast<std::uint8_t>(cyc);
      for (int j = 0; j < 3; ++j) {
        const int k = static_cast<int>(3 * b) + j;
        if (k >= nj_) continue;
        p.value[static_cast<std::size_t>(j)] = sat(sim_->q()[nq0_ + k] / proto::lsb_of<proto::JointPosition>("value"));
        v.value[static_cast<std::size_t>(j)] = sat(sim_->v()[nv0_ + k] / proto::lsb_of<proto::JointVelocity>("value"));
        t.value[static_cast<std::size_t>(j)] = sat(tau_[k] / proto::lsb_of<proto::JointTorque>("value"));
        p.valid_mask = v.valid_mask = t.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
      }
      p.fault = v.fault = t.fault = tripped_[b];
      const auto addr = static_cast<std::uint8_t>(o_.addresses[b]);
      out[static_cast<std::size_t>(no++)] = *proto::encode(p, addr);
      out[static_cast<std::size_t>(no++)] = *proto::encode(v, addr);
      out[static_cast<std::size_t>(no++)] = *proto::encode(t, addr);
    }
    bus_.send_batch(out.data(), no);  // one system call
  }

  // Torque commands in (and, as a follower, SYNCs); --drop loses some first.
  template <class OnSync>
  void drain(OnSync&& on_sync) {
    proto::CanFrame f;
    while (bus_.receive(f)) {
      if (o_.drop > 0 && lose_(rng_)) {
        ++dropped_;
        if (proto::decode<proto::Sync>(f)) ++dropped_syncs_;
        continue;
      }
      proto::dispatch(f, [&](const auto& d) {
        using M = std::remove_cvref_t<decltype(d.msg)>;
        if constexpr (std::is_same_v<M, proto::TorqueCommand>) {
          for (std::size_t b = 0; b < nb_; ++b)
            if (d.dst == o_.addresses[b]) {
              for (int j = 0; j < 3; ++j)
                if (static_cast<int>(3 * b) + j < nj_)
                  tau_cmd_[static_cast<int>(3 * b) + j] = d.msg.torque[static_cast<std::size_t>(j)] * proto::lsb_of<proto::TorqueCommand>("torque");
              last_cmd_[b] = rt::now_ns();
              if (commands_++ == 0) q_first_ = sim_->q();
            }
        } else if constexpr (std::is_same_v<M, proto::Sync>) {
          on_sync(d.msg.cycle);
        }
      });
    }
  }

  const Options& o_;
  const bool floating_;
  const int nj_, nq0_, nv0_;  // the boards' joints, where they start in q and v
  const std::size_t nb_;
  std::unique_ptr<sim::Plant> sim_;
  const model::VectorX q_start_;
  model::VectorX q_first_;  // where the first torque command found the robot (held there until then)
  double held_ = 0;         // max |q - q_first| since then, rad
  io::CanBus bus_;
  model::VectorX tau_cmd_, tau_;
  std::mt19937 rng_{12345};
  std::bernoulli_distribution lose_;
  std::uint64_t dropped_ = 0, dropped_syncs_ = 0, catch_up_ = 0, steps_ = 0, commands_ = 0, status_step_ = 0;
  std::vector<std::int64_t> last_cmd_;
  std::vector<bool> tripped_;
  std::int64_t last_status_ = rt::now_ns();
};

}  // namespace

int main(int argc, char** argv) {
  // As skinwbc-sim (a link to this program), the plant simulator of [scenarios]: MuJoCo by default.
  const bool as_sim = std::filesystem::path(argv[0]).filename() == "skinwbc-sim";
  CLI::App app{as_sim ? "The plant simulator: MuJoCo's robot in a scene as the motor boards on CAN (torque commands in, joint states out), "
                        "its skin and F/T physics to the posix boards' sensor channel, the truth to CSV."
                      : "Simulated motor boards on CAN: torque commands in, joint states out, with a torque watchdog."};
  Options o;
  o.plant = as_sim ? "mujoco" : "ours";
  add_options(app, o);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  skinwbc::cli::stop_on_signals(g_stop);
  try {
    if (o.sync_master && o.free_hz > 0) throw std::runtime_error("--sync-master and --free-run-hz: one clock or the other");
    const bool floating = is_floating(o);
    if (floating && o.plant != "mujoco") throw std::runtime_error("--scene " + o.so.scene + " needs --plant mujoco");
    if (o.so.twin.empty()) {  // beside the URDF
      const auto dot = o.urdf.rfind(".urdf");
      o.so.twin = (dot == std::string::npos ? o.urdf : o.urdf.substr(0, dot)) + (floating ? "_floating" : "") + ".xml";
    }
    model::UrdfOptions uo;
    uo.floating_base = floating;
    const model::Model m = model::model_from_urdf_file(o.urdf, uo);
    if (o.plant == "mujoco") o.so.stance = sim::stance_for(o.urdf);  // its arm with the skin, soles and hand: ROBOT.stance.yaml
    MotorBoards boards(o, m, start_posture(o, m));
    if (o.sync_master) boards.run_sync_master();
    else boards.run_on_sync_or_free();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-motor-sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
