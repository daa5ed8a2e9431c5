// A poke dataset (§2.3) recorded from the bus, for skinwbc-calibrate: one event per skin sample,
// with the F/T board's sample of the same SYNC, the recorded joints as the motor boards reported
// them in the cycle before that SYNC (the physics the boards sampled), and the taxels at or above
// the threshold. Samples with no taxel active are rest samples (the calibration's tare). A new
// dataset (arm pose) begins when a recorded joint moves by more than pose_change_deg from where the
// dataset began. Lock step: the SYNC frames number the cycles, and each sample names the SYNC it
// answers (proto::SyncCycle), however late it comes. Frames of other boards are ignored.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "skinwbc/estimation/poke_dataset.hpp"
#include "skinwbc/proto/assemble.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/proto/sync_cycle.hpp"

namespace skinwbc::estimation {

struct PokeRecorderOptions {
  std::uint8_t skin_address = 2, ft_address = 5;
  std::vector<std::uint8_t> motor_addresses;                          // board i reports joints 3i .. 3i + 2 of the model's order
  std::vector<int> joints;                                            // the recorded joints' indices in that order (PokeDataset::joints)
  std::array<double, 6> full_scale = {100, 100, 100, 100, 100, 100};  // the F/T board's Q15 full scale, N and N m
  int threshold = 10;
  double pose_change_deg = 1.0;
};

class PokeRecorder {
 public:
  struct Stats {
    std::uint64_t syncs = 0, syncs_lost = 0, skin_samples = 0, rest = 0, unpaired = 0, skin_lost = 0, ft_lost = 0;
    std::uint64_t skin_late = 0, ft_late = 0;  // samples that came after the next SYNC (still paired by the SYNC they name)
    std::uint64_t unpaired_after_first = 0;    // unpaired once an event was recorded: past the boards' start
  };

  // `header`: the dataset's robot, frames, taxel count and joint names (its events are recorded).
  PokeRecorder(estimation::PokeDataset header, PokeRecorderOptions o) : d_(std::move(header)), o_(std::move(o)) {
    if (o_.joints.size() != d_.joints.size()) throw std::invalid_argument("PokeRecorder: one joint index per recorded joint");
    for (int j : o_.joints)
      if (j < 0 || j >= static_cast<int>(3 * o_.motor_addresses.size())) throw std::invalid_argument("PokeRecorder: a joint no motor board reports");
    if (o_.motor_addresses.empty() || o_.motor_addresses.size() > 16) throw std::invalid_argument("PokeRecorder: 1 .. 16 motor boards");
    if (d_.ntaxels <= 0 || d_.ntaxels > static_cast<int>(proto::kTrianglesPerBoard * proto::kTaxelsPerTriangle))
      throw std::invalid_argument("PokeRecorder: the taxel count must be 1 .. 192 (one skin board)");
    q_.assign(3 * o_.motor_addresses.size(), 0.0);
    for (auto& h : q_before_) h.q.assign(o_.joints.size(), 0.0);
  }

  void on_frame(const proto::CanFrame& f) {
    const std::uint8_t src = proto::id_source(f.id);
    proto::dispatch(f, [&](const auto& d) {
      using M = std::remove_cvref_t<decltype(d.msg)>;
      if constexpr (std::is_same_v<M, proto::Sync>) {
        if (synced_ && d.msg.cycle != cycle_ + 1u) st_.syncs_lost += d.msg.cycle - cycle_ - 1u;  // the cycles' labels are lost with them
        cycle_ = d.msg.cycle, synced_ = true;
        ++st_.syncs;
        auto& h = q_before_[cycle_ % kHistory];                                              // the joints as of the cycle before this SYNC
        h.cycle = cycle_, h.valid = motors_seen_ == (1u << o_.motor_addresses.size()) - 1u;  // every board has reported
        for (std::size_t k = 0; k < o_.joints.size(); ++k) h.q[k] = q_[static_cast<std::size_t>(o_.joints[k])];
      } else if constexpr (std::is_same_v<M, proto::JointPosition>) {
        for (std::size_t b = 0; b < o_.motor_addresses.size(); ++b)
          if (src == o_.motor_addresses[b]) {
            motors_seen_ |= 1u << b;
            for (std::size_t j = 0; j < proto::kJointsPerFrame; ++j)
              if (d.msg.valid_mask & (1u << j)) q_[3 * b + j] = d.msg.value[j] * proto::lsb_of<proto::JointPosition>("value");
          }
      } else if constexpr (std::is_same_v<M, proto::FtForce> || std::is_same_v<M, proto::FtTorque>) {
        if (src != o_.ft_address) return;
        proto::FtSample s;
        if (!ft_asm_.push(d.msg, s) || !synced_) return;
        const std::uint32_t c = ft_sync_.on_sample(s.seq, cycle_);
        auto& h = ft_[c % kHistory];
        h.cycle = c, h.valid = true;
        for (int i = 0; i < 6; ++i)
          h.w[i] = s.q15[static_cast<std::size_t>(i)] * proto::lsb_of<proto::FtForce>("value") * o_.full_scale[static_cast<std::size_t>(i)];
        st_.ft_lost = ft_sync_.missed(), st_.ft_late = ft_sync_.late();
      } else if constexpr (std::is_same_v<M, proto::SkinTaxelsLo> || std::is_same_v<M, proto::SkinTaxelsHi>) {
        if (src != o_.skin_address) return;
        proto::SkinTriangleSample s;
        if (!skin_asm_.push(d.msg, s) || !synced_) return;
        if (pending_ && s.seq != pending_seq_) flush();  // flushed once the next begins: its F/T sample has come by then
        if (!pending_) {
          pending_ = true, pending_seq_ = s.seq, pending_cycle_ = skin_sync_.on_sample(s.seq, cycle_);
          st_.skin_lost = skin_sync_.missed(), st_.skin_late = skin_sync_.late();
          taxels_.fill(0);
        }
        for (std::size_t i = 0; i < proto::kTaxelsPerTriangle; ++i) taxels_[s.triangle * proto::kTaxelsPerTriangle + i] = s.taxel[i];
      }
    });
  }

  // The last sample (call once the bus is quiet).
  void finish() {
    if (pending_) flush();
  }
  const estimation::PokeDataset& dataset() const { return d_; }
  // The HIL tests' oracle: the cycles the skin and F/T samples are filed under, in this window.
  void set_sync_digest(const proto::SyncDigest& window) { skin_sync_.digest = ft_sync_.digest = window; }
  const proto::SyncDigest& skin_digest() const { return skin_sync_.digest; }
  const proto::SyncDigest& ft_digest() const { return ft_sync_.digest; }
  const Stats& stats() const { return st_; }

 private:
  static constexpr std::uint32_t kHistory = 4096;  // cycles: a sample this late still finds its SYNC's F/T sample and joints
  void flush() {
    pending_ = false;
    ++st_.skin_samples;
    const auto& ft = ft_[pending_cycle_ % kHistory];
    const auto& qb = q_before_[pending_cycle_ % kHistory];
    if (!ft.valid || ft.cycle != pending_cycle_ || !qb.valid || qb.cycle != pending_cycle_) {
      ++st_.unpaired;  // no F/T sample or joints of that SYNC: not an event
      if (!d_.events.empty()) ++st_.unpaired_after_first;
      return;
    }
    estimation::PokeEvent e;
    e.q = qb.q;
    e.wrench = ft.w;
    for (int i = 0; i < d_.ntaxels; ++i)
      if (taxels_[static_cast<std::size_t>(i)] >= o_.threshold)
        e.taxels.emplace_back(static_cast<std::uint16_t>(i), taxels_[static_cast<std::size_t>(i)]);
    if (e.taxels.empty()) ++st_.rest;
    bool moved = d_.events.empty();
    for (std::size_t k = 0; k < e.q.size() && !moved; ++k) moved = std::abs(e.q[k] - pose_q_[k]) > o_.pose_change_deg * M_PI / 180;
    if (moved) {
      if (!d_.events.empty()) ++dataset_;
      pose_q_ = e.q;
    }
    e.dataset = dataset_;
    d_.events.push_back(std::move(e));
  }

  struct FtAt {
    std::uint32_t cycle = 0;
    bool valid = false;
    estimation::Vector6 w = estimation::Vector6::Zero();
  };
  struct JointsAt {
    std::uint32_t cycle = 0;
    bool valid = false;
    std::vector<double> q;
  };
  estimation::PokeDataset d_;
  PokeRecorderOptions o_;
  Stats st_;
  proto::FtAssembler ft_asm_;
  proto::SkinAssembler skin_asm_;
  proto::SyncCycle ft_sync_{proto::kFtSyncBits}, skin_sync_{proto::kSkinSyncBits};
  std::array<FtAt, kHistory> ft_{};
  std::array<JointsAt, kHistory> q_before_{};
  std::vector<double> q_, pose_q_;
  std::array<std::uint8_t, proto::kTrianglesPerBoard * proto::kTaxelsPerTriangle> taxels_{};
  std::uint32_t cycle_ = 0, pending_cycle_ = 0;
  std::uint8_t pending_seq_ = 0;
  std::uint32_t motors_seen_ = 0;  // bit b: motor board b has reported
  bool synced_ = false, pending_ = false;
  int dataset_ = 0;
};

}  // namespace skinwbc::estimation
