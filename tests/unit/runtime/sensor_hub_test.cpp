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

// The lock step also waits for the sensors that answer every SYNC (an F/T board at 1 kHz) and
// for a skin board's sample when its spacing says one is due; one that misses its turn, or runs
// at another rate, is not waited for. Stamps are the cycles' times (period 1000 here).
TEST(SensorHub, LockStepWaitsForTheRegularSensorsOfTheCycle) {
  SensorHub hub(config());
  constexpr std::int64_t P = 1000;
  auto ft_sample = [&](std::uint8_t seq, std::int64_t stamp) {
    proto::FtForce f;
    proto::FtTorque t;
    f.seq = t.seq = seq;
    hub.on_frame(0, frame(f, 5), stamp);
    hub.on_frame(0, frame(t, 5), stamp);
  };
  EXPECT_TRUE(hub.sensors_answered(1 * P, P));  // nothing has come: nothing to wait for
  ft_sample(1, 1 * P);
  EXPECT_TRUE(hub.sensors_answered(2 * P, P));  // one sample is not yet a rate
  ft_sample(2, 2 * P);
  EXPECT_FALSE(hub.sensors_answered(3 * P, P));  // answered cycles 1 and 2: its answer to 3 is awaited
  ft_sample(3, 3 * P);
  EXPECT_TRUE(hub.sensors_answered(3 * P, P));
  EXPECT_FALSE(hub.sensors_answered(4 * P, P));
  EXPECT_TRUE(hub.sensors_answered(5 * P, P));  // it missed cycle 4: not waited for at 5
  ft_sample(4, 6 * P);
  EXPECT_TRUE(hub.sensors_answered(7 * P, P));  // answered 6 only
  // A skin board with two triangles, a sample every 20 cycles (stamped 10, 30, 50).
  auto skin_sample = [&](std::uint8_t seq, std::int64_t stamp, int triangles) {
    for (int tr = 0; tr < triangles; ++tr) {
      proto::SkinTaxelsLo lo;
      proto::SkinTaxelsHi hi;
      lo.triangle = hi.triangle = static_cast<std::uint8_t>(tr);
      lo.seq = hi.seq = seq;
      hub.on_frame(0, frame(lo, 2), stamp);
      hub.on_frame(0, frame(hi, 2), stamp);
    }
  };
  skin_sample(1, 10 * P, 2);
  skin_sample(2, 30 * P, 2);  // whole once as many triangles came as of sample 1
  EXPECT_TRUE(hub.sensors_answered(50 * P, P));  // one whole sample: no spacing yet
  skin_sample(3, 50 * P, 2);  // spacing 20: the next is due at 70
  EXPECT_TRUE(hub.sensors_answered(69 * P, P));
  EXPECT_FALSE(hub.sensors_answered(70 * P, P));
  skin_sample(4, 70 * P, 1);
  EXPECT_FALSE(hub.sensors_answered(70 * P, P)) << "one of its two triangles is not the sample";
  proto::SkinTaxelsLo lo;
  proto::SkinTaxelsHi hi;
  lo.triangle = hi.triangle = 1;
  lo.seq = hi.seq = 4;
  hub.on_frame(0, frame(lo, 2), 70 * P);
  hub.on_frame(0, frame(hi, 2), 70 * P);
  EXPECT_TRUE(hub.sensors_answered(70 * P, P));
  EXPECT_FALSE(hub.sensors_answered(90 * P, P));
  EXPECT_TRUE(hub.sensors_answered(91 * P, P));  // it missed 90: not waited for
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
