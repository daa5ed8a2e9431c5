// The read stage: frames from the boards the configuration names become sensor state in physical
// units, with times and loss counts; frames of other boards or other buses are ignored.
#include <gtest/gtest.h>

#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/sensor_hub.hpp"

using namespace skinwbc;
using namespace skinwbc::rt;

namespace {
ControllerConfig config() {
  return parse_config(R"(robot: {urdf: r.urdf}
buses:
  - interface: can0
    boards: [{address: 2, type: skin}, {address: 5, type: ft}, {address: 8, type: motor}, {address: 9, type: motor}]
  - interface: can1
    boards: [{address: 5, type: skin}]
ft_sensors: [{name: arm, frame: f, bus: can0, address: 5, full_scale: [100, 100, 200, 10, 10, 10]}]
skin:
  - {name: a, frame: f, taxels: t, bus: can0, addresses: [2]}
  - {name: b, frame: f, taxels: t, bus: can1, addresses: [5]}
)",
                      "hub.yaml", ".", false);
}
template <class M>
proto::CanFrame frame(const M& m, std::uint8_t src) {
  return *proto::encode(m, src);
}
}  // namespace

TEST(SensorHub, FtSamplesArePairedScaledAndTimed) {
  SensorHub hub(config());
  proto::FtForce f;
  f.value = {16384, -32768, 8192};
  f.seq = 7;
  proto::FtTorque t;
  t.value = {3277, 0, -3277};
  t.seq = 7;
  hub.on_frame(0, frame(f, 5), 100);
  EXPECT_EQ(hub.ft()[0].t_ns, kNever);  // half a sample
  hub.on_frame(0, frame(t, 5), 110);
  const auto& s = hub.ft()[0];
  EXPECT_EQ(s.t_ns, 110);
  EXPECT_NEAR(s.wrench[0], 50.0, 1e-9);
  EXPECT_NEAR(s.wrench[1], -100.0, 1e-9);
  EXPECT_NEAR(s.wrench[2], 50.0, 1e-9);  // full scale 200 N on z
  EXPECT_NEAR(s.wrench[3], 1.0, 1e-3);
  EXPECT_NEAR(s.wrench[5], -1.0, 1e-3);
  // Sample 8 lost, 9 arrives: counted.
  f.seq = t.seq = 9;
  hub.on_frame(0, frame(f, 5), 200);
  hub.on_frame(0, frame(t, 5), 210);
  EXPECT_EQ(hub.ft()[0].samples, 2u);
  EXPECT_EQ(hub.ft()[0].lost, 1u);
}

TEST(SensorHub, JointStatesComeFromTheMotorBoardsInAddressOrder) {
  SensorHub hub(config());
  ASSERT_EQ(hub.joints(), 6);
  proto::JointPosition p;
  p.cycle = 3;
  p.value = {10000, -5000, 1};
  p.valid_mask = 7;
  proto::JointVelocity v;
  v.cycle = 3;
  v.value = {1500, 0, -2};
  v.valid_mask = 3;  // the third joint is absent
  hub.on_frame(0, frame(p, 9), 1000);
  hub.on_frame(0, frame(v, 9), 1001);
  EXPECT_NEAR(hub.q()[3], 1.0, 1e-12);  // board 9 is the second motor board: joints 3..5
  EXPECT_NEAR(hub.q()[4], -0.5, 1e-12);
  EXPECT_NEAR(hub.v()[3], 1.5, 1e-12);
  EXPECT_EQ(hub.v()[5], 0.0);
  EXPECT_EQ(hub.motors()[1].t_ns, 1000);
  EXPECT_EQ(hub.motors()[0].t_ns, kNever);
  p.cycle = 6;  // cycles 4 and 5 lost
  hub.on_frame(0, frame(p, 9), 4000);
  EXPECT_EQ(hub.motors()[1].lost, 2u);
  EXPECT_EQ(hub.motor_address(0), 8);
}

// The lock step's read ends when every motor board's position, velocity and torque frames of
// this SYNC cycle have come; a set mixing cycles, or one with a frame missing, is not complete.
TEST(SensorHub, LockStepWaitsForEveryMotorsCompleteSetOfTheCycle) {
  SensorHub hub(config());
  ASSERT_EQ(hub.motors().size(), 2u);
  auto send = [&](auto msg, std::uint8_t addr, std::uint8_t cycle) {
    msg.cycle = cycle;
    msg.valid_mask = 7;
    hub.on_frame(0, frame(msg, addr), 10);
  };
  EXPECT_FALSE(hub.motors_complete(0));  // nothing has come
  for (std::uint8_t a : {8, 9}) send(proto::JointPosition{}, a, 7), send(proto::JointVelocity{}, a, 7);
  EXPECT_FALSE(hub.motors_complete(7));  // the torque frames are still to come
  send(proto::JointTorque{}, 8, 7);
  EXPECT_TRUE(hub.motors()[0].complete);
  EXPECT_FALSE(hub.motors_complete(7));  // board 9's torque frame is missing
  send(proto::JointTorque{}, 9, 6);      // a late frame of the cycle before
  EXPECT_FALSE(hub.motors_complete(7));
  send(proto::JointTorque{}, 9, 7);
  EXPECT_TRUE(hub.motors_complete(7));
  EXPECT_FALSE(hub.motors_complete(8));
  send(proto::JointPosition{}, 8, 8);  // cycle 8 begins: board 8's set is mixed until v and t come
  EXPECT_FALSE(hub.motors()[0].complete_cycle == 8);
  EXPECT_FALSE(hub.motors_complete(8));
}

// Lock step: every sample names the SYNC it answers (its seq: the cycle's low bits), so the read
// stage waits for exactly the sensors due to answer the newest SYNC: an F/T board answering every
// SYNC, a skin board every 20th, each from its second sample on; one that misses its turn is not
// waited for until it answers again. A skin board's sample is whole at its last triangle.
TEST(SensorHub, LockStepWaitsForTheSensorsDueToAnswerTheSync) {
  SensorHub hub(config());
  auto ft_sample = [&](std::uint32_t cycle) {
    proto::FtForce f;
    proto::FtTorque t;
    f.seq = t.seq = static_cast<std::uint8_t>(cycle);
    hub.on_frame(0, frame(f, 5), 0);
    hub.on_frame(0, frame(t, 5), 0);
  };
  hub.on_sync(1);
  EXPECT_TRUE(hub.sensors_answered());  // nothing has come: nothing to wait for
  ft_sample(1);
  hub.on_sync(2);
  EXPECT_TRUE(hub.sensors_answered());  // one sample is not yet a period
  ft_sample(2);
  hub.on_sync(3);
  EXPECT_FALSE(hub.sensors_answered());  // answered 1 and 2: its answer to 3 is awaited
  ft_sample(3);
  EXPECT_TRUE(hub.sensors_answered());
  EXPECT_EQ(hub.ft()[0].cycle, 3u);
  hub.on_sync(4);
  EXPECT_FALSE(hub.sensors_answered());
  hub.on_sync(5);
  EXPECT_TRUE(hub.sensors_answered());  // it missed 4: not waited for at 5
  ft_sample(4);                         // its answer to 4 comes now: late, and filed under 4
  EXPECT_EQ(hub.ft()[0].cycle, 4u);
  EXPECT_EQ(hub.ft()[0].sync.late(), 1u);
  EXPECT_FALSE(hub.sensors_answered());  // and 5 is due again
  ft_sample(5);
  EXPECT_TRUE(hub.sensors_answered());
  EXPECT_EQ(hub.late_samples(), 1u);
  // A skin board with two triangles (the second its last), a sample every 20 cycles: 10, 30, 50.
  auto skin_sample = [&](std::uint32_t cycle, int triangles) {
    for (int tr = 0; tr < triangles; ++tr) {
      proto::SkinTaxelsLo lo;
      proto::SkinTaxelsHi hi;
      lo.triangle = hi.triangle = static_cast<std::uint8_t>(tr);
      lo.seq = hi.seq = static_cast<std::uint8_t>(cycle & 63u);
      hi.last = tr == 1;
      hub.on_frame(0, frame(lo, 2), 0);
      hub.on_frame(0, frame(hi, 2), 0);
    }
  };
  auto sync = [&](std::uint32_t k) {  // the F/T answers every SYNC
    hub.on_sync(k);
    ft_sample(k);
  };
  sync(10), skin_sample(10, 2);
  sync(30), skin_sample(30, 2);
  sync(50);
  EXPECT_FALSE(hub.sensors_answered());  // 10, 30: its answer to 50 is awaited
  skin_sample(50, 1);
  EXPECT_FALSE(hub.sensors_answered()) << "its last triangle has not come";
  skin_sample(50, 2);
  EXPECT_TRUE(hub.sensors_answered());
  sync(69);
  EXPECT_TRUE(hub.sensors_answered());
  sync(70);
  EXPECT_FALSE(hub.sensors_answered());
  sync(71);
  EXPECT_TRUE(hub.sensors_answered());  // it missed 70: not waited for
  EXPECT_EQ(hub.skin()[0].board_sync[0].last(), 50u);
  skin_sample(70, 2);  // its answer to 70, late: filed under 70, never 71
  EXPECT_EQ(hub.skin()[0].board_sync[0].last(), 70u);
  EXPECT_EQ(hub.skin()[0].board_sync[0].late(), 1u);
}

TEST(SensorHub, SkinTrianglesLandInTheirPatch) {
  SensorHub hub(config());
  proto::SkinTaxelsLo lo;
  lo.triangle = 3;
  lo.seq = 1;
  lo.taxel = {1, 2, 3, 4, 5, 6, 7};
  proto::SkinTaxelsHi hi;
  hi.triangle = 3;
  hi.seq = 1;
  hi.taxel = {8, 9, 10, 11, 12};
  hub.on_frame(1, frame(lo, 5), 50);  // board 5 on can1 is patch b's skin board (on can0, 5 is the F/T)
  hub.on_frame(1, frame(hi, 5), 51);
  const auto& b = hub.skin()[1];
  EXPECT_EQ(b.board_t_ns[0], 51);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(b.taxels[static_cast<std::size_t>(3 * 12 + k)], k + 1);
  EXPECT_EQ(hub.skin()[0].board_t_ns[0], kNever);
  EXPECT_EQ(hub.ft()[0].t_ns, kNever);
}

TEST(SensorHub, ForeignFramesAreIgnoredAndCounted) {
  SensorHub hub(config());
  proto::FtForce f;
  hub.on_frame(0, frame(f, 3), 1);  // no board 3
  proto::JointPosition p;
  hub.on_frame(0, frame(p, 2), 2);  // board 2 is a skin board
  hub.on_frame(7, frame(p, 8), 3);  // no bus 7
  proto::CanFrame junk{};
  junk.id = 0x6FF;  // reserved class
  hub.on_frame(0, junk, 4);
  EXPECT_EQ(hub.frames(), 4u);
  EXPECT_EQ(hub.ignored(), 4u);
  EXPECT_EQ(hub.motors()[0].t_ns, kNever);
}
