// Skin board app (thesis §1.4.2): up to 16 triangles of 12 capacitive taxels. Pure logic: readings
// and frames in, frames out. Fixed point only.
//
// Per taxel: baseline = mean of kBaselineSamples readings at start-up (not a single reading); then
// output = clamp((raw - baseline) >> shift, 0, 255), zeroed at or below the noise threshold. The
// baseline tracks slow drift only while the taxel is untouched, so a constant press never fades.
// Optional thermal pad: one taxel per triangle, covered from contact, whose drift is subtracted
// from the others.
#pragma once
#include <array>
#include <cstdint>

#include "skinwbc/fw/fixed.hpp"
#include "skinwbc/fw/mgmt.hpp"

namespace skinwbc::fw {

struct SkinTriangleConfig {
  std::uint8_t shift = 2;
  std::uint8_t threshold = 3;
  std::uint16_t drift_gain = 256;  // Q16 per sample: 256 = 1/256 (time constant 5 s at 50 Hz)
};

struct SkinConfig {
  static constexpr std::uint16_t kVersion = 1;
  std::uint8_t address = 1;
  proto::TxMode mode = proto::TxMode::taxels_or_calibrated;
  std::uint16_t enable_mask = 0x00FF;
  std::uint8_t taxel_period_ms = 20;       // 50 Hz
  std::uint8_t average_period_100us = 20;  // 500 Hz
  std::uint8_t thermal_pad_taxel = 0xFF;   // 0..11, or 0xFF: none
  std::array<SkinTriangleConfig, proto::kTrianglesPerBoard> tri{};

  bool valid() const {
    if (address < proto::kMinBoardAddress || address > proto::kMaxBoardAddress) return false;
    if (mode == proto::TxMode::both || static_cast<std::uint8_t>(mode) > 3) return false;
    if (taxel_period_ms == 0 || average_period_100us == 0) return false;
    if (thermal_pad_taxel != 0xFF && thermal_pad_taxel >= proto::kTaxelsPerTriangle) return false;
    for (const auto& t : tri)
      if (t.shift > 8) return false;
    return true;
  }
};

class SkinApp {
 public:
  static constexpr int kBaselineSamples = 32;  // a power of two
  static constexpr int kBaselineShift = 5;
  static constexpr std::uint16_t kRawMin = 0x0010, kRawMax = 0xFFEF;  // CDC rails
  static constexpr std::size_t kQueue = 40;
  using Readings = std::array<hal::TriangleReading, proto::kTrianglesPerBoard>;
  using Out = FrameQueue<kQueue>;
  using Config = SkinConfig;
  static Config default_config() { return SkinConfig{}; }

  SkinApp(const hal::Identity& id, const SkinConfig& cfg) : cfg_(cfg) {
    common_.type = proto::BoardType::skin;
    common_.id = id;
    common_.address = &cfg_.address;
  }

  const SkinConfig& config() const { return cfg_; }
  BoardCommon& common() { return common_; }
  std::uint8_t address() const { return cfg_.address; }

  // Start-up: feed kBaselineSamples readings of every triangle.
  void add_baseline_sample(const Readings& r) {
    if (baseline_n_ >= kBaselineSamples) return;
    for (std::size_t t = 0; t < proto::kTrianglesPerBoard; ++t)
      for (std::size_t i = 0; i < proto::kTaxelsPerTriangle; ++i) sum_[t][i] += r[t].raw[i];
    if (++baseline_n_ == kBaselineSamples)
      for (std::size_t t = 0; t < proto::kTrianglesPerBoard; ++t)
        for (std::size_t i = 0; i < proto::kTaxelsPerTriangle; ++i) baseline_q16_[t][i] = sum_[t][i] << (16 - kBaselineShift);
  }
  bool baseline_ready() const { return baseline_n_ >= kBaselineSamples; }
  // Current baseline of a taxel, in raw counts (rounded).
  std::uint16_t baseline(std::size_t t, std::size_t i) const { return static_cast<std::uint16_t>((baseline_q16_[t][i] + 0x8000u) >> 16); }

  std::uint32_t period_us() const {
    return cfg_.mode == proto::TxMode::average_or_raw ? cfg_.average_period_100us * 100u : cfg_.taxel_period_ms * 1000u;
  }
  // True when a sample is due at now_us (then read the front-end and call process()); in lock step
  // (`sync_time`) a period whose SYNC was lost is skipped.
  bool sample_due(std::uint32_t now_us, bool sync_time = false) {
    return baseline_ready() && cfg_.mode != proto::TxMode::off && schedule_.due_at(now_us, period_us(), sync_time);
  }

  // Lock step: the next sample answers SYNC `cycle`, and its seq says so.
  void answer_sync(std::uint32_t cycle) { seq_ = static_cast<std::uint8_t>(cycle & 63u); }

  // One sample of every enabled triangle: compensation, then the frames of the current mode; the
  // last triangle's frame says the sample is complete.
  void process(const Readings& r, Out& out) {
    for (std::size_t t = 0; t < proto::kTrianglesPerBoard; ++t) {
      if (!(cfg_.enable_mask & (1u << t))) continue;
      proto::SkinTriangleSample s;
      s.triangle = static_cast<std::uint8_t>(t);
      s.seq = seq_;
      s.last = (cfg_.enable_mask >> (t + 1)) == 0;
      compensate(t, r[t], s);
      if (cfg_.mode == proto::TxMode::average_or_raw) {
        std::uint32_t sum = 0;
        for (auto v : s.taxel) sum += v;
        out.emit(proto::SkinTriangleAverage{s.triangle, s.seq, static_cast<std::uint8_t>(sum / 12u), s.out_of_range != 0, s.errors, s.last},
                 cfg_.address);
      } else {
        const auto p = proto::split(s);
        out.emit(p.lo, cfg_.address);
        out.emit(p.hi, cfg_.address);
      }
    }
    seq_ = static_cast<std::uint8_t>((seq_ + 1) & 63u);
  }

  // A received frame: management commands for this board.
  using Commands = proto::TypeList<proto::Ping, proto::GetSerial, proto::SetAddress, proto::SetTxMode, proto::GetTxMode, proto::SkinSetBoard,
                                   proto::SkinGetBoard, proto::SkinSetTriangle, proto::SkinGetTriangle, proto::SaveConfig>;
  void on_frame(const proto::CanFrame& f, Out& out) {
    dispatch_commands<Commands>(f, common_, out, [&](const auto& d) { command(d, out); });
  }

  void tick(std::uint32_t now_us, std::uint8_t can_errors, Out& out) { heartbeat(common_, now_us, can_errors, out); }

 private:
  void compensate(std::size_t t, const hal::TriangleReading& r, proto::SkinTriangleSample& s) {
    const SkinTriangleConfig& c = cfg_.tri[t];
    if (!r.connected || !r.acked) {
      s.errors = static_cast<std::uint8_t>((r.connected ? 0 : proto::kSkinNotConnected) | (r.acked ? 0 : proto::kSkinNoAck));
      return;
    }
    const std::uint8_t tp = cfg_.thermal_pad_taxel;
    const std::int32_t common = tp < 12 ? static_cast<std::int32_t>(r.raw[tp]) - baseline(t, tp) : 0;
    const std::int32_t touch_limit = static_cast<std::int32_t>(c.threshold + 1) << c.shift;
    for (std::size_t i = 0; i < proto::kTaxelsPerTriangle; ++i) {
      const std::uint16_t raw = r.raw[i];
      const bool oor = raw < kRawMin || raw > kRawMax;
      if (oor) s.out_of_range = static_cast<std::uint16_t>(s.out_of_range | (1u << i));
      if (i == tp) continue;  // the pad itself is not a taxel output
      const std::int32_t delta = static_cast<std::int32_t>(raw) - baseline(t, i) - common;
      const std::uint8_t v = sat_u8(delta >> c.shift);
      s.taxel[i] = v > c.threshold ? v : 0;
      // Drift: track slowly, only while untouched (and never from a saturated reading).
      if (!oor && delta < touch_limit && c.drift_gain) {
        const std::int64_t target = (static_cast<std::int64_t>(raw) - common) << 16;
        const std::int64_t err = target - static_cast<std::int64_t>(baseline_q16_[t][i]);
        const std::int64_t next = static_cast<std::int64_t>(baseline_q16_[t][i]) + ((err * c.drift_gain) >> 16);
        baseline_q16_[t][i] = static_cast<std::uint32_t>(next < 0 ? 0 : next > 0xFFFF0000ll ? 0xFFFF0000ll : next);
      }
    }
  }

  template <class D>
  void command(const D& d, Out& out) {
    using M = decltype(D::msg);
    using namespace proto;
    if (handle_common(d, common_, out)) {
      return;
    } else if constexpr (std::is_same_v<M, SetTxMode> || std::is_same_v<M, GetTxMode>) {
      if constexpr (std::is_same_v<M, SetTxMode>) {
        if (d.msg.mode == TxMode::both) {
          out.emit(ErrorReply{M::info.disc_value, BoardError::bad_argument}, cfg_.address, kHostAddress);
          return;
        }
        cfg_.mode = d.msg.mode;
        schedule_.restart();
        // The period applies to the mode being set.
        if (d.msg.mode == TxMode::average_or_raw) cfg_.average_period_100us = static_cast<std::uint8_t>(clamp_u32(d.msg.period_us / 100u, 1, 255));
        else if (d.msg.mode == TxMode::taxels_or_calibrated)
          cfg_.taxel_period_ms = static_cast<std::uint8_t>(clamp_u32(d.msg.period_us / 1000u, 1, 255));
      }
      out.emit(TxModeReply{{cfg_.mode, static_cast<std::uint16_t>(clamp_u32(period_us(), 100, 65535))}}, cfg_.address, kHostAddress);
    } else if constexpr (std::is_same_v<M, SkinSetBoard>) {
      cfg_.enable_mask = d.msg.enable_mask;
      cfg_.taxel_period_ms = d.msg.taxel_period_ms;
      cfg_.average_period_100us = d.msg.average_period_100us;
      reply_board(out);
    } else if constexpr (std::is_same_v<M, SkinGetBoard>) {
      reply_board(out);
    } else if constexpr (std::is_same_v<M, SkinSetTriangle>) {
      cfg_.tri[d.msg.triangle] = {d.msg.shift, d.msg.threshold, d.msg.drift_gain};
      reply_triangle(d.msg.triangle, out);
    } else if constexpr (std::is_same_v<M, SkinGetTriangle>) {
      reply_triangle(d.msg.triangle, out);
    }
  }
  static std::uint32_t clamp_u32(std::uint32_t v, std::uint32_t lo, std::uint32_t hi) { return v < lo ? lo : v > hi ? hi : v; }
  void reply_board(Out& out) {
    out.emit(proto::SkinBoardReply{{cfg_.enable_mask, cfg_.taxel_period_ms, cfg_.average_period_100us}}, cfg_.address, proto::kHostAddress);
  }
  void reply_triangle(std::uint8_t t, Out& out) {
    const auto& c = cfg_.tri[t];
    out.emit(proto::SkinTriangleReply{{t, c.shift, c.threshold, c.drift_gain}}, cfg_.address, proto::kHostAddress);
  }

  SkinConfig cfg_;
  BoardCommon common_;
  std::array<std::array<std::uint32_t, proto::kTaxelsPerTriangle>, proto::kTrianglesPerBoard> sum_{};
  std::array<std::array<std::uint32_t, proto::kTaxelsPerTriangle>, proto::kTrianglesPerBoard> baseline_q16_{};
  int baseline_n_ = 0;
  Schedule schedule_;
  std::uint8_t seq_ = 0;
};

}  // namespace skinwbc::fw
