// The board loop in lock step (fw::run_loop) with a fake CAN port: every sample names the SYNC it
// answers (seq = the cycle's low bits), a skin sample's last triangle says so, SYNCs lost on the
// way skip their periods instead of catching up, and the board hears the host's frames only.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "ft/ft_app.hpp"
#include "skin/skin_app.hpp"
#include "fake_loop_hal.hpp"
#include "skinwbc/fw/loop.hpp"

using namespace skinwbc;
using proto::CanFrame;

namespace {
using fwtest::FakeCan, fwtest::FakeClock, fwtest::NoWatchdog;

// Runs the loop over the queued frames (one pass: the loop stops once they are all read).
template <class App, class Sample>
void run(App& app, FakeCan& can, Sample&& sample) {
  FakeClock clock;
  NoWatchdog wd;
  fw::LoopOptions o;
  o.lock_step = true;
  int passes = 0;
  fw::run_loop(
      app, can, clock, wd, o, sample, [](const auto&) { return true; }, [&] { return passes++ > 0; });
}
CanFrame sync(std::uint32_t k) { return *proto::encode(proto::Sync{k}, proto::kHostAddress); }
}  // namespace

TEST(BoardLoop, LockStepSkinSamplesNameTheirSyncAndMarkTheirLastTriangle) {
  fw::SkinConfig cfg;
  cfg.address = 2, cfg.enable_mask = 0x0085;  // triangles 0, 2 and 7
  fw::SkinApp app({1, 1, 1, 0, 0, 2}, cfg);
  fw::SkinApp::Readings r{};
  for (auto& t : r) {
    for (auto& x : t.raw) x = 20000;
    t.connected = t.acked = true;
  }
  for (int k = 0; k < fw::SkinApp::kBaselineSamples; ++k) app.add_baseline_sample(r);
  FakeCan can;
  ASSERT_TRUE(fw::accept_host_frames(can));
  // SYNCs 1000 .. 1100, but 1055 .. 1065 lost on the way; frames of other boards in between.
  for (std::uint32_t k = 1000; k <= 1100; ++k) {
    if (k < 1055 || k > 1065) can.rx.push_back(sync(k));
    can.rx.push_back(*proto::encode(proto::JointPosition{}, 6));              // a motor board's
    can.rx.push_back(*proto::encode(proto::FtForce{}, 5));                    // another sensor's
    can.rx.push_back(*proto::encode(proto::Ping{}, 3, proto::kHostAddress));  // a board's command: not from the host
  }
  std::vector<std::uint32_t> cycles;
  run(app, can, [&](fw::SkinApp& a, fw::SkinApp::Out& out, std::uint32_t now_us) {
    cycles.push_back(now_us / 1000);
    a.process(r, out);
  });
  // Every 20th SYNC from the first: 1000, 1020, 1040, (1060 lost with its SYNC: skipped) 1080, 1100.
  EXPECT_EQ(cycles, (std::vector<std::uint32_t>{1000, 1020, 1040, 1080, 1100}));
  std::vector<std::pair<std::uint8_t, bool>> seen;  // (seq, last) per triangle
  proto::SkinAssembler as;
  for (const auto& f : can.tx)
    proto::dispatch(f, [&](const auto& d) {
      using M = std::remove_cvref_t<decltype(d.msg)>;
      proto::SkinTriangleSample s;
      if constexpr (std::is_same_v<M, proto::SkinTaxelsLo> || std::is_same_v<M, proto::SkinTaxelsHi>)
        if (as.push(d.msg, s)) seen.push_back({s.seq, s.last});
    });
  ASSERT_EQ(seen.size(), 3 * cycles.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].first, cycles[i / 3] & 63u) << "triangle frame " << i;
    EXPECT_EQ(seen[i].second, i % 3 == 2) << "triangle 7 is the sample's last";
  }
}

TEST(BoardLoop, LockStepFtSamplesNameTheirSync) {
  fw::FtConfig cfg = fw::FtConfig::identity_matrix();
  cfg.address = 5;
  fw::FtApp app({1, 1, 1, 0, 0, 5}, cfg);
  FakeCan can;
  ASSERT_TRUE(fw::accept_host_frames(can));
  for (std::uint32_t k = 250; k <= 270; ++k)
    if (k != 260) can.rx.push_back(sync(k));
  const std::uint16_t raw[6] = {32768, 32768, 32768, 32768, 32768, 32768};
  run(app, can, [&](fw::FtApp& a, fw::FtApp::Out& out, std::uint32_t) { a.process(raw, out); });
  std::vector<std::uint8_t> seqs;
  proto::FtAssembler fa;
  for (const auto& f : can.tx)
    proto::dispatch(f, [&](const auto& d) {
      using M = std::remove_cvref_t<decltype(d.msg)>;
      proto::FtSample s;
      if constexpr (std::is_same_v<M, proto::FtForce> || std::is_same_v<M, proto::FtTorque>)
        if (fa.push(d.msg, s)) seqs.push_back(s.seq);
    });
  std::vector<std::uint8_t> want;
  for (std::uint32_t k = 250; k <= 270; ++k)
    if (k != 260) want.push_back(static_cast<std::uint8_t>(k));
  EXPECT_EQ(seqs, want);
}
