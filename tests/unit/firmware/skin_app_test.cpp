#include <gtest/gtest.h>

#include <random>

#include "fake_nv.hpp"
#include "skin/skin_app.hpp"
#include "skinwbc/fw/config_store.hpp"

using namespace skinwbc;
using namespace skinwbc::fw;
using proto::CanFrame;

namespace {
constexpr std::uint16_t kBase = 20000;

SkinApp::Readings flat(std::uint16_t v) {
  SkinApp::Readings r{};
  for (auto& t : r) {
    for (auto& x : t.raw) x = v;
    t.connected = t.acked = true;
  }
  return r;
}

struct Decoded {
  std::vector<proto::SkinTriangleSample> samples;
  std::vector<proto::SkinTriangleAverage> averages;
  std::vector<CanFrame> other;
};
Decoded decode_all(SkinApp::Out& out) {
  Decoded d;
  proto::SkinAssembler a;
  CanFrame f;
  while (out.pop(f)) {
    const auto e = proto::dispatch(f, [&](const auto& m) {
      using M = decltype(std::remove_cvref_t<decltype(m)>::msg);
      proto::SkinTriangleSample s;
      if constexpr (std::is_same_v<M, proto::SkinTaxelsLo> || std::is_same_v<M, proto::SkinTaxelsHi>) {
        if (a.push(m.msg, s)) d.samples.push_back(s);
      } else if constexpr (std::is_same_v<M, proto::SkinTriangleAverage>) {
        d.averages.push_back(m.msg);
      } else {
        d.other.push_back(f);
      }
    });
    EXPECT_EQ(e, proto::Error::none);
  }
  return d;
}

// Start-up readings at `base`; with `noisy`, +-20 counts of noise and a bad first reading on taxel 0.
SkinApp started(SkinConfig cfg = {}, bool noisy = false) {
  SkinApp app({1234, 1, 1, 2, 3, 2}, cfg);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> noise(-20, 20);
  for (int k = 0; k < SkinApp::kBaselineSamples; ++k) {
    auto r = flat(kBase);
    if (noisy) {
      for (auto& t : r)
        for (auto& x : t.raw) x = static_cast<std::uint16_t>(kBase + noise(rng));
      if (k == 0)
        for (auto& t : r) t.raw[0] = static_cast<std::uint16_t>(kBase + 2000);
    }
    app.add_baseline_sample(r);
  }
  return app;
}

template <class M>
CanFrame cmd(const M& m, std::uint8_t dst = 1) {
  return *proto::encode(m, proto::kHostAddress, dst);
}
}  // namespace

TEST(SkinApp, BaselineIsTheMeanNotTheFirstReading) {
  SkinApp app = started({}, true);
  ASSERT_TRUE(app.baseline_ready());
  // Taxel 0 saw one reading 2000 counts high: the mean moves by 2000/32 = 62.5, not 2000.
  EXPECT_NEAR(app.baseline(0, 0), kBase + 62, 3);
  EXPECT_NEAR(app.baseline(0, 5), kBase, 3);
}

TEST(SkinApp, OutputShiftThresholdAndClamp) {
  SkinConfig cfg;
  cfg.tri[0] = {2, 5, 0};  // shift 2, threshold 5, no drift
  SkinApp app = started(cfg);
  auto r = flat(kBase);
  r[0].raw[1] = kBase + 4 * 5;        // exactly the threshold -> 0
  r[0].raw[2] = kBase + 4 * 6;        // just above -> 6
  r[0].raw[3] = kBase + 4 * 100 + 3;  // 403 >> 2 = 100
  r[0].raw[4] = kBase + 4000;         // clamps at 255
  r[0].raw[5] = kBase - 500;          // below baseline -> 0
  SkinApp::Out out;
  app.process(r, out);
  const auto d = decode_all(out);
  ASSERT_EQ(d.samples.size(), 8u);  // default: 8 triangles enabled
  const auto& s = d.samples[0];
  EXPECT_EQ(s.taxel[1], 0);
  EXPECT_EQ(s.taxel[2], 6);
  EXPECT_EQ(s.taxel[3], 100);
  EXPECT_EQ(s.taxel[4], 255);
  EXPECT_EQ(s.taxel[5], 0);
}

TEST(SkinApp, ASixtySecondPressDoesNotFade) {
  SkinApp app = started();  // default drift gain 1/256 per sample
  SkinApp::Out out;
  int last = -1;
  for (int k = 0; k < 60 * 50; ++k) {  // 60 s at 50 Hz
    auto r = flat(kBase);
    r[2].raw[7] = kBase + 400;  // a constant press: 400 >> 2 = 100
    app.process(r, out);
    const auto d = decode_all(out);
    last = d.samples[2].taxel[7];
    ASSERT_EQ(last, 100) << "at sample " << k;
  }
  // A plain high-pass with the same gain would have erased it: 100 * (1 - 1/256)^3000 < 0.001.
  EXPECT_EQ(last, 100);
}

TEST(SkinApp, DriftIsTrackedWhileUntouched) {
  for (bool compensate : {true, false}) {
    SkinConfig cfg;
    for (auto& t : cfg.tri) t.drift_gain = compensate ? 256 : 0;
    SkinApp app = started(cfg);
    SkinApp::Out out;
    int last = 0;
    for (int k = 0; k < 3000; ++k) {  // slow drift: 1 count/s (+60 over 60 s)
      app.process(flat(static_cast<std::uint16_t>(kBase + k / 50)), out);
      last = decode_all(out).samples[0].taxel[0];
    }
    if (compensate) {
      EXPECT_EQ(last, 0);
    } else {
      EXPECT_GE(last, 14);  // without tracking, the drift looks like a press: 60 >> 2
    }
  }
}

TEST(SkinApp, ThermalPadRemovesCommonModeDrift) {
  SkinConfig cfg;
  cfg.thermal_pad_taxel = 6;
  for (auto& t : cfg.tri) t.drift_gain = 0;
  SkinApp app = started(cfg);
  SkinApp::Out out;
  auto r = flat(kBase + 300);       // every taxel and the pad warm up by 300 counts
  r[0].raw[3] = kBase + 300 + 200;  // and one taxel is pressed
  app.process(r, out);
  const auto s = decode_all(out).samples[0];
  EXPECT_EQ(s.taxel[0], 0);
  EXPECT_EQ(s.taxel[3], 50);
  EXPECT_EQ(s.taxel[6], 0);  // the pad is not an output
}

TEST(SkinApp, FlagsOutOfRangeAndNotConnected) {
  SkinApp app = started();
  auto r = flat(kBase);
  r[0].raw[11] = 0xFFFF;
  r[1].connected = false;
  r[3].acked = false;
  SkinApp::Out out;
  app.process(r, out);
  const auto d = decode_all(out);
  EXPECT_EQ(d.samples[0].out_of_range, 1u << 11);
  EXPECT_EQ(d.samples[1].errors, proto::kSkinNotConnected);
  EXPECT_EQ(d.samples[3].errors, proto::kSkinNoAck);
  EXPECT_EQ(d.samples[2].errors, 0);
}

TEST(SkinApp, BothModesAndTheirRates) {
  for (auto mode : {proto::TxMode::taxels_or_calibrated, proto::TxMode::average_or_raw}) {
    SkinConfig cfg;
    cfg.mode = mode;
    cfg.enable_mask = 0x0003;
    SkinApp app = started(cfg);
    SkinApp::Out out;
    int samples = 0, averages = 0;
    auto r = flat(kBase);
    r[1].raw[0] = kBase + 4 * 120;                      // triangle 1 average: 120 / 12 = 10
    for (std::uint32_t t = 0; t < 2000000; t += 100) {  // 2 s in 100 us steps
      if (!app.sample_due(t)) continue;
      app.process(r, out);
      const auto d = decode_all(out);
      samples += static_cast<int>(d.samples.size());
      averages += static_cast<int>(d.averages.size());
      if (!d.averages.empty()) {
        EXPECT_EQ(d.averages[1].average, 10);
      }
    }
    if (mode == proto::TxMode::taxels_or_calibrated) {
      EXPECT_EQ(samples, 2 * 100);  // 50 Hz, 2 triangles
      EXPECT_EQ(averages, 0);
    } else {
      EXPECT_EQ(averages, 2 * 1000);  // 500 Hz, 2 triangles
      EXPECT_EQ(samples, 0);
    }
  }
}

TEST(SkinApp, ManagementCommands) {
  SkinApp app = started();
  SkinApp::Out out;
  app.on_frame(cmd(proto::Ping{}, 15), out);
  app.on_frame(cmd(proto::SkinSetTriangle{{4, 3, 9, 100}}), out);
  app.on_frame(cmd(proto::SkinGetTriangle{4}), out);
  app.on_frame(cmd(proto::FtTareNow{}), out);              // not a skin command
  app.on_frame(cmd(proto::Ping{}, 7), out);                // another board's
  app.on_frame(cmd(proto::SetAddress{9, 999}, 15), out);   // wrong serial, broadcast: silent
  app.on_frame(cmd(proto::SetAddress{9, 1234}, 15), out);  // ours
  app.on_frame(cmd(proto::GetSerial{}, 9), out);           // answers at the new address
  std::vector<std::string> names;
  CanFrame f;
  while (out.pop(f)) {
    const auto* info = proto::identify(f);
    ASSERT_NE(info, nullptr);
    names.push_back(info->name);
    if (names.back() == "SkinTriangleReply") {
      const auto d = proto::decode<proto::SkinTriangleReply>(f);
      EXPECT_EQ(d->msg.threshold, 9);
      EXPECT_EQ(d->msg.drift_gain, 100);
    }
    if (names.back() == "ErrorReply") {
      EXPECT_EQ(proto::decode<proto::ErrorReply>(f)->msg.code, proto::BoardError::not_supported);
    }
    if (names.back() == "SerialReply") {
      EXPECT_EQ(proto::id_source(f.id), 9);
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"PingReply", "SkinTriangleReply", "SkinTriangleReply", "ErrorReply", "AddressReply", "SerialReply"}));
  EXPECT_EQ(app.address(), 9);
  EXPECT_EQ(app.config().tri[4].threshold, 9);
}

TEST(SkinApp, ConfigSurvivesNvAndRejectsCorruption) {
  FakeNv nv;
  SkinConfig c;
  c.enable_mask = 0x1234;
  c.tri[3].threshold = 17;
  ASSERT_TRUE(save_config(nv, c));
  SkinConfig back;
  ASSERT_TRUE(load_config(nv, back));
  EXPECT_EQ(back.enable_mask, 0x1234);
  EXPECT_EQ(back.tri[3].threshold, 17);
  nv.mem[12] ^= 0x01;  // one bit
  EXPECT_FALSE(load_config(nv, back));
  FakeNv blank;  // erased flash
  EXPECT_FALSE(load_config(blank, back));
}
