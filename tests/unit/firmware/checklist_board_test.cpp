// docs/architecture.md's checklist "A board type", walked with a probe app the project does not
// have: step 2, an app that models fw::BoardApp (one without a front-end sample does not), and
// step 3, the platform's loop running it unchanged: it answers a Ping with its type, answers each
// SYNC with a sample naming the cycle, and saves its configuration when told.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fake_loop_hal.hpp"
#include "skinwbc/fw/board_app.hpp"
#include "skinwbc/fw/loop.hpp"

using namespace skinwbc;
using proto::CanFrame;

namespace {

struct ProbeConfig {
  std::uint8_t address = 9;
  std::uint32_t period_us = 1000;
};

// An F/T-like board with one channel: each sample sends FtForce with the reading in x.
class ProbeApp {
 public:
  using Config = ProbeConfig;
  using Readings = std::int16_t;
  using Out = fw::FrameQueue<8>;
  static Config default_config() { return {}; }
  explicit ProbeApp(const Config& c) : cfg_(c) {
    common_.type = proto::BoardType::ft;
    common_.address = &cfg_.address;
  }
  const Config& config() const { return cfg_; }
  std::uint8_t address() const { return cfg_.address; }
  fw::BoardCommon& common() { return common_; }
  bool sample_due(std::uint32_t now_us, bool sync_time = false) { return schedule_.due_at(now_us, cfg_.period_us, sync_time); }
  void answer_sync(std::uint32_t cycle) { seq_ = static_cast<std::uint8_t>(cycle); }
  void process(const Readings& r, Out& out) {
    proto::FtForce f;
    f.value[0] = r, f.seq = seq_;
    out.emit(f, cfg_.address);
  }
  using Commands = proto::TypeList<proto::Ping, proto::SaveConfig>;
  void on_frame(const CanFrame& f, Out& out) {
    fw::dispatch_commands<Commands>(f, common_, out, [&](const auto& d) { fw::handle_common(d, common_, out); });
  }
  void tick(std::uint32_t now_us, std::uint8_t errors, Out& out) { fw::heartbeat(common_, now_us, errors, out); }

 private:
  Config cfg_;
  fw::BoardCommon common_;
  fw::Schedule schedule_;
  std::uint8_t seq_ = 0;
};

// The same without a front-end sample.
struct NoProcess {
  using Config = ProbeConfig;
  using Readings = int;
  using Out = fw::FrameQueue<8>;
  static Config default_config() { return {}; }
  const Config& config() const;
  std::uint8_t address() const;
  fw::BoardCommon& common();
};

using fwtest::FakeCan, fwtest::FakeClock, fwtest::NoWatchdog;

}  // namespace

TEST(Checklists, ABoardType) {
  static_assert(fw::BoardApp<ProbeApp>);
  static_assert(!fw::BoardApp<NoProcess>);
  ProbeApp app(ProbeApp::default_config());
  FakeCan can;
  can.rx.push_back(*proto::encode(proto::Ping{}, proto::kHostAddress, 9));
  can.rx.push_back(*proto::encode(proto::Sync{1}, proto::kHostAddress));
  can.rx.push_back(*proto::encode(proto::Sync{2}, proto::kHostAddress));
  can.rx.push_back(*proto::encode(proto::SaveConfig{}, proto::kHostAddress, 9));  // written at the next step
  can.rx.push_back(*proto::encode(proto::Sync{3}, proto::kHostAddress));
  FakeClock clock;
  NoWatchdog wd;
  fw::LoopOptions o;
  o.lock_step = true;
  int passes = 0, saved = 0;
  const std::int16_t reading = 1234;
  fw::run_loop(
      app, can, clock, wd, o, [&](ProbeApp& a, ProbeApp::Out& out, std::uint32_t) { a.process(reading, out); },
      [&](const ProbeConfig& c) { return saved += c.address == 9, true; }, [&] { return passes++ > 0; });
  int pings = 0, acks = 0;
  std::vector<std::uint8_t> seqs;
  for (const CanFrame& f : can.tx) {
    if (const auto r = proto::decode<proto::PingReply>(f)) {
      EXPECT_EQ(r->msg.board_type, proto::BoardType::ft);
      EXPECT_EQ(r->src, 9);
      ++pings;
    }
    if (const auto s = proto::decode<proto::FtForce>(f)) {
      EXPECT_EQ(s->msg.value[0], reading);
      seqs.push_back(s->msg.seq);
    }
    if (proto::decode<proto::Ack>(f)) ++acks;
  }
  EXPECT_EQ(pings, 1);
  EXPECT_EQ(seqs, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(saved, 1);
  EXPECT_EQ(acks, 1);
}
