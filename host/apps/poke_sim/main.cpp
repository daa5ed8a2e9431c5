// skinwbc-poke-sim: §2.3's calibration rig on the bench (scenario calibrate-skin). The arm held in
// the 7 poses of Table 2.1, a tip poking the forearm's skin (or --taxels' patch): the pokes of simulate_pokes (the same
// random draws as direct mode's dataset), each held for --hold-cycles, their physics written to the
// posix boards' sensor channel (raw capacitance counts through sim::SkinModel, raw strain counts of
// the true sensor wrench through sim::FtModel) and the arm's joint positions sent as the motor
// boards'. The lock step's clock: SYNC k, the physics and joints of cycle k (the boards read them on
// SYNC k + 1), then the answer to SYNC k of every board due to answer it (rt::SensorHub: samples
// name their SYNC), at most --stall-s.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <csignal>
#include <cstdio>

#include "skinwbc/estimation/poke_dataset.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/sensor_hub.hpp"
#include "skinwbc/sim/sensors.hpp"
#include "skinwbc/sim/stance.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;

struct Options {
  std::string can = "vcan0", sensors = simshm::kDefaultName, urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  std::string direct_out, reference, mesh_out, json, taxels_in, cover_in, frame;
  std::vector<int> motors = {6, 7, 8, 9, 10, 11, 12, 13};
  int skin_addr = 2, ft_addr = 5, hold = 20;
  double stall_s = 10, warmup_s = 30, ft_noise = 0.3, rate_hz = 250;
  std::vector<double> full_scale = {100, 100, 100, 10, 10, 10};
  estimation::PokeSimulatorOptions po;
  Options() { po.pokes_per_minute = 6, po.rest_samples = 10; }
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--can", o.can, "the bus")->capture_default_str();
  app.add_option("--sensors", o.sensors, "the sensor channel (shared memory) the posix boards read")->capture_default_str();
  app.add_option("--skin-board", o.skin_addr, "the skin board's address")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--ft-board", o.ft_addr, "the F/T board's address")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--motors", o.motors, "the motor boards' addresses, 3 joints each in the model's order")
      ->capture_default_str()
      ->check(CLI::Range(0, 15));
  app.add_option("--urdf", o.urdf, "robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--seed", o.po.seed, "the pokes' random draws")->capture_default_str();
  app.add_option("--pokes-per-minute", o.po.pokes_per_minute, "per pose, times its Table 2.1 duration")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--rest-samples", o.po.rest_samples, "rest samples per pose, for the tare")->capture_default_str()->check(CLI::Range(1, 10000));
  app.add_option("--hold-cycles", o.hold, "SYNC cycles each poke (or rest sample) is held: the skin board's period, 20 at 50 Hz")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  app.add_option("--ft-noise", o.ft_noise, "F/T noise, N (std; the torques' is 1/20 of it in N m, as direct mode's)")
      ->capture_default_str()
      ->check(skinwbc::cli::non_negative);
  app.add_option("--rate-hz", o.rate_hz,
                 "at most this many cycles a second (0: as fast as the boards answer); a recorder in UML takes about 5 k frames/s")
      ->capture_default_str()
      ->check(skinwbc::cli::non_negative);
  app.add_option("--ft-full-scale", o.full_scale, "the F/T board's Q15 full scale: Fx Fy Fz (N) Tx Ty Tz (N m); the recorder's --full-scale")
      ->expected(6)
      ->capture_default_str();
  app.add_option("--stall-s", o.stall_s,
                 "wait for the answer of every board due to answer a SYNC at most this long (a UML stall); 3 such in a row end the run")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 600.0));
  app.add_option("--warmup-s", o.warmup_s, "wait for the boards' first answers at most this long")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--taxels", o.taxels_in,
                 "the patch: a taxel file (ours or iCub's) instead of the generated forearm; at most one skin board's taxels")
      ->check(CLI::ExistingFile);
  app.add_option("--cover", o.cover_in, "the patch's cover: a mesh file (without it, each taxel's tangent plane)")
      ->check(CLI::ExistingFile)
      ->needs("--taxels");
  app.add_option("--frame", o.frame, "the patch's model frame (--taxels' coordinates; default: the stance file's forearm.frame)");
  app.add_option("--direct", o.direct_out, "also write the same pokes through direct mode's sensor model (a poke dataset)");
  app.add_option("--reference", o.reference, "also write the true taxel positions (taxel file)");
  app.add_option("--mesh", o.mesh_out, "also write the patch's surface mesh");
  app.add_option("--json", o.json, "also write the run's counts (events, cycles, late, missed and unanswered while poking) as JSON");
}

// The generated forearm, or --taxels' patch: at most one skin board's taxels.
estimation::SkinPatch load_patch(const Options& o, const model::Model& m) {
  for (int a : o.motors)
    if (a == o.skin_addr || a == o.ft_addr) throw std::runtime_error("--motors: address " + std::to_string(a) + " is the skin or the F/T board's");
  if (o.skin_addr == o.ft_addr) throw std::runtime_error("--skin-board and --ft-board: the same address");
  if (m.nv > 3 * static_cast<int>(o.motors.size()))
    throw std::runtime_error("--motors: " + std::to_string(o.motors.size()) + " boards cannot report " + std::to_string(m.nv) + " joints");
  if (o.taxels_in.empty()) return estimation::make_forearm_patch(o.frame);
  std::vector<std::string> warnings;
  estimation::SkinPatch patch = estimation::read_skin_patch(o.taxels_in, o.cover_in, o.frame, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  m.frame_id(o.frame);                                      // throws for a frame the model lacks
  const std::size_t board = simshm::Reading{}.skin.size();  // one skin board's taxels
  if (patch.taxels.size() > board)
    throw std::runtime_error(o.taxels_in + ": " + std::to_string(patch.taxels.size()) + " taxels, but the rig pokes one skin board, which reads " +
                             std::to_string(board));
  return patch;
}

// Who answers: the skin and F/T boards (their regular answers end a cycle).
rt::ControllerConfig answering_boards(const Options& o) {
  rt::ControllerConfig hc;
  hc.buses.push_back(
      {o.can,
       false,
       {{static_cast<std::uint8_t>(o.skin_addr), proto::BoardType::skin}, {static_cast<std::uint8_t>(o.ft_addr), proto::BoardType::ft}}});
  rt::FtSensorConfig fs;
  fs.name = "ft", fs.bus = o.can, fs.address = static_cast<std::uint8_t>(o.ft_addr);
  hc.ft_sensors.push_back(fs);
  rt::SkinPatchConfig sp;
  sp.name = "skin", sp.bus = o.can, sp.addresses = {static_cast<std::uint8_t>(o.skin_addr)};
  hc.skin.push_back(sp);
  return hc;
}

// The physics: the tip's response as direct mode's (sigma), the F/T noise as its.
sim::FtModelOptions ft_options(const Options& o) {
  sim::FtModelOptions fo;
  for (int i = 0; i < 6; ++i) fo.full_scale[static_cast<std::size_t>(i)] = o.full_scale[static_cast<std::size_t>(i)];
  fo.noise = o.ft_noise * std::sqrt(3.0) / fo.full_scale[0] * 32768;  // uniform +-a has std a / sqrt(3)
  fo.torque_noise = o.ft_noise / 20 * std::sqrt(3.0) / fo.full_scale[3] * 32768;
  return fo;
}

// The rig as the lock step's clock over the posix boards.
class PokeRig {
 public:
  PokeRig(const Options& o, const model::Model& m, const estimation::SkinPatch& patch, const std::vector<std::string>& joints)
      : o_(o),
        m_(m),
        skin_(patch, skin_options(o)),
        ft_(ft_options(o)),
        writer_(o.sensors),
        hc_(answering_boards(o)),
        hub_(hc_),
        bus_(o.can),
        clock_(o.rate_hz > 0 ? static_cast<std::int64_t>(1e9 / o.rate_hz) : 1) {
    for (const auto& name : joints)
      for (const auto& j : m.joints)
        if (j.name == name) joint_q_.push_back(j.idx_q);
  }

  // Physics at rest before the first SYNC (the skin board's baselines), then rest cycles in the
  // first pose until both boards answer regularly. False if they do not within --warmup-s.
  bool warm_up(const estimation::PokeTruth& rest) {
    write_physics(rest);
    const std::int64_t t0 = rt::now_ns();
    int settled = 0;
    while (!g_stop && settled < 3 * o_.hold) {
      cycle(rest);
      const bool both = hub_.ft()[0].t_ns != rt::kNever && hub_.skin()[0].board_t_ns[0] != rt::kNever;
      settled = both ? settled + 1 : 0;
      if (rt::now_ns() - t0 > static_cast<std::int64_t>(o_.warmup_s * 1e9)) {
        std::fprintf(stderr, "skinwbc-poke-sim: no answer within %.0f s from the %s (is it running on %s?)\n", o_.warmup_s,
                     hub_.ft()[0].t_ns == rt::kNever ? "F/T board" : "skin board", o_.can.c_str());
        return false;
      }
    }
    std::fprintf(stderr, "poke-sim: both boards answer (after %u cycles); poking\n", k_);
    late0_ = hub_.late_samples(), missed0_ = hub_.missed_samples(), stalled0_ = stalled_;  // the warm-up's: before the boards' periods are known
    return true;
  }

  void play(const std::vector<estimation::PokeTruth>& truth, int datasets) {
    std::int64_t last_status = rt::now_ns();
    for (std::size_t i = 0; i < truth.size() && !g_stop; ++i) {
      for (int c = 0; c < o_.hold && !g_stop; ++c) cycle(truth[i]);
      if (rt::now_ns() - last_status > 2'000'000'000) {
        std::fprintf(stderr, "poke-sim: event %zu/%zu (pose %d/%d), cycle %u, %llu samples late\n", i + 1, truth.size(), truth[i].dataset + 1,
                     datasets, k_, late());
        last_status = rt::now_ns();
      }
    }
    for (int c = 0; c < 2 * o_.hold && !g_stop; ++c) cycle(truth.back().pokes.empty() ? truth.back() : truth.front());  // the last sample out
  }

  void report(std::size_t events, std::int64_t t0) const {
    std::printf(
        "poke-sim: played %zu events in %u cycles (%.1f s of wall time); while poking: samples late %llu, missed %llu; SYNCs not answered within %.1f s: %llu\n",
        events, k_, (rt::now_ns() - t0) / 1e9, late(), missed(), o_.stall_s, unanswered());
    if (o_.json.empty()) return;
    std::FILE* j = std::fopen(o_.json.c_str(), "w");
    if (!j) throw std::runtime_error("cannot write " + o_.json);
    std::fprintf(j, "{\"events\": %zu, \"cycles\": %u, \"late\": %llu, \"missed\": %llu, \"unanswered\": %llu}\n", events, k_, late(), missed(),
                 unanswered());
    std::fclose(j);
  }

 private:
  static sim::SkinModelOptions skin_options(const Options& o) {
    sim::SkinModelOptions so;
    so.sigma = o.po.sigma;
    return so;
  }
  unsigned long long late() const { return hub_.late_samples() - late0_; }
  unsigned long long missed() const { return hub_.missed_samples() - missed0_; }
  unsigned long long unanswered() const { return stalled_ - stalled0_; }

  void write_physics(const estimation::PokeTruth& t) {
    contacts_.clear();
    for (const auto& p : t.pokes) contacts_.push_back({p.c, p.f.norm()});
    skin_.sample(contacts_, k_ * 1e-3, raw_);
    r_.cycle = k_;
    r_.skin.fill(20000);
    for (std::size_t i = 0; i < raw_.size() && i < r_.skin.size(); ++i) r_.skin[i] = raw_[i];
    r_.strain = ft_.sample(t.wrench);
    writer_.write(o_.skin_addr, r_);
    writer_.write(o_.ft_addr, r_);
  }

  void send_joints(const estimation::PokeTruth& t) {
    std::array<proto::CanFrame, 16> out;
    int no = 0;
    for (std::size_t b = 0; b < o_.motors.size(); ++b) {
      proto::JointPosition p;
      p.cycle = static_cast<std::uint8_t>(k_);
      for (int j = 0; j < 3; ++j) {
        const int idx = static_cast<int>(3 * b) + j;
        if (idx >= m_.nv) continue;
        double q = 0;
        for (std::size_t a = 0; a < joint_q_.size(); ++a)
          if (joint_q_[a] == idx) q = t.q[a];
        p.value[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::lround(q / proto::lsb_of<proto::JointPosition>("value")));
        p.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
      }
      out[static_cast<std::size_t>(no++)] = *proto::encode(p, static_cast<std::uint8_t>(o_.motors[b]));
    }
    bus_.send_batch(out.data(), no);
  }

  // SYNC k, the physics and joints of cycle k (the boards read them on SYNC k + 1), then every
  // board due to answer SYNC k (its samples name their SYNC: rt::SensorHub), or --stall-s.
  void cycle(const estimation::PokeTruth& t) {
    constexpr std::int64_t P = 1'000'000;  // a cycle's stamp
    if (o_.rate_hz > 0) clock_.pace(ls_);
    ++k_;
    hub_.on_sync(k_);
    bus_.send(*proto::encode(proto::Sync{k_}, proto::kHostAddress));
    write_physics(t);
    send_joints(t);
    const std::int64_t stall_at = rt::now_ns() + static_cast<std::int64_t>(o_.stall_s * 1e9);
    bool answered = true;
    proto::CanFrame f;
    while (!g_stop && !hub_.sensors_answered()) {
      const std::int64_t now = rt::now_ns();
      if (now > stall_at) {
        ++stalled_, answered = false;
        break;
      }
      if (bus_.wait(static_cast<int>(std::min<std::int64_t>((stall_at - now) / 1000 + 1, 100'000))))
        while (bus_.receive(f)) hub_.on_frame(0, f, k_ * P);
    }
    while (bus_.receive(f)) hub_.on_frame(0, f, k_ * P);
    stalls_in_a_row_ = answered ? 0 : stalls_in_a_row_ + 1;
    if (stalls_in_a_row_ >= 3) {
      char why[160];
      std::snprintf(why, sizeof why, "SYNC %u: no answer from the %s to %d SYNCs in a row, %.1f s each (has it stopped?)", k_,
                    hub_.ft()[0].sync.due(k_) ? "F/T board" : "skin board", stalls_in_a_row_, o_.stall_s);
      throw std::runtime_error(why);
    }
  }

  const Options& o_;
  const model::Model& m_;
  sim::SkinModel skin_;
  sim::FtModel ft_;
  sim::SensorWriter writer_;
  rt::ControllerConfig hc_;
  rt::SensorHub hub_;
  io::CanBus bus_;
  rt::PeriodicClock clock_;
  rt::LoopStats ls_;
  std::vector<int> joint_q_;
  std::uint32_t k_ = 0;
  std::uint64_t stalled_ = 0, late0_ = 0, missed0_ = 0, stalled0_ = 0;
  int stalls_in_a_row_ = 0;
  simshm::Reading r_;
  std::vector<std::uint16_t> raw_;
  std::vector<std::pair<sim::Vector3, double>> contacts_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = skinwbc::cli::parse_into(
          o, "The skin calibration rig on the bench: pokes the forearm in the 7 poses of Table 2.1 through the posix boards, as the SYNC master.",
          argc, argv))
    return *rc;
  skinwbc::cli::stop_on_signals(g_stop);
  try {
    const model::Model m = model::model_from_urdf_file(o.urdf);
    const sim::SkinArm arm = sim::skin_arm_for(o.urdf, "its F/T sensor and Table 2.1's joints");  // ROBOT.stance.yaml
    if (o.frame.empty()) o.frame = arm.frame;
    o.po.sensor_frame = arm.ft, o.po.joints = arm.poke_joints, o.po.joint_signs = arm.poke_signs;
    const estimation::SkinPatch patch = load_patch(o, m);
    std::vector<estimation::PokeTruth> truth;
    const estimation::PokeDataset direct = estimation::simulate_pokes(m, patch, o.po, &truth);
    if (!o.direct_out.empty()) estimation::write_dataset_file(o.direct_out, direct);
    if (!o.reference.empty()) estimation::write_taxel_file(o.reference, patch.taxels);
    if (!o.mesh_out.empty()) estimation::write_mesh_file(o.mesh_out, patch.mesh);
    PokeRig rig(o, m, patch, direct.joints);
    std::fprintf(stderr, "poke-sim: %zu events (%d poses) on %s; waiting for the skin board %d and the F/T board %d\n", truth.size(),
                 direct.datasets(), o.can.c_str(), o.skin_addr, o.ft_addr);
    const std::int64_t t0 = rt::now_ns();
    if (!rig.warm_up(truth.front())) return 1;  // a pose's events begin with its rest samples
    rig.play(truth, direct.datasets());
    rig.report(truth.size(), t0);
    return g_stop ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-poke-sim: %s\n", e.what());
    return 1;
  }
}
