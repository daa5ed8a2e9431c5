// skinwbc-poke-sim: §2.3's calibration rig on the bench (scenario calibrate-skin). The arm held in
// the 7 poses of Table 2.1, a tip poking the forearm's skin (or --taxels' patch): the pokes of simulate_pokes (the same
// random draws as direct mode's dataset), each held for --hold-cycles, their physics written to the
// posix boards' sensor channel (raw capacitance counts through sim::SkinModel, raw strain counts of
// the true sensor wrench through sim::FtModel) and the arm's joint positions sent as the motor
// boards'. The lock step's clock: SYNC k, the physics and joints of cycle k (the boards read them on
// SYNC k + 1), then the answer to SYNC k of every board due to answer it (rt::SensorHub: samples
// name their SYNC), at most --stall-s.
#include "skinwbc/cli.hpp"
#include <csignal>
#include <cstdio>

#include "skinwbc/estimation/poke_dataset.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/sensor_hub.hpp"
#include "skinwbc/sim/sensors.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;
}

int main(int argc, char** argv) {
  CLI::App app{"The skin calibration rig on the bench: pokes the forearm in the 7 poses of Table 2.1 through the posix boards, as the SYNC master."};
  std::string can = "vcan0", sensors = simshm::kDefaultName, urdf = std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf";
  std::string direct_out, reference, mesh_out, json, taxels_in, cover_in, frame = "r_forearm";
  std::vector<int> motors = {6, 7, 8, 9, 10, 11, 12, 13};
  int skin_addr = 2, ft_addr = 5, hold = 20;
  double stall_s = 10, warmup_s = 30, ft_noise = 0.3, rate_hz = 250;
  std::vector<double> full_scale = {100, 100, 100, 10, 10, 10};
  estimation::PokeSimulatorOptions po;
  po.pokes_per_minute = 6, po.rest_samples = 10;
  app.add_option("--can", can, "the bus")->capture_default_str();
  app.add_option("--sensors", sensors, "the sensor channel (shared memory) the posix boards read")->capture_default_str();
  app.add_option("--skin-board", skin_addr, "the skin board's address")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--ft-board", ft_addr, "the F/T board's address")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--motors", motors, "the motor boards' addresses, 3 joints each in the model's order")
      ->capture_default_str()
      ->check(CLI::Range(0, 15));
  app.add_option("--urdf", urdf, "robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--seed", po.seed, "the pokes' random draws")->capture_default_str();
  app.add_option("--pokes-per-minute", po.pokes_per_minute, "per pose, times its Table 2.1 duration")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--rest-samples", po.rest_samples, "rest samples per pose, for the tare")->capture_default_str()->check(CLI::Range(1, 10000));
  app.add_option("--hold-cycles", hold, "SYNC cycles each poke (or rest sample) is held: the skin board's period, 20 at 50 Hz")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  app.add_option("--ft-noise", ft_noise, "F/T noise, N (std; the torques' is 1/20 of it in N m, as direct mode's)")
      ->capture_default_str()
      ->check(skinwbc::cli::non_negative);
  app.add_option("--rate-hz", rate_hz,
                 "at most this many cycles a second (0: as fast as the boards answer); a recorder in UML takes about 5 k frames/s")
      ->capture_default_str()
      ->check(skinwbc::cli::non_negative);
  app.add_option("--ft-full-scale", full_scale, "the F/T board's Q15 full scale: Fx Fy Fz (N) Tx Ty Tz (N m); the recorder's --full-scale")
      ->expected(6)
      ->capture_default_str();
  app.add_option("--stall-s", stall_s,
                 "wait for the answer of every board due to answer a SYNC at most this long (a UML stall); 3 such in a row end the run")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 600.0));
  app.add_option("--warmup-s", warmup_s, "wait for the boards' first answers at most this long")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--taxels", taxels_in, "the patch: a taxel file (ours or iCub's) instead of the generated forearm; at most one skin board's taxels")
      ->check(CLI::ExistingFile);
  app.add_option("--cover", cover_in, "the patch's cover: a mesh file (without it, each taxel's tangent plane)")
      ->check(CLI::ExistingFile)
      ->needs("--taxels");
  app.add_option("--frame", frame, "the model frame of --taxels' coordinates")->capture_default_str()->needs("--taxels");
  app.add_option("--direct", direct_out, "also write the same pokes through direct mode's sensor model (a poke dataset)");
  app.add_option("--reference", reference, "also write the true taxel positions (taxel file)");
  app.add_option("--mesh", mesh_out, "also write the patch's surface mesh");
  app.add_option("--json", json, "also write the run's counts (events, cycles, late, missed and unanswered while poking) as JSON");
  skinwbc::cli::require_finite(app);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGINT, [](int) { g_stop = 1; });
  try {
    const model::Model m = model::model_from_urdf_file(urdf);
    for (int a : motors)
      if (a == skin_addr || a == ft_addr) throw std::runtime_error("--motors: address " + std::to_string(a) + " is the skin or the F/T board's");
    if (skin_addr == ft_addr) throw std::runtime_error("--skin-board and --ft-board: the same address");
    if (m.nv > 3 * static_cast<int>(motors.size()))
      throw std::runtime_error("--motors: " + std::to_string(motors.size()) + " boards cannot report " + std::to_string(m.nv) + " joints");
    estimation::SkinPatch patch = estimation::make_forearm_patch();
    if (!taxels_in.empty()) {
      std::vector<std::string> warnings;
      patch = estimation::read_skin_patch(taxels_in, cover_in, frame, &warnings);
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      m.frame_id(frame);                                        // throws for a frame the model lacks
      const std::size_t board = simshm::Reading{}.skin.size();  // one skin board's taxels
      if (patch.taxels.size() > board)
        throw std::runtime_error(taxels_in + ": " + std::to_string(patch.taxels.size()) + " taxels, but the rig pokes one skin board, which reads " +
                                 std::to_string(board));
    }
    std::vector<estimation::PokeTruth> truth;
    const estimation::PokeDataset direct = estimation::simulate_pokes(m, patch, po, &truth);
    if (!direct_out.empty()) estimation::write_dataset_file(direct_out, direct);
    if (!reference.empty()) estimation::write_taxel_file(reference, patch.taxels);
    if (!mesh_out.empty()) estimation::write_mesh_file(mesh_out, patch.mesh);
    std::vector<int> joint_q;
    for (const auto& name : direct.joints)
      for (const auto& j : m.joints)
        if (j.name == name) joint_q.push_back(j.idx_q);
    // The physics: the tip's response as direct mode's (sigma), the F/T noise as its.
    sim::SkinModelOptions so;
    so.sigma = po.sigma;
    sim::SkinModel skin(patch, so);
    sim::FtModelOptions fo;
    for (int i = 0; i < 6; ++i) fo.full_scale[static_cast<std::size_t>(i)] = full_scale[static_cast<std::size_t>(i)];
    fo.noise = ft_noise * std::sqrt(3.0) / fo.full_scale[0] * 32768;  // uniform +-a has std a / sqrt(3)
    fo.torque_noise = ft_noise / 20 * std::sqrt(3.0) / fo.full_scale[3] * 32768;
    sim::FtModel ft(fo);
    sim::SensorWriter writer(sensors);
    // Who answers: the skin and F/T boards (their regular answers end a cycle).
    rt::ControllerConfig hc;
    hc.buses.push_back(
        {can, false, {{static_cast<std::uint8_t>(skin_addr), rt::BoardKind::skin}, {static_cast<std::uint8_t>(ft_addr), rt::BoardKind::ft}}});
    rt::FtSensorConfig fs;
    fs.name = "ft", fs.bus = can, fs.address = static_cast<std::uint8_t>(ft_addr);
    hc.ft_sensors.push_back(fs);
    rt::SkinPatchConfig sp;
    sp.name = "skin", sp.bus = can, sp.addresses = {static_cast<std::uint8_t>(skin_addr)};
    hc.skin.push_back(sp);
    rt::SensorHub hub(hc);
    io::CanBus bus(can);

    constexpr std::int64_t P = 1'000'000;  // a cycle's stamp
    std::uint32_t k = 0;
    std::uint64_t stalled = 0;
    int stalls_in_a_row = 0;
    simshm::Reading r;
    std::vector<std::uint16_t> raw;
    std::vector<std::pair<sim::Vector3, double>> contacts;
    proto::CanFrame f;
    auto write_physics = [&](const estimation::PokeTruth& t) {
      contacts.clear();
      for (const auto& p : t.pokes) contacts.push_back({p.c, p.f.norm()});
      skin.sample(contacts, k * 1e-3, raw);
      r.cycle = k;
      r.skin.fill(20000);
      for (std::size_t i = 0; i < raw.size() && i < r.skin.size(); ++i) r.skin[i] = raw[i];
      r.strain = ft.sample(t.wrench);
      writer.write(skin_addr, r);
      writer.write(ft_addr, r);
    };
    rt::PeriodicClock clock(rate_hz > 0 ? static_cast<std::int64_t>(1e9 / rate_hz) : 1);
    rt::LoopStats ls;
    auto cycle = [&](const estimation::PokeTruth& t) {
      if (rate_hz > 0) clock.pace(ls);
      ++k;
      hub.on_sync(k);
      bus.send(*proto::encode(proto::Sync{k}, proto::kHostAddress));
      write_physics(t);
      std::array<proto::CanFrame, 16> out;
      int no = 0;
      for (std::size_t b = 0; b < motors.size(); ++b) {
        proto::JointPosition p;
        p.cycle = static_cast<std::uint8_t>(k);
        for (int j = 0; j < 3; ++j) {
          const int idx = static_cast<int>(3 * b) + j;
          if (idx >= m.nv) continue;
          double q = 0;
          for (std::size_t a = 0; a < joint_q.size(); ++a)
            if (joint_q[a] == idx) q = t.q[a];
          p.value[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::lround(q / 1e-4));
          p.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
        }
        out[static_cast<std::size_t>(no++)] = *proto::encode(p, static_cast<std::uint8_t>(motors[b]));
      }
      bus.send_batch(out.data(), no);
      // Every board due to answer SYNC k (its samples name their SYNC: rt::SensorHub), or --stall-s.
      const std::int64_t stall_at = rt::now_ns() + static_cast<std::int64_t>(stall_s * 1e9);
      bool answered = true;
      while (!g_stop && !hub.sensors_answered()) {
        const std::int64_t now = rt::now_ns();
        if (now > stall_at) {
          ++stalled, answered = false;
          break;
        }
        if (bus.wait(static_cast<int>(std::min<std::int64_t>((stall_at - now) / 1000 + 1, 100'000))))
          while (bus.receive(f)) hub.on_frame(0, f, k * P);
      }
      while (bus.receive(f)) hub.on_frame(0, f, k * P);
      stalls_in_a_row = answered ? 0 : stalls_in_a_row + 1;
      if (stalls_in_a_row >= 3) {
        char why[160];
        std::snprintf(why, sizeof why, "SYNC %u: no answer from the %s to %d SYNCs in a row, %.1f s each (has it stopped?)", k,
                      hub.ft()[0].sync.due(k) ? "F/T board" : "skin board", stalls_in_a_row, stall_s);
        throw std::runtime_error(why);
      }
    };
    // Physics at rest before the first SYNC (the skin board's baselines), then rest cycles in the
    // first pose until both boards answer regularly.
    const estimation::PokeTruth rest = truth.front();  // a pose's events begin with its rest samples
    write_physics(rest);
    std::fprintf(stderr, "poke-sim: %zu events (%d poses) on %s; waiting for the skin board %d and the F/T board %d\n", truth.size(),
                 direct.datasets(), can.c_str(), skin_addr, ft_addr);
    const std::int64_t t0 = rt::now_ns();
    int settled = 0;
    while (!g_stop && settled < 3 * hold) {
      cycle(rest);
      const bool both = hub.ft()[0].t_ns != rt::kNever && hub.skin()[0].board_t_ns[0] != rt::kNever;
      settled = both ? settled + 1 : 0;
      if (rt::now_ns() - t0 > static_cast<std::int64_t>(warmup_s * 1e9)) {
        std::fprintf(stderr, "skinwbc-poke-sim: no answer within %.0f s from the %s (is it running on %s?)\n", warmup_s,
                     hub.ft()[0].t_ns == rt::kNever ? "F/T board" : "skin board", can.c_str());
        return 1;
      }
    }
    std::fprintf(stderr, "poke-sim: both boards answer (after %u cycles); poking\n", k);
    const std::uint64_t late0 = hub.late_samples(), missed0 = hub.missed_samples(),
                        stalled0 = stalled;  // the warm-up's: before the boards' periods are known
    std::int64_t last_status = rt::now_ns();
    for (std::size_t i = 0; i < truth.size() && !g_stop; ++i) {
      for (int c = 0; c < hold && !g_stop; ++c) cycle(truth[i]);
      if (rt::now_ns() - last_status > 2'000'000'000) {
        std::fprintf(stderr, "poke-sim: event %zu/%zu (pose %d/%d), cycle %u, %llu samples late\n", i + 1, truth.size(), truth[i].dataset + 1,
                     direct.datasets(), k, static_cast<unsigned long long>(hub.late_samples() - late0));
        last_status = rt::now_ns();
      }
    }
    for (int c = 0; c < 2 * hold && !g_stop; ++c) cycle(truth.back().pokes.empty() ? truth.back() : rest);  // the last sample out
    std::printf(
        "poke-sim: played %zu events in %u cycles (%.1f s of wall time); while poking: samples late %llu, missed %llu; SYNCs not answered within %.1f s: %llu\n",
        truth.size(), k, (rt::now_ns() - t0) / 1e9, static_cast<unsigned long long>(hub.late_samples() - late0),
        static_cast<unsigned long long>(hub.missed_samples() - missed0), stall_s, static_cast<unsigned long long>(stalled - stalled0));
    if (!json.empty()) {
      std::FILE* j = std::fopen(json.c_str(), "w");
      if (!j) throw std::runtime_error("cannot write " + json);
      std::fprintf(j, "{\"events\": %zu, \"cycles\": %u, \"late\": %llu, \"missed\": %llu, \"unanswered\": %llu}\n", truth.size(), k,
                   static_cast<unsigned long long>(hub.late_samples() - late0), static_cast<unsigned long long>(hub.missed_samples() - missed0),
                   static_cast<unsigned long long>(stalled - stalled0));
      std::fclose(j);
    }
    return g_stop ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-poke-sim: %s\n", e.what());
    return 1;
  }
}
