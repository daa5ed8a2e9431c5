#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ft/ft_app.hpp"

using namespace skinwbc;
using namespace skinwbc::fw;
using proto::CanFrame;

namespace {
std::vector<proto::FtSample> samples(FtApp::Out& out, int* raw_frames = nullptr) {
  std::vector<proto::FtSample> v;
  proto::FtAssembler a;
  CanFrame f;
  while (out.pop(f)) {
    proto::dispatch(f, [&](const auto& m) {
      using M = decltype(std::remove_cvref_t<decltype(m)>::msg);
      proto::FtSample s;
      if constexpr (std::is_same_v<M, proto::FtForce> || std::is_same_v<M, proto::FtTorque>) {
        if (a.push(m.msg, s)) v.push_back(s);
      } else if constexpr (std::is_same_v<M, proto::FtRawLo> || std::is_same_v<M, proto::FtRawHi>) {
        if (raw_frames) ++*raw_frames;
      }
    });
  }
  return v;
}
std::int16_t ref_axis(const std::array<std::int16_t, 6>& c, const std::array<std::int16_t, 6>& x) {
  double acc = 0;
  for (int j = 0; j < 6; ++j) acc = std::clamp(acc + double(c[j]) * x[j], -2147483648.0, 2147483647.0);
  return static_cast<std::int16_t>(std::clamp(std::floor(acc / 32768.0), -32768.0, 32767.0));
}
template <class M>
CanFrame cmd(const M& m) {
  return *proto::encode(m, proto::kHostAddress, 1);
}
}  // namespace

TEST(FtApp, CalibrationMatrixAgainstReference) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> coef(-32768, 32767), adc(0x100, 0xFE00);
  FtConfig cfg;
  for (auto& row : cfg.matrix)
    for (auto& c : row) c = static_cast<std::int16_t>(coef(rng));
  FtApp app({}, cfg);
  FtApp::Out out;
  for (int k = 0; k < 2000; ++k) {
    std::uint16_t raw[6];
    std::array<std::int16_t, 6> x;
    for (int j = 0; j < 6; ++j) {
      raw[j] = static_cast<std::uint16_t>(adc(rng));
      x[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(raw[j] - 32768);
    }
    app.process(raw, out);
    const auto s = samples(out);
    ASSERT_EQ(s.size(), 1u);
    for (std::size_t i = 0; i < 6; ++i) ASSERT_EQ(s[0].q15[i], ref_axis(cfg.matrix[i], x)) << "axis " << i;
  }
}

TEST(FtApp, TareZeroesTheCurrentReading) {
  FtApp app({}, FtConfig::identity_matrix());
  FtApp::Out out;
  std::uint16_t raw[6] = {33000, 30000, 40000, 32768, 20000, 50000};
  app.process(raw, out);
  samples(out);
  app.on_frame(cmd(proto::FtTareNow{}), out);
  CanFrame f;
  ASSERT_TRUE(out.pop(f));
  EXPECT_STREQ(proto::identify(f)->name, "Ack");
  app.process(raw, out);
  const auto zeroed = samples(out);
  ASSERT_EQ(zeroed.size(), 1u);
  for (auto v : zeroed[0].q15) EXPECT_EQ(v, 0);
  EXPECT_EQ(app.config().tare[0], 33000 - 32768);
}

TEST(FtApp, SaturationFlagsAndHoldsTheLastGoodValue) {
  FtApp app({}, FtConfig::identity_matrix());
  FtApp::Out out;
  std::uint16_t raw[6] = {34768, 32768, 32768, 32768, 32768, 32768};
  app.process(raw, out);
  const auto before = samples(out)[0];
  raw[0] = 0xFFFF;  // rail
  app.process(raw, out);
  const auto after = samples(out)[0];
  EXPECT_EQ(after.saturated, 1u);          // axis 0 uses channel 0
  EXPECT_EQ(after.q15[0], before.q15[0]);  // held
  EXPECT_EQ(before.saturated, 0u);
}

TEST(FtApp, FilterStepResponse) {
  FtConfig cfg = FtConfig::identity_matrix();
  cfg.filter_alpha = 3277;  // ~0.1: time constant ~9.5 samples
  FtApp app({}, cfg);
  FtApp::Out out;
  std::uint16_t raw[6] = {32768 + 10000, 32768, 32768, 32768, 32768, 32768};
  const double a = 3277.0 / 32768.0, y_inf = 10000.0 * 32767.0 / 32768.0;
  for (int n = 1; n <= 60; ++n) {
    app.process(raw, out);
    const double expect = y_inf * (1 - std::pow(1 - a, n));
    ASSERT_NEAR(samples(out)[0].q15[0], expect, 1.0 * n) << "sample " << n;  // rounding adds at most 1/step
  }
  for (int n = 0; n < 200; ++n) app.process(raw, out), samples(out);
  app.process(raw, out);
  EXPECT_NEAR(samples(out)[0].q15[0], y_inf, 1.0);
}

TEST(FtApp, ModesRatesAndCommands) {
  FtApp app({77, 1, 1, 0, 0, 1}, FtConfig::identity_matrix());
  FtApp::Out out;
  app.on_frame(cmd(proto::SetTxMode{{proto::TxMode::both, 1000}}), out);
  app.on_frame(cmd(proto::FtSetMatrix{{2, 3, -1234}}), out);
  app.on_frame(cmd(proto::FtGetMatrix{2, 3}), out);
  app.on_frame(cmd(proto::FtSetFullScale{{0, 5000}}), out);
  app.on_frame(cmd(proto::FtGetTare{5}), out);
  app.on_frame(cmd(proto::SkinGetBoard{}), out);  // not an F/T command
  std::vector<std::string> names;
  CanFrame f;
  while (out.pop(f)) names.push_back(proto::identify(f)->name);
  EXPECT_EQ(names, (std::vector<std::string>{"TxModeReply", "FtMatrixReply", "FtMatrixReply", "FtFullScaleReply", "FtTareReply", "ErrorReply"}));
  EXPECT_EQ(app.config().matrix[2][3], -1234);
  std::uint16_t raw[6] = {32768, 32768, 32768, 32768, 32768, 32768};
  int n = 0, raw_frames = 0, wrenches = 0;
  for (std::uint32_t t = 0; t < 2000000; t += 50) {  // 2 s
    if (!app.sample_due(t)) continue;
    ++n;
    app.process(raw, out);
    wrenches += static_cast<int>(samples(out, &raw_frames).size());
  }
  EXPECT_EQ(n, 2000);  // 1 kHz
  EXPECT_EQ(wrenches, 2000);
  EXPECT_EQ(raw_frames, 4000);  // "both": raw lo + hi too
}
