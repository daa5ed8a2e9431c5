// F/T board app (thesis §1.4.1): 6 strain gauges -> tare -> 6x6 Q15 calibration (saturating int32
// accumulation) -> optional first-order IIR -> force and torque frames. Pure logic, fixed point.
#pragma once
#include <array>
#include <cstdint>

#include "skinwbc/fw/fixed.hpp"
#include "skinwbc/fw/mgmt.hpp"

namespace skinwbc::fw {

struct FtConfig {
  static constexpr std::uint16_t kVersion = 1;
  std::uint8_t address = 1;
  proto::TxMode mode = proto::TxMode::taxels_or_calibrated;  // F/T: calibrated
  std::uint16_t period_us = 1000;
  std::int16_t filter_alpha = 0;                        // Q15; 0 = filter off
  std::array<std::array<std::int16_t, 6>, 6> matrix{};  // Q15, rows Fx Fy Fz Tx Ty Tz
  std::array<std::int16_t, 6> tare{};
  std::array<std::uint16_t, 6> full_scale{};  // 0.1 N / 0.1 N·m

  static FtConfig identity_matrix() {
    FtConfig c;
    for (std::size_t i = 0; i < 6; ++i) c.matrix[i][i] = INT16_MAX;
    for (auto& f : c.full_scale) f = 1000;
    return c;
  }
  bool valid() const {
    return address >= proto::kMinBoardAddress && address <= proto::kMaxBoardAddress && static_cast<std::uint8_t>(mode) <= 3 && period_us >= 100 &&
           filter_alpha >= 0;
  }
};

class FtApp {
 public:
  static constexpr std::uint16_t kAdcLow = 0x0040, kAdcHigh = 0xFFBF;  // near the rails
  static constexpr std::size_t kQueue = 16;
  using Out = FrameQueue<kQueue>;
  using Raw = std::uint16_t[6];
  using Readings = Raw;
  using Config = FtConfig;
  static Config default_config() { return FtConfig::identity_matrix(); }

  FtApp(const hal::Identity& id, const FtConfig& cfg) : cfg_(cfg) {
    common_.type = proto::BoardType::ft;
    common_.id = id;
    common_.address = &cfg_.address;
  }
  const FtConfig& config() const { return cfg_; }
  BoardCommon& common() { return common_; }
  std::uint8_t address() const { return cfg_.address; }

  // True when a sample is due at now_us; in lock step (`sync_time`) a period whose SYNC was lost is skipped.
  bool sample_due(std::uint32_t now_us, bool sync_time = false) {
    return cfg_.mode != proto::TxMode::off && schedule_.due_at(now_us, cfg_.period_us, sync_time);
  }

  // Lock step: the next sample answers SYNC `cycle`, and its seq says so.
  void answer_sync(std::uint32_t cycle) { seq_ = static_cast<std::uint8_t>(cycle); }

  // One sample of the 6 channels.
  void process(const Raw& raw, Out& out) {
    last_raw_ok_ = true;
    std::uint8_t sat = 0;
    for (std::size_t j = 0; j < 6; ++j) {
      if (raw[j] < kAdcLow || raw[j] > kAdcHigh) {
        sat = static_cast<std::uint8_t>(sat | (1u << j));  // hold the last good value
        continue;
      }
      x_[j] = sat16(static_cast<std::int32_t>(raw[j]) - 32768 - cfg_.tare[j]);
      raw_[j] = raw[j];
    }
    std::uint8_t axis_sat = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      const std::int16_t y = dot6_q15(cfg_.matrix[i].data(), x_.data());
      if (cfg_.filter_alpha) {
        y_[i] = filter_[i].step(y, cfg_.filter_alpha);
      } else {
        y_[i] = y;
        filter_[i].reset(y);  // switching the filter on starts from the current value
      }
      for (std::size_t j = 0; j < 6; ++j)
        if ((sat & (1u << j)) && cfg_.matrix[i][j]) axis_sat = static_cast<std::uint8_t>(axis_sat | (1u << i));
    }
    using proto::TxMode;
    if (cfg_.mode == TxMode::taxels_or_calibrated || cfg_.mode == TxMode::both) {
      proto::FtSample s;
      for (std::size_t i = 0; i < 6; ++i) s.q15[i] = y_[i];
      s.seq = seq_;
      s.saturated = axis_sat;
      const auto p = proto::split(s);
      out.emit(p.force, cfg_.address);
      out.emit(p.torque, cfg_.address);
    }
    if (cfg_.mode == TxMode::average_or_raw || cfg_.mode == TxMode::both) {
      proto::FtRawLo lo;
      proto::FtRawHi hi;
      for (std::size_t j = 0; j < 3; ++j) lo.value[j] = x_[j], hi.value[j] = x_[3 + j];
      lo.seq = hi.seq = seq_;
      lo.saturated = static_cast<std::uint8_t>(sat & 7u);
      hi.saturated = static_cast<std::uint8_t>((sat >> 3) & 7u);
      out.emit(lo, cfg_.address);
      out.emit(hi, cfg_.address);
    }
    seq_ = static_cast<std::uint8_t>(seq_ + 1);
  }

  const std::array<std::int16_t, 6>& output() const { return y_; }
  const std::array<std::int16_t, 6>& strain() const { return x_; }

  using Commands =
      proto::TypeList<proto::Ping, proto::GetSerial, proto::SetAddress, proto::SetTxMode, proto::GetTxMode, proto::FtSetMatrix, proto::FtGetMatrix,
                      proto::FtSetFullScale, proto::FtGetFullScale, proto::FtSetTare, proto::FtGetTare, proto::FtTareNow, proto::SaveConfig>;
  void on_frame(const proto::CanFrame& f, Out& out) {
    dispatch_commands<Commands>(f, common_, out, [&](const auto& d) { command(d, out); });
  }
  void tick(std::uint32_t now_us, std::uint8_t can_errors, Out& out) { heartbeat(common_, now_us, can_errors, out); }

 private:
  template <class D>
  void command(const D& d, Out& out) {
    using M = decltype(D::msg);
    using namespace proto;
    const std::uint8_t me = cfg_.address;
    if (handle_common(d, common_, out)) {
      return;
    } else if constexpr (std::is_same_v<M, SetTxMode>) {
      cfg_.mode = d.msg.mode;
      schedule_.restart();
      cfg_.period_us = d.msg.period_us;
      out.emit(TxModeReply{{cfg_.mode, cfg_.period_us}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, GetTxMode>) {
      out.emit(TxModeReply{{cfg_.mode, cfg_.period_us}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtSetMatrix>) {
      cfg_.matrix[d.msg.row][d.msg.col] = d.msg.value;
      out.emit(FtMatrixReply{{d.msg.row, d.msg.col, d.msg.value}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtGetMatrix>) {
      out.emit(FtMatrixReply{{d.msg.row, d.msg.col, cfg_.matrix[d.msg.row][d.msg.col]}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtSetFullScale>) {
      cfg_.full_scale[d.msg.axis] = d.msg.full_scale;
      out.emit(FtFullScaleReply{{d.msg.axis, d.msg.full_scale}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtGetFullScale>) {
      out.emit(FtFullScaleReply{{d.msg.axis, cfg_.full_scale[d.msg.axis]}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtSetTare>) {
      cfg_.tare[d.msg.channel] = d.msg.offset;
      out.emit(FtTareReply{{d.msg.channel, d.msg.offset}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtGetTare>) {
      out.emit(FtTareReply{{d.msg.channel, cfg_.tare[d.msg.channel]}}, me, kHostAddress);
    } else if constexpr (std::is_same_v<M, FtTareNow>) {
      if (!last_raw_ok_) {
        out.emit(ErrorReply{M::info.disc_value, BoardError::busy}, me, kHostAddress);
        return;
      }
      for (std::size_t j = 0; j < 6; ++j) cfg_.tare[j] = sat16(static_cast<std::int32_t>(raw_[j]) - 32768);
      out.emit(Ack{M::info.disc_value}, me, kHostAddress);
    }
  }

  FtConfig cfg_;
  BoardCommon common_;
  std::array<std::int16_t, 6> x_{}, y_{};
  std::array<IirQ15, 6> filter_{};
  std::array<std::uint16_t, 6> raw_{};
  bool last_raw_ok_ = false;
  Schedule schedule_;
  std::uint8_t seq_ = 0;
};

}  // namespace skinwbc::fw
