// skinwbc-skin-record: records a poke dataset (§2.3) from a CAN bus for skinwbc-calibrate: the
// skin board's samples, the F/T board's and the arm's joints (PokeRecorder). Stops on SIGINT /
// SIGTERM or after --idle-s without a frame, then writes the dataset. The arm's names (its F/T
// sensor, the patch's frame, Table 2.1's joints) come from the robot's stance file (ROBOT.stance.yaml:
// forearm) where the flags do not give them.
#include "skinwbc/cli.hpp"
#include "skinwbc/data_dir.hpp"
#include <csignal>
#include <cstdio>
#include <fstream>

#include "skinwbc/estimation/poke_recorder.hpp"
#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/sim/stance.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;
}

int main(int argc, char** argv) {
  CLI::App app{"Record a poke dataset (skin + F/T + joints) from a CAN bus for skinwbc-calibrate."};
  std::string can = "can0", out, urdf = cli::data_dir("robots") + "/humanoid23.urdf";
  std::vector<int> motors = {6, 7, 8, 9, 10, 11, 12, 13};
  std::vector<std::string> joints;
  int skin = 2, ft = 5, taxels = 84;
  double idle_s = 0;
  std::string json;
  estimation::PokeDataset header;
  estimation::PokeRecorderOptions o;
  std::vector<double> full_scale(o.full_scale.begin(), o.full_scale.end());
  app.add_option("--can", can, "the bus")->capture_default_str();
  app.add_option("-o,--output", out, "the poke dataset to write")->required();
  app.add_option("--skin", skin, "the skin board's address")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--ft", ft, "the F/T board's address")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--motors", motors, "the motor boards' addresses, 3 joints each in the model's order")
      ->capture_default_str()
      ->check(CLI::Range(0, 15));
  app.add_option("--joints", joints, "the joints to record (default: the stance file's forearm.poke_joints)");
  app.add_option("--urdf", urdf, "robot model")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--taxels", taxels, "taxels of the patch (triangle-major, 12 a triangle)")->capture_default_str()->check(CLI::Range(1, 192));
  app.add_option("--threshold", o.threshold, "a taxel is active at or above this")->capture_default_str()->check(CLI::Range(1, 255));
  app.add_option("--full-scale", full_scale, "the F/T board's full scale: Fx Fy Fz (N) Tx Ty Tz (N m)")->expected(6)->capture_default_str();
  app.add_option("--pose-change-deg", o.pose_change_deg, "a new dataset when a joint moves this much")
      ->capture_default_str()
      ->check(skinwbc::cli::positive);
  app.add_option("--sensor-frame", header.sensor_frame, "the F/T sensor's frame in the model (default: forearm.ft)");
  app.add_option("--skin-frame", header.skin_frame, "the skin patch's frame in the model (default: forearm.frame)");
  app.add_option("--json", json, "also write the recording's counts (events, unpaired, lost, late, the sync digests) as JSON");
  app.add_option("--idle-s", idle_s, "stop after this long without a frame, once recording (0: only on a signal)")->check(skinwbc::cli::non_negative);
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  skinwbc::cli::stop_on_signals(g_stop);
  try {
    if (skin == ft) throw std::runtime_error("--skin and --ft: the same address");
    const model::Model m = model::model_from_urdf_file(urdf);
    if (joints.empty() || header.sensor_frame.empty() || header.skin_frame.empty()) {
      const sim::SkinArm a = sim::skin_arm_for(urdf, "or give --joints, --sensor-frame and --skin-frame");  // ROBOT.stance.yaml
      if (joints.empty()) joints.assign(a.poke_joints.begin(), a.poke_joints.end());
      if (header.sensor_frame.empty()) header.sensor_frame = a.ft;
      if (header.skin_frame.empty()) header.skin_frame = a.frame;
    }
    header.robot = m.name, header.ntaxels = taxels, header.joints = joints;
    for (const auto& name : joints) {
      int idx = -1;
      for (const auto& j : m.joints)
        if (j.name == name) idx = j.idx_q;
      if (idx < 0) throw std::runtime_error("the model has no joint '" + name + "'");
      o.joints.push_back(idx);
    }
    for (int a : motors) o.motor_addresses.push_back(static_cast<std::uint8_t>(a));
    o.skin_address = static_cast<std::uint8_t>(skin), o.ft_address = static_cast<std::uint8_t>(ft);
    for (int i = 0; i < 6; ++i) o.full_scale[static_cast<std::size_t>(i)] = full_scale[static_cast<std::size_t>(i)];
    estimation::PokeRecorder rec(header, o);
    rec.set_sync_digest(proto::SyncDigest::window(std::getenv("SKINWBC_SYNC_DIGEST")));
    io::CanBus bus(can);
    std::fprintf(stderr, "skin-record: recording on %s (skin %d, F/T %d, %zu motor boards)\n", can.c_str(), skin, ft, motors.size());
    proto::CanFrame f;
    std::int64_t last_frame = rt::now_ns(), last_status = last_frame;
    std::uint64_t frames = 0;
    while (!g_stop) {
      if (bus.wait(100'000))
        while (bus.receive(f)) rec.on_frame(f), ++frames, last_frame = rt::now_ns();
      const std::int64_t now = rt::now_ns();
      if (now - last_status > 2'000'000'000) {
        const auto& s = rec.stats();
        std::fprintf(stderr, "skin-record: %llu frames, %llu SYNCs, %zu events (%llu rest) in %d datasets\n", static_cast<unsigned long long>(frames),
                     static_cast<unsigned long long>(s.syncs), rec.dataset().events.size(), static_cast<unsigned long long>(s.rest),
                     rec.dataset().datasets());
        last_status = now;
      }
      if (idle_s > 0 && frames > 0 && now - last_frame > static_cast<std::int64_t>(idle_s * 1e9)) break;
    }
    rec.finish();
    const auto& s = rec.stats();
    estimation::write_dataset_file(out, rec.dataset());
    if (s.syncs_lost || s.skin_lost || s.ft_lost)
      std::fprintf(stderr, "skinwbc-skin-record: frames were lost (the host did not keep up, or the bus drops them): check the events' pairing\n");
    std::printf(
        "skin-record: wrote %zu events (%llu rest) in %d datasets to %s; %llu skin samples, %llu without their F/T sample, "
        "%llu skin and %llu F/T samples and %llu SYNCs lost, %llu skin and %llu F/T samples late\n",
        rec.dataset().events.size(), static_cast<unsigned long long>(s.rest), rec.dataset().datasets(), out.c_str(),
        static_cast<unsigned long long>(s.skin_samples), static_cast<unsigned long long>(s.unpaired), static_cast<unsigned long long>(s.skin_lost),
        static_cast<unsigned long long>(s.ft_lost), static_cast<unsigned long long>(s.syncs_lost), static_cast<unsigned long long>(s.skin_late),
        static_cast<unsigned long long>(s.ft_late));
    if (!json.empty()) {
      std::ofstream j(json);
      j << "{\"events\": " << rec.dataset().events.size() << ", \"rest\": " << s.rest << ", \"datasets\": " << rec.dataset().datasets()
        << ", \"skin_samples\": " << s.skin_samples << ", \"unpaired\": " << s.unpaired << ", \"unpaired_after_first\": " << s.unpaired_after_first
        << ", \"skin_lost\": " << s.skin_lost << ", \"ft_lost\": " << s.ft_lost << ", \"syncs\": " << s.syncs << ", \"syncs_lost\": " << s.syncs_lost
        << ", \"skin_late\": " << s.skin_late << ", \"ft_late\": " << s.ft_late << ", \"skin_digest_count\": " << rec.skin_digest().count
        << ", \"skin_digest_sum\": " << rec.skin_digest().sum << ", \"ft_digest_count\": " << rec.ft_digest().count
        << ", \"ft_digest_sum\": " << rec.ft_digest().sum << "}\n";
      if (!j) throw std::runtime_error("cannot write " + json);
    }
    for (const auto* d : {&rec.skin_digest(), &rec.ft_digest()})
      if (d->from != d->to)
        std::printf("skin-record: sync digest %s [%u, %u): %llu samples, sum %llu\n", d == &rec.skin_digest() ? "skin" : "ft", d->from, d->to,
                    static_cast<unsigned long long>(d->count), static_cast<unsigned long long>(d->sum));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-skin-record: %s\n", e.what());
    return 1;
  }
}
