// skinwbc-skin-record's PokeRecorder on a lock-step frame sequence built here: each skin sample
// must pair with the F/T sample of its own SYNC and the joints of the cycle before it; taxels at
// or above the threshold are the event's; a pose change starts a dataset; losses are counted.
#include <gtest/gtest.h>

#include "poke_recorder.hpp"

using namespace skinwbc;

namespace {
struct Bus {
  app::PokeRecorder rec;
  void sync(std::uint32_t k) { rec.on_frame(*proto::encode(proto::Sync{k}, proto::kHostAddress)); }
  void ft(std::uint8_t seq, double fx_fs) {  // fx as a share of the full scale
    proto::FtSample s;
    s.seq = seq;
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
  void skin(std::uint8_t seq, int active_taxel) {
    for (std::uint8_t t = 0; t < 2; ++t) {
      proto::SkinTriangleSample s;
      s.triangle = t, s.seq = seq;
      s.taxel.fill(3);  // below the threshold
      if (active_taxel / 12 == t) s.taxel[static_cast<std::size_t>(active_taxel % 12)] = 100;
      const auto p = proto::split(s);
      rec.on_frame(*proto::encode(p.lo, 2));
      rec.on_frame(*proto::encode(p.hi, 2));
    }
  }
};
app::PokeRecorder recorder() {
  estimation::PokeDataset h;
  h.ntaxels = 24;
  h.joints = {"a", "b"};
  app::PokeRecorderOptions o;
  o.motor_addresses = {6, 7};
  o.joints = {0, 4};
  return app::PokeRecorder(h, o);
}
}  // namespace

TEST(PokeRecorder, PairsEachSkinSampleWithItsSyncsFtSampleAndTheJointsBefore) {
  Bus bus{recorder()};
  for (std::uint32_t k = 1; k <= 70; ++k) {
    bus.sync(k);
    if (k != 50) bus.ft(static_cast<std::uint8_t>(k), k / 1000.0);  // SYNC 50's F/T sample is lost
    if (k == 10) bus.skin(1, -1);                                     // rest
    if (k == 30) bus.skin(2, 17);                                     // a poke: triangle 1, taxel 5
    if (k == 50) bus.skin(3, 0);                                      // no F/T sample of its SYNC
    if (k == 70) bus.skin(5, 1);                                      // seq 4 lost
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
  EXPECT_EQ(s.syncs, 70u);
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
  // SYNC 70: the joints moved at cycle 40: a new dataset.
  EXPECT_NEAR(d.events[2].q[0], 0.3, 1e-9);
  EXPECT_NEAR(d.events[2].wrench[0], 7.0, 0.005);
  EXPECT_EQ(d.events[2].dataset, 1);
  ASSERT_EQ(d.events[2].taxels.size(), 1u);
  EXPECT_EQ(d.events[2].taxels[0].first, 1);
}

// A SYNC lost on the way to the recorder loses the cycles' labels: counted, and the sample that
// follows it has no F/T sample or joints of its own SYNC.
TEST(PokeRecorder, LostSyncsAreCounted) {
  Bus bus{recorder()};
  for (std::uint32_t k : {1u, 2u, 3u, 7u, 8u}) {
    bus.sync(k);
    bus.ft(static_cast<std::uint8_t>(k), 0.01);
    bus.joints(static_cast<std::uint8_t>(k), 0.1, 0.2);
  }
  EXPECT_EQ(bus.rec.stats().syncs_lost, 3u);
}

TEST(PokeRecorder, BadOptionsAreClearErrors) {
  estimation::PokeDataset h;
  h.ntaxels = 24;
  h.joints = {"a"};
  app::PokeRecorderOptions o;
  o.motor_addresses = {6};
  o.joints = {3};  // board 6 reports joints 0-2
  EXPECT_THROW(app::PokeRecorder(h, o), std::invalid_argument);
  o.joints = {0, 1};
  EXPECT_THROW(app::PokeRecorder(h, o), std::invalid_argument);
  o.joints = {0};
  h.ntaxels = 0;
  EXPECT_THROW(app::PokeRecorder(h, o), std::invalid_argument);
}
