// skinwbc-skin-record's PokeRecorder on a lock-step frame sequence built here: each skin sample
// must pair with the F/T sample of its own SYNC and the joints of the cycle before it; taxels at
// or above the threshold are the event's; a pose change starts a dataset; losses are counted.
#include <gtest/gtest.h>

#include "skinwbc/estimation/poke_recorder.hpp"

using namespace skinwbc;

namespace {
struct Bus {
  estimation::PokeRecorder rec;
  void sync(std::uint32_t k) { rec.on_frame(*proto::encode(proto::Sync{k}, proto::kHostAddress)); }
  void ft(std::uint32_t cycle, double fx_fs) {  // the answer to SYNC `cycle`; fx as a share of the full scale
    proto::FtSample s;
    s.seq = static_cast<std::uint8_t>(cycle);
    s.q15[0] = static_cast<std::int16_t>(std::lround(fx_fs * 32768));
    const auto p = proto::split(s);
    rec.on_frame(*proto::encode(p.force, 5));
    rec.on_frame(*proto::encode(p.torque, 5));
  }
  void joints(std::uint8_t cycle, double q0, double q4) {
    proto::JointPosition a, b;
    a.cycle = b.cycle = cycle;
    a.valid_mask = b.valid_mask = 7;
    a.value[0] = static_cast<std::int16_t>(std::lround(q0 / 1e-4));
    b.value[1] = static_cast<std::int16_t>(std::lround(q4 / 1e-4));  // joint 4: board 7's second
    rec.on_frame(*proto::encode(a, 6));
    rec.on_frame(*proto::encode(b, 7));
  }
  void skin(std::uint32_t cycle, int active_taxel) {  // the answer to SYNC `cycle`
    for (std::uint8_t t = 0; t < 2; ++t) {
      proto::SkinTriangleSample s;
      s.triangle = t, s.seq = static_cast<std::uint8_t>(cycle & 63u), s.last = t == 1;
      s.taxel.fill(3);  // below the threshold
      if (active_taxel / 12 == t) s.taxel[static_cast<std::size_t>(active_taxel % 12)] = 100;
      const auto p = proto::split(s);
      rec.on_frame(*proto::encode(p.lo, 2));
      rec.on_frame(*proto::encode(p.hi, 2));
    }
  }
};
estimation::PokeRecorder recorder() {
  estimation::PokeDataset h;
  h.ntaxels = 24;
  h.joints = {"a", "b"};
  estimation::PokeRecorderOptions o;
  o.motor_addresses = {6, 7};
  o.joints = {0, 4};
  return estimation::PokeRecorder(h, o);
}
}  // namespace

TEST(PokeRecorder, PairsEachSkinSampleWithItsSyncsFtSampleAndTheJointsBefore) {
  Bus bus{recorder()};
  for (std::uint32_t k = 1; k <= 90; ++k) {
    bus.sync(k);
    if (k != 50) bus.ft(k, k / 1000.0);  // SYNC 50's F/T sample is lost
    if (k == 10) bus.skin(k, -1);        // rest
    if (k == 30) bus.skin(k, 17);        // a poke: triangle 1, taxel 5
    if (k == 50) bus.skin(k, 0);         // no F/T sample of its SYNC
    if (k == 90) bus.skin(k, 1);         // the answer to 70 lost
    bus.joints(static_cast<std::uint8_t>(k), k < 40 ? 0.1 : 0.3, k < 40 ? -0.2 : -0.2);
  }
  bus.rec.finish();
  const auto& d = bus.rec.dataset();
  const auto& s = bus.rec.stats();
  ASSERT_EQ(d.events.size(), 3u);
  EXPECT_EQ(s.skin_samples, 4u);
  EXPECT_EQ(s.unpaired, 1u);
  EXPECT_EQ(s.rest, 1u);
  EXPECT_EQ(s.skin_lost, 1u);
  EXPECT_EQ(s.ft_lost, 1u);
  EXPECT_EQ(s.syncs, 90u);
  EXPECT_EQ(s.skin_late + s.ft_late, 0u);
  EXPECT_EQ(s.syncs_lost, 0u);
  // SYNC 10: rest; the F/T sample of SYNC 10, full scale 100 N; the joints of cycle 9.
  EXPECT_TRUE(d.events[0].taxels.empty());
  EXPECT_NEAR(d.events[0].wrench[0], 1.0, 0.005);
  EXPECT_NEAR(d.events[0].q[0], 0.1, 1e-9);
  EXPECT_NEAR(d.events[0].q[1], -0.2, 1e-9);
  EXPECT_EQ(d.events[0].dataset, 0);
  // SYNC 30: taxel 17 at 100, the others (3) below the threshold.
  ASSERT_EQ(d.events[1].taxels.size(), 1u);
  EXPECT_EQ(d.events[1].taxels[0].first, 17);
  EXPECT_EQ(d.events[1].taxels[0].second, 100);
  EXPECT_NEAR(d.events[1].wrench[0], 3.0, 0.005);
  EXPECT_EQ(d.events[1].dataset, 0);
  // SYNC 90: the joints moved at cycle 40: a new dataset.
  EXPECT_NEAR(d.events[2].q[0], 0.3, 1e-9);
  EXPECT_NEAR(d.events[2].wrench[0], 9.0, 0.005);
  EXPECT_EQ(d.events[2].dataset, 1);
  ASSERT_EQ(d.events[2].taxels.size(), 1u);
  EXPECT_EQ(d.events[2].taxels[0].first, 1);
}

// The boards stalled while the SYNCs went on (more than the skin stamp's 64 cycles): their late
// answers are each filed under the SYNC they name, and paired with that SYNC's F/T sample and joints.
TEST(PokeRecorder, LateAnswersPairWithTheirOwnSync) {
  Bus bus{recorder()};
  for (std::uint32_t k = 1; k <= 200; ++k) {
    bus.sync(k);
    bus.joints(static_cast<std::uint8_t>(k), 0.1 + k * 1e-4, -0.2);
    if (k == 190) {  // the F/T board's backlog, then the skin board's: 100 .. 189, 110 .. 170
      for (std::uint32_t c = 100; c < 190; ++c) bus.ft(c, c / 1000.0);
      for (std::uint32_t c = 110; c < 190; c += 20) bus.skin(c, 17);
    }
    if (k < 100 || k >= 190) bus.ft(k, k / 1000.0);
    if (k % 20 == 10 && k < 100) bus.skin(k, 17);
  }
  bus.rec.finish();
  const auto& d = bus.rec.dataset();
  const auto& s = bus.rec.stats();
  ASSERT_EQ(d.events.size(), 9u);
  EXPECT_EQ(s.unpaired, 0u);
  EXPECT_EQ(s.skin_late, 4u);
  EXPECT_EQ(s.ft_late, 90u);
  EXPECT_EQ(s.skin_lost + s.ft_lost, 0u);
  for (std::size_t i = 0; i < d.events.size(); ++i) {
    const double c = 10 + 20.0 * static_cast<double>(i);
    EXPECT_NEAR(d.events[i].wrench[0], c / 10, 0.005) << "the event of SYNC " << c;
    EXPECT_NEAR(d.events[i].q[0], 0.1 + (c - 1) * 1e-4, 1e-4) << "the joints of cycle " << c - 1;
  }
}

// A sample of a SYNC before every motor board had reported has no joints of its own: not an event
// (it would start a dataset at the zero pose).
TEST(PokeRecorder, ASampleBeforeTheJointsCameIsUnpaired) {
  Bus bus{recorder()};
  for (std::uint32_t k = 1; k <= 21; ++k) {
    bus.sync(k);
    bus.ft(k, 0.01);
    if (k == 1 || k == 21) bus.skin(k, 3);
    if (k > 1) bus.joints(static_cast<std::uint8_t>(k), 0.5, 0.2);
  }
  bus.rec.finish();
  EXPECT_EQ(bus.rec.stats().unpaired, 1u);
  ASSERT_EQ(bus.rec.dataset().events.size(), 1u);
  EXPECT_NEAR(bus.rec.dataset().events[0].q[0], 0.5, 1e-9);
}

// A SYNC lost on the way to the recorder loses the cycles' labels: counted, and the sample that
// follows it has no F/T sample or joints of its own SYNC.
TEST(PokeRecorder, LostSyncsAreCounted) {
  Bus bus{recorder()};
  for (std::uint32_t k : {1u, 2u, 3u, 7u, 8u}) {
    bus.sync(k);
    bus.ft(k, 0.01);
    bus.joints(static_cast<std::uint8_t>(k), 0.1, 0.2);
  }
  EXPECT_EQ(bus.rec.stats().syncs_lost, 3u);
}

TEST(PokeRecorder, BadOptionsAreClearErrors) {
  estimation::PokeDataset h;
  h.ntaxels = 24;
  h.joints = {"a"};
  estimation::PokeRecorderOptions o;
  o.motor_addresses = {6};
  o.joints = {3};  // board 6 reports joints 0-2
  EXPECT_THROW(estimation::PokeRecorder(h, o), std::invalid_argument);
  o.joints = {0, 1};
  EXPECT_THROW(estimation::PokeRecorder(h, o), std::invalid_argument);
  o.joints = {0};
  h.ntaxels = 0;
  EXPECT_THROW(estimation::PokeRecorder(h, o), std::invalid_argument);
}
