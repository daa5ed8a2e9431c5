// The simulator's sensor physics through the boards' own firmware, without the bus: the shared
// memory channel (writer in host/sim, reader in boards/posix), the skin model through the skin
// board's compensation and the host's contact detector, and the F/T model through the F/T board's
// calibration. Oracles: the true contact point and wrench.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "ft/ft_app.hpp"
#include "sensor_shm.hpp"
#include "skin/skin_app.hpp"
#include "skinwbc/estimation/skin_contacts.hpp"
#include "skinwbc/proto/assemble.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/sensors.hpp"
#include "skinwbc/sim/sim_robot.hpp"

using namespace skinwbc;
using sim::Vector6;

namespace {
std::string channel_name() { return "/skinwbc-test-" + std::to_string(getpid()); }
}  // namespace

TEST(SensorChannel, TheBoardsReadWhatTheSimulatorWrote) {
  sim::SensorWriter w(channel_name());
  posix::ShmSensors r(channel_name());
  simshm::Reading in, out;
  EXPECT_FALSE(r.read(5, out));  // never written: the board keeps its resting values
  in.cycle = 7;
  for (std::size_t i = 0; i < in.skin.size(); ++i) in.skin[i] = static_cast<std::uint16_t>(20000 + i);
  in.strain = {1, 2, 3, 4, 5, 6};
  w.write(5, in);
  ASSERT_TRUE(r.read(5, out));
  EXPECT_EQ(out.cycle, 7u);
  EXPECT_EQ(out.skin, in.skin);
  EXPECT_EQ(out.strain, in.strain);
  EXPECT_FALSE(r.read(6, out));
  EXPECT_FALSE(r.read(99, out));
  EXPECT_THROW(w.write(16, in), std::invalid_argument);
}

// Lock step: a board answering SYNC k reads the physics of cycle k - 1, even once the simulator
// has written k (two slots by parity); the latest when k - 1 is not there.
TEST(SensorChannel, ABoardInLockStepReadsTheCycleBeforeItsSync) {
  sim::SensorWriter w(channel_name());
  posix::ShmSensors r(channel_name());
  simshm::Reading in, out;
  EXPECT_FALSE(r.read_for_sync(5, 11, out));
  for (std::uint32_t c : {10u, 11u}) {
    in.cycle = c;
    in.strain.fill(static_cast<std::uint16_t>(c));
    w.write(5, in);
  }
  ASSERT_TRUE(r.read_for_sync(5, 11, out));
  EXPECT_EQ(out.cycle, 10u);
  EXPECT_EQ(out.strain[0], 10u);
  ASSERT_TRUE(r.read_for_sync(5, 12, out));
  EXPECT_EQ(out.cycle, 11u);
  ASSERT_TRUE(r.read_for_sync(5, 40, out));  // the simulator missed SYNCs: the latest
  EXPECT_EQ(out.cycle, 11u);
  ASSERT_TRUE(r.read(5, out));
  EXPECT_EQ(out.cycle, 11u);
  in.cycle = 0xFFFFFFFFu;  // wrap: 0 after 0xFFFFFFFF is the newer
  w.write(5, in);
  in.cycle = 0;
  w.write(5, in);
  ASSERT_TRUE(r.read(5, out));
  EXPECT_EQ(out.cycle, 0u);
  ASSERT_TRUE(r.read_for_sync(5, 0, out));
  EXPECT_EQ(out.cycle, 0xFFFFFFFFu);
}

// The seqlock: a reader racing a writer never sees a torn reading (every value of one reading
// equals its cycle).
TEST(SensorChannel, AReaderNeverSeesATornReading) {
  sim::SensorWriter w(channel_name());
  posix::ShmSensors r(channel_name());
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    simshm::Reading in;
    for (std::uint32_t c = 1; !stop; ++c) {
      in.cycle = c;
      in.skin.fill(static_cast<std::uint16_t>(c));
      in.strain.fill(static_cast<std::uint16_t>(c));
      w.write(2, in);
      std::this_thread::sleep_for(std::chrono::microseconds(5));  // the simulator writes at 1 kHz; here far faster
    }
  });
  int consistent = 0;
  std::uint32_t cycles_seen = 0, last = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);  // a bound on the test, not a measurement
  while (cycles_seen < 300 && std::chrono::steady_clock::now() < until) {
    simshm::Reading out;
    if (!r.read(2, out)) continue;
    const auto v = static_cast<std::uint16_t>(out.cycle);
    bool same = true;
    for (auto x : out.skin) same &= x == v;
    for (auto x : out.strain) same &= x == v;
    ASSERT_TRUE(same) << "torn at cycle " << out.cycle;
    ++consistent;
    if (out.cycle != last) ++cycles_seen, last = out.cycle;
  }
  stop = true;
  writer.join();
  EXPECT_GT(cycles_seen, 100u);  // it read while the writer wrote
}

TEST(SensorChannel, AMissingChannelIsAClearError) {
  try {
    posix::ShmSensors r("/skinwbc-no-such-channel");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("simulator running"), std::string::npos) << e.what();
  }
}

// A channel that exists at its full size but is not initialised yet (the simulator between its
// ftruncate and its header): the board waits, then gives a clear error; it read the header after
// unmapping it once, and crashed (a CI run's skin board).
TEST(SensorChannel, AChannelNotYetInitialisedIsWaitedForThenAClearError) {
  const std::string name = channel_name() + "-blank";
  const int fd = shm_open(name.c_str(), O_CREAT | O_RDWR, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(ftruncate(fd, sizeof(simshm::Layout)), 0);  // all zeros: no magic yet
  close(fd);
  try {
    posix::ShmSensors r(name, 0.3);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a skinwbc sensor channel"), std::string::npos) << e.what();
  }
  shm_unlink(name.c_str());
}

// The channel exists before the simulator's first write (poke-sim builds its pokes in between): a
// skin board that took its baselines then took our resting constants, not the simulator's
// readings, and every taxel read as pressed (a CI run's calibrate-skin: no rest sample, every
// poke dropped). The board now waits for the first reading of its address, or a clear error.
TEST(SensorChannel, TheFirstReadingIsWaitedForThenAClearError) {
  const std::string name = channel_name() + "-unwritten";
  sim::SensorWriter w(name);
  posix::ShmSensors r(name, 1.0);
  try {
    r.wait_for_reading(2, 0.2);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no reading for address 2"), std::string::npos) << e.what();
  }
  std::thread late([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    simshm::Reading x;
    x.skin.fill(12345);
    w.write(2, x);
  });
  EXPECT_NO_THROW(r.wait_for_reading(2, 5.0));
  late.join();
  simshm::Reading out;
  ASSERT_TRUE(r.read(2, out));
  EXPECT_EQ(out.skin[0], 12345);
}

// A 2 N press at a point of the forearm patch: raw counts (offsets, drift, noise) -> the skin
// board's baseline and compensation -> its CAN frames -> the host's assembler -> the contact
// detector. The contact must be found where it was pressed.
TEST(SkinPhysics, TheBoardAndTheDetectorFindThePress) {
  const estimation::SkinPatch patch = estimation::make_forearm_patch("r_forearm");
  sim::SkinModel skin(patch);
  fw::SkinConfig cfg;
  cfg.address = 2;
  cfg.enable_mask = static_cast<std::uint16_t>((1u << patch.modules()) - 1);
  fw::SkinApp app({}, cfg);
  std::vector<std::uint16_t> raw;
  fw::SkinApp::Readings rd{};
  auto fill = [&] {
    for (std::size_t t = 0; t < rd.size(); ++t) {
      rd[t].connected = rd[t].acked = true;
      for (std::size_t i = 0; i < 12; ++i) {
        const std::size_t k = 12 * t + i;
        rd[t].raw[i] = k < raw.size() ? raw[k] : 20000;
      }
    }
  };
  for (int k = 0; k < fw::SkinApp::kBaselineSamples; ++k) {
    skin.sample({}, 0.001 * k, raw);
    fill();
    app.add_baseline_sample(rd);
  }
  const Eigen::Vector3d press = patch.taxels[40].p;  // on the surface, by a taxel of module 3
  skin.sample({{press + Eigen::Vector3d(0.002, 0.001, 0.001), 2.0}}, 0.1, raw);
  fill();
  fw::SkinApp::Out out;
  app.process(rd, out);
  proto::SkinAssembler as;
  std::vector<std::uint8_t> act(patch.taxels.size(), 0);
  proto::CanFrame f;
  int triangles = 0;
  while (out.pop(f)) {
    proto::dispatch(f, [&](const auto& d) {
      using M = std::remove_cvref_t<decltype(d.msg)>;
      if constexpr (std::is_same_v<M, proto::SkinTaxelsLo> || std::is_same_v<M, proto::SkinTaxelsHi>) {
        proto::SkinTriangleSample s;
        if (as.push(d.msg, s)) {
          ++triangles;
          for (std::size_t i = 0; i < 12; ++i) act[12 * s.triangle + i] = s.taxel[i];
        }
      }
    });
  }
  EXPECT_EQ(triangles, patch.modules());
  estimation::SkinContactDetector det(patch, 0, 10);
  estimation::ContactList contacts;
  det.detect(act, contacts);
  ASSERT_EQ(contacts.count, 1);
  EXPECT_LT((contacts.items[0].cop - press).norm(), 0.004);
}

// A wrench through the F/T model and the F/T board's default calibration (identity Q15, full
// scale 100): the host's decoding (q15 / 32768 · full scale) gives it back after the board's tare.
TEST(FtPhysics, TheBoardsCalibrationGivesTheWrenchBack) {
  sim::FtModel ft;
  fw::FtConfig cfg = fw::FtConfig::identity_matrix();
  cfg.address = 5;
  // The board tares the unloaded offsets (its TareFt command does this on the robot).
  const auto rest = ft.sample(Vector6::Zero());
  for (int k = 0; k < 6; ++k)
    cfg.tare[static_cast<std::size_t>(k)] = static_cast<std::int16_t>(static_cast<int>(rest[static_cast<std::size_t>(k)]) - 32768);
  fw::FtApp app({}, cfg);
  const Vector6 w = (Vector6() << 12.5, -3.0, 40.0, 1.5, -0.8, 0.2).finished();
  const auto raw = ft.sample(w);
  std::uint16_t r[6];
  for (int k = 0; k < 6; ++k) r[k] = raw[static_cast<std::size_t>(k)];
  fw::FtApp::Out out;
  app.process(r, out);
  proto::CanFrame f;
  Vector6 got = Vector6::Constant(1e9);
  while (out.pop(f)) {
    proto::dispatch(f, [&](const auto& d) {
      using M = std::remove_cvref_t<decltype(d.msg)>;
      if constexpr (std::is_same_v<M, proto::FtForce>)
        for (int k = 0; k < 3; ++k) got[k] = d.msg.value[static_cast<std::size_t>(k)] / 32768.0 * 100;
      if constexpr (std::is_same_v<M, proto::FtTorque>)
        for (int k = 0; k < 3; ++k) got[3 + k] = d.msg.value[static_cast<std::size_t>(k)] / 32768.0 * 100;
    });
  }
  EXPECT_LT((got - w).cwiseAbs().maxCoeff(), 0.02) << got.transpose();  // ±2 counts of noise at 100/32768 N a count
}

// The bench's simulated robot in a scene, with the skin board 2 and the F/T board 5 on our channel.
sim::SimRobotOptions sim_robot_options(const std::string& scene) {
  sim::SimRobotOptions o;
  o.twin = SKINWBC_ROBOTS_DIR "/humanoid23.xml";
  o.stance = sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");  // its arm with the skin
  o.sensors = channel_name();
  o.skin_boards = {2}, o.ft_board = 5;
  o.scene = scene;
  return o;
}

// The bench's simulated robot: the bar appears at press_at, MuJoCo's contact is on the skin 9-10 cm
// from the hand, and the channel's skin slot shows the press there while the F/T slot changes.
TEST(SimRobot, ThePressReachesTheSensorChannel) {
  const model::Model m = model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");
  model::Data d(m);
  sim::SimRobotOptions o = sim_robot_options("forearm-press");
  o.press_at = 0.05;
  const model::VectorX q0 = sim::table53_posture(m, sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf").arms_forward);
  sim::SimRobot robot(m, q0, o);
  posix::ShmSensors ch(channel_name());
  simshm::Reading before, rest, after;
  ASSERT_TRUE(ch.read(5, before));  // written before the first step
  ASSERT_TRUE(ch.read(2, rest));
  const model::VectorX g = model::gravity_torques(m, d, q0);
  std::vector<int> arm;  // held stiffly against the bar; the rest by gravity compensation
  for (int i = 1; i <= m.nbodies(); ++i)
    if (m.joints[static_cast<std::size_t>(i)].name.rfind("r_shoulder", 0) == 0 || m.joints[static_cast<std::size_t>(i)].name == "r_elbow")
      arm.push_back(m.joints[static_cast<std::size_t>(i)].idx_v);
  for (int k = 0; k < 100; ++k) {
    model::VectorX tau = g;
    for (int i : arm) tau[i] += 40 * (q0[i] - robot.q()[i]) - 0.5 * robot.v()[i];
    robot.step(tau);
  }
  ASSERT_GT(robot.contact_force().norm(), 1.0);
  model::forward_kinematics(m, d, robot.q());
  const model::SE3 X = model::frame_placement(m, d, m.frame_id("r_forearm"));
  const Eigen::Vector3d local = X.R.transpose() * (robot.contact_position() - X.p);
  EXPECT_NEAR(local.z(), -0.10, 0.01) << local.transpose();
  ASSERT_TRUE(ch.read(2, after));
  const estimation::SkinPatch patch = estimation::make_forearm_patch("r_forearm");
  std::size_t hottest = 0;  // the largest rise over the resting reading (each taxel has its offset)
  auto rise = [&](std::size_t i) { return static_cast<int>(after.skin[i]) - static_cast<int>(rest.skin[i]); };
  for (std::size_t i = 1; i < patch.taxels.size(); ++i)
    if (rise(i) > rise(hottest)) hottest = i;
  EXPECT_GT(rise(hottest), 100);  // well above noise and drift (±4, 2 counts/s)
  EXPECT_LT((patch.taxels[hottest].p - local).norm(), 0.01);
  ASSERT_TRUE(ch.read(5, after));
  EXPECT_NE(after.strain, before.strain);
}

// forearm-tripod (Fig. 4.7's irregular object): in forearm-force's pose the head's knob, 4 mm proud
// of the bar, is in the forearm (it bears on it, 2.5 cm towards the elbow from the bar's touch:
// forearm z = -0.075); the bar only touches it, at z = -0.10.
TEST(SimRobot, TheTripodsKnobBearsOnTheForearm) {
  const model::Model m = model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");
  model::Data d(m);
  const model::VectorX q0 = sim::skin_arm_posture(m, sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf").forearm);
  sim::SimRobot robot(m, q0, sim_robot_options("forearm-tripod"));
  robot.step(model::gravity_torques(m, d, q0));
  ASSERT_GT(robot.contact_force().norm(), 1.0);
  model::forward_kinematics(m, d, robot.q());
  const model::SE3 X = model::frame_placement(m, d, m.frame_id("r_forearm"));
  const Eigen::Vector3d local = X.R.transpose() * (robot.contact_position() - X.p);
  EXPECT_NEAR(local.z(), -0.075, 0.003) << local.transpose();
  EXPECT_NEAR(local.x(), 0.032, 0.003) << local.transpose();  // on the skin's side
}

// iCub's real right forearm (right_forearm_V2.txt, 384 slots in r_forearm_dh_frame) on its two
// skin boards, slot s on the (s / 192)th as skinGui's .ini reads them (cardid 13 12): the arm,
// pressing the rope with 5 N out of the skin at the touch taxel, is touched there, and only that
// taxel's board sees it. Oracles: MuJoCo's contact, and the positions file.
TEST(SimRobot, ICubsRealPatchIsTouchedAtItsTaxelsOnItsTwoBoards) {
  const std::string urdf = SKINWBC_ROBOTS_DIR "/icub/iCubGazeboV2_7.urdf";
  const model::Model m = model::model_from_urdf_file(urdf);
  model::Data d(m);
  sim::SimRobotOptions o;
  o.twin = SKINWBC_ROBOTS_DIR "/icub/iCubGazeboV2_7.xml";
  o.stance = sim::stance_for(urdf);
  o.sensors = channel_name();
  o.skin_taxels = SKINWBC_ROBOTS_DIR "/icub/skin/positions/right_forearm_V2.txt";
  o.skin_boards = {13, 12}, o.ft_board = 14;
  o.scene = "forearm-rope";
  const model::VectorX q0 = sim::skin_arm_posture(m, o.stance.forearm);
  const estimation::SkinPatch patch = estimation::read_skin_patch(o.skin_taxels, "", "r_forearm_dh_frame");
  ASSERT_EQ(patch.taxels.size(), 384u);
  const sim::ForearmScene fs = sim::forearm_scene(m, q0, patch, false, "r_hand", sim::ForearmForceOptions::Object::rope);
  ASSERT_GE(fs.touch, 0);
  sim::SimRobot robot(m, q0, o);
  posix::ShmSensors ch(channel_name());
  simshm::Reading rest[2], after[2];
  for (int b = 0; b < 2; ++b) ASSERT_TRUE(ch.read(o.skin_boards[static_cast<std::size_t>(b)], rest[b]));
  const int forearm = m.frame_id("r_forearm_dh_frame");
  for (int k = 0; k < 200; ++k) {  // gravity compensation, and 5 N out of the skin at the touch taxel: tau = g + J^T f
    model::forward_kinematics(m, d, robot.q());
    const model::SE3 X = model::frame_placement(m, d, forearm);
    const model::Vector3 p = X.act(patch.taxels[static_cast<std::size_t>(fs.touch)].p), f = 5 * (X.R * fs.push_local);
    model::Matrix6X J = model::frame_jacobian(m, d, forearm, model::ReferenceFrame::local_world_aligned);
    const model::Vector3 r = p - X.p;
    model::VectorX tau = model::gravity_torques(m, d, robot.q());
    for (int c = 0; c < m.nv; ++c) tau[c] += f.dot(J.col(c).head<3>() + J.col(c).tail<3>().cross(r)) - 2 * robot.v()[c];
    robot.step(tau);
  }
  ASSERT_GT(robot.contact_force().norm(), 2.0);
  model::forward_kinematics(m, d, robot.q());
  const model::SE3 X = model::frame_placement(m, d, forearm);
  const Eigen::Vector3d local = X.R.transpose() * (robot.contact_position() - X.p);
  EXPECT_LT((local - patch.taxels[static_cast<std::size_t>(fs.touch)].p).norm(), 0.01) << local.transpose();
  for (int b = 0; b < 2; ++b) ASSERT_TRUE(ch.read(o.skin_boards[static_cast<std::size_t>(b)], after[b]));
  std::size_t hottest = 0;  // slot, over both boards
  auto rise = [&](std::size_t s) { return static_cast<int>(after[s / 192].skin[s % 192]) - static_cast<int>(rest[s / 192].skin[s % 192]); };
  for (std::size_t s = 1; s < 384; ++s)
    if (rise(s) > rise(hottest)) hottest = s;
  EXPECT_GT(rise(hottest), 100);
  EXPECT_LT((patch.taxels[hottest].p - local).norm(), 0.012) << "slot " << hottest;
  const std::size_t other = 1 - hottest / 192;  // the other board: nothing but noise and drift
  int most = 0;
  for (std::size_t k = 0; k < 192; ++k) most = std::max(most, std::abs(rise(other * 192 + k)));
  EXPECT_LT(most, 20) << "board " << o.skin_boards[other];
  std::printf(
      "iCub's patch: %.2f N at %.1f mm from the touch taxel (slot %d); the hottest slot %zu (board %d) +%d counts, %.1f mm away; board %d at most %d\n",
      robot.contact_force().norm(), 1e3 * (local - patch.taxels[static_cast<std::size_t>(fs.touch)].p).norm(), fs.touch, hottest,
      o.skin_boards[hottest / 192], rise(hottest), 1e3 * (patch.taxels[hottest].p - local).norm(), o.skin_boards[other], most);
}

// A patch with more slots than its boards carry is refused, with what it needs.
TEST(SimRobot, APatchLargerThanItsBoardsIsRefused) {
  const std::string urdf = SKINWBC_ROBOTS_DIR "/icub/iCubGazeboV2_7.urdf";
  const model::Model m = model::model_from_urdf_file(urdf);
  sim::SimRobotOptions o;
  o.twin = SKINWBC_ROBOTS_DIR "/icub/iCubGazeboV2_7.xml";
  o.stance = sim::stance_for(urdf);
  o.sensors = channel_name();
  o.skin_taxels = SKINWBC_ROBOTS_DIR "/icub/skin/positions/right_forearm_V2.txt";
  o.skin_boards = {13};
  o.scene = "forearm-rope";
  try {
    sim::SimRobot robot(m, sim::skin_arm_posture(m, o.stance.forearm), o);
    FAIL() << "384 slots on one board were taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("384 taxel slots need 2 skin boards"), std::string::npos) << e.what();
  }
}
