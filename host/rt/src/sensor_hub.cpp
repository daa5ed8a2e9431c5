#include "skinwbc/rt/sensor_hub.hpp"

#include "skinwbc/proto/codec.hpp"

namespace skinwbc::rt {

SensorHub::SensorHub(const ControllerConfig& c) : routes_(c.buses.size() * 16) {
  auto bus_index = [&](const std::string& name) {
    for (std::size_t b = 0; b < c.buses.size(); ++b)
      if (c.buses[b].interface == name) return static_cast<int>(b);
    throw ConfigError(c.path + ": no bus '" + name + "'");
  };
  for (std::size_t i = 0; i < c.ft_sensors.size(); ++i) {
    route(bus_index(c.ft_sensors[i].bus), c.ft_sensors[i].address) = {Route::ft, static_cast<int>(i), 0};
    ft_scale_.push_back(c.ft_sensors[i].full_scale);
  }
  ft_.resize(c.ft_sensors.size());
  ft_asm_.resize(c.ft_sensors.size());
  for (std::size_t p = 0; p < c.skin.size(); ++p) {
    skin_asm_base_.push_back(static_cast<int>(skin_asm_.size()));
    for (std::size_t k = 0; k < c.skin[p].addresses.size(); ++k) {
      route(bus_index(c.skin[p].bus), c.skin[p].addresses[k]) = {Route::skin, static_cast<int>(p), static_cast<int>(k)};
      skin_asm_.emplace_back();
      skin_sample_.emplace_back();
    }
    Skin s;
    s.taxels.assign(c.skin[p].addresses.size() * proto::kTrianglesPerBoard * proto::kTaxelsPerTriangle, 0);
    s.board_t_ns.assign(c.skin[p].addresses.size(), kNever);
    s.board_sync.assign(c.skin[p].addresses.size(), proto::SyncCycle(proto::kSkinSyncBits));
    skin_.push_back(std::move(s));
  }
  // Motor boards: by bus, then address, as the config lists them.
  for (std::size_t b = 0; b < c.buses.size(); ++b)
    for (const auto& bd : c.buses[b].boards)
      if (bd.kind == proto::BoardType::motor) {
        route(static_cast<int>(b), bd.address) = {Route::motor, static_cast<int>(motor_.size()), 0};
        motor_.emplace_back();
        motor_addr_.push_back(bd.address);
        motor_bus_.push_back(static_cast<int>(b));
        motor_last_cycle_.push_back(0);
        motor_set_cycle_.push_back({0, 1, 2});
      }
  const auto n = static_cast<Eigen::Index>(motor_.size() * proto::kJointsPerFrame);
  q_ = v_ = tau_ = Eigen::VectorXd::Zero(n);
}

void SensorHub::on_frame(int bus, const proto::CanFrame& f, std::int64_t t_ns) {
  ++frames_;
  if (bus < 0 || static_cast<std::size_t>(bus) * 16 >= routes_.size()) {
    ++ignored_;
    return;
  }
  const Route& r = route(bus, proto::id_source(f.id));
  bool used = false;
  const auto e = proto::dispatch(f, [&](const auto& d) {
    using M = std::remove_cvref_t<decltype(d.msg)>;
    if constexpr (std::is_same_v<M, proto::FtForce> || std::is_same_v<M, proto::FtTorque>) {
      if (r.kind != Route::ft) return;
      used = true;
      proto::FtSample s;
      auto& a = ft_asm_[static_cast<std::size_t>(r.index)];
      if (!a.push(d.msg, s)) return;
      auto& ft = ft_[static_cast<std::size_t>(r.index)];
      const auto& fs = ft_scale_[static_cast<std::size_t>(r.index)];
      for (int i = 0; i < 6; ++i)
        ft.wrench[i] = s.q15[static_cast<std::size_t>(i)] * proto::lsb_of<proto::FtForce>("value") * fs[static_cast<std::size_t>(i)];
      if (lock_step_) ft.cycle = ft.sync.on_sample(s.seq, newest_);
      ft.t_ns = t_ns;
      ft.samples = a.samples();
      ft.lost = a.lost();
      ft.saturated = s.saturated != 0;
    } else if constexpr (std::is_same_v<M, proto::SkinTaxelsLo> || std::is_same_v<M, proto::SkinTaxelsHi>) {
      if (r.kind != Route::skin) return;
      used = true;
      proto::SkinTriangleSample s;
      const auto flat = static_cast<std::size_t>(skin_asm_base_[static_cast<std::size_t>(r.index)] + r.slot);
      auto& a = skin_asm_[flat];
      if (!a.push(d.msg, s)) return;
      auto& ss = skin_sample_[flat];
      auto& patch = skin_[static_cast<std::size_t>(r.index)];
      if (!ss.open || s.seq != ss.seq) {  // a new sample
        ss.seq = s.seq, ss.open = true;
        if (lock_step_) ss.cycle = patch.board_sync[static_cast<std::size_t>(r.slot)].on_sample(s.seq, newest_);
      }
      if (s.last) ss.open = false;
      const std::size_t base = (static_cast<std::size_t>(r.slot) * proto::kTrianglesPerBoard + s.triangle) * proto::kTaxelsPerTriangle;
      for (std::size_t k = 0; k < proto::kTaxelsPerTriangle; ++k) patch.taxels[base + k] = s.taxel[k];
      patch.board_t_ns[static_cast<std::size_t>(r.slot)] = t_ns;
    } else if constexpr (std::is_same_v<M, proto::JointPosition> || std::is_same_v<M, proto::JointVelocity> ||
                         std::is_same_v<M, proto::JointTorque>) {
      if (r.kind != Route::motor) return;
      used = true;
      const auto i = static_cast<std::size_t>(r.index);
      Eigen::VectorXd& dst = std::is_same_v<M, proto::JointPosition> ? q_ : std::is_same_v<M, proto::JointVelocity> ? v_ : tau_;
      constexpr double lsb = proto::lsb_of<M>("value");
      static_assert(lsb > 0.0);
      for (std::size_t j = 0; j < proto::kJointsPerFrame; ++j)
        if (d.msg.valid_mask & (1u << j)) dst[static_cast<Eigen::Index>(i * proto::kJointsPerFrame + j)] = d.msg.value[j] * lsb;
      auto& mo = motor_[i];
      auto& set = motor_set_cycle_[i];
      set[std::is_same_v<M, proto::JointPosition> ? 0 : std::is_same_v<M, proto::JointVelocity> ? 1 : 2] = d.msg.cycle;
      if (set[0] == set[1] && set[1] == set[2]) mo.complete_cycle = set[0], mo.complete = true;
      if constexpr (std::is_same_v<M, proto::JointPosition>) {
        if (mo.frames > 0) mo.lost += static_cast<std::uint8_t>(d.msg.cycle - motor_last_cycle_[i] - 1u);
        motor_last_cycle_[i] = d.msg.cycle;
        ++mo.frames;
        mo.t_ns = t_ns;
        mo.fault = d.msg.fault;
      }
    }
  });
  if (e != proto::Error::none || !used) ++ignored_;
}

bool SensorHub::motors_complete(std::uint8_t cycle) const {
  for (const auto& mo : motor_)
    if (!mo.complete || mo.complete_cycle != cycle) return false;
  return true;
}

bool SensorHub::sensors_answered() const {
  for (const auto& ft : ft_)
    if (ft.sync.due(newest_)) return false;
  for (std::size_t p = 0; p < skin_.size(); ++p)
    for (std::size_t k = 0; k < skin_[p].board_sync.size(); ++k) {
      const auto& ss = skin_sample_[static_cast<std::size_t>(skin_asm_base_[p]) + k];
      if (skin_[p].board_sync[k].due(newest_) || (ss.open && ss.cycle == newest_)) return false;
    }
  return true;
}

void SensorHub::set_sync_digest(const proto::SyncDigest& window) {
  for (auto& ft : ft_) ft.sync.digest = window;
  for (auto& s : skin_)
    for (auto& b : s.board_sync) b.digest = window;
}

std::uint64_t SensorHub::late_samples() const {
  std::uint64_t n = 0;
  for (const auto& ft : ft_) n += ft.sync.late();
  for (const auto& s : skin_)
    for (const auto& b : s.board_sync) n += b.late();
  return n;
}

std::uint64_t SensorHub::missed_samples() const {
  std::uint64_t n = 0;
  for (const auto& ft : ft_) n += ft.sync.missed();
  for (const auto& s : skin_)
    for (const auto& b : s.board_sync) n += b.missed();
  return n;
}

}  // namespace skinwbc::rt
