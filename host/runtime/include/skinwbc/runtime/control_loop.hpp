// The controller's cycle without the I/O: check -> estimate -> control -> torque frames, on the
// SensorHub that the read stage filled; task references from outside (already validated) between
// cycles; a Snapshot of it all for the DDS side. All buffers are sized at construction: a cycle
// allocates nothing (tests/unit/runtime/controller_loop_test.cpp counts it).
#pragma once
#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include <cstring>

#include "skinwbc/runtime/controller.hpp"
#include "skinwbc/runtime/estimator.hpp"
#include "skinwbc/runtime/model_binding.hpp"
#include "skinwbc/runtime/snapshot.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/safety.hpp"
#include "skinwbc/rt/sensor_hub.hpp"

namespace skinwbc::runtime {

class ControlLoop {
 public:
  // c bound to m (bind_to_model) when it names URDF sensors or skinGui layouts.
  ControlLoop(const rt::ControllerConfig& c, const model::Model& m)
      : cfg_(require_bound(c)),
        m_(m),
        ctl_(c, m),
        hub_(c),
        limits_{c.safety.torque_limit, c.safety.torque_rate_limit},
        dt_(1.0 / c.rt.rate_hz),
        nj_(m.floating() ? m.nv - 6 : m.nv) {
    if (hub_.joints() < nj_)
      throw rt::ConfigError(c.path + ": " + std::to_string(hub_.motors().size()) + " motor boards drive " + std::to_string(hub_.joints()) +
                            " joints; the model has " + std::to_string(nj_));
    for (std::size_t i = 0; i < c.ft_sensors.size(); ++i) sup_.add_source(static_cast<std::int64_t>(c.safety.stale_ft_ms * 1e6));
    for (std::size_t i = 0; i < hub_.motors().size(); ++i) sup_.add_source(static_cast<std::int64_t>(c.safety.stale_board_ms * 1e6));
    q_ = v_ = tau_ = prev_ = safe_ = model::VectorX::Zero(nj_);
    qf_ = m.neutral(), vf_ = model::VectorX::Zero(m.nv);
    if (nj_ > Snapshot::kJoints || static_cast<int>(c.ft_sensors.size()) > Snapshot::kFt || c.tasks.size() > Snapshot::kTasks)
      throw rt::ConfigError(c.path + ": more joints, F/T sensors or tasks than the controller's snapshot holds");
    int boards = 0;
    for (const auto& p : c.skin) boards += static_cast<int>(p.addresses.size());
    if (boards > Snapshot::kSkinBoards) throw rt::ConfigError(c.path + ": skin: at most 16 boards");
    est_ = std::make_unique<Estimator>(c, m, hub_);
    if (ctl_.floating) {  // one step now: the support set's sufficiency check and the QP's workspace allocate once
      ctl_.latch(qf_);
      ctl_.floating->compute(qf_, vf_, dt_);
    }
    frames_.resize(hub_.motors().size());
    buses_.resize(hub_.motors().size());
  }
  rt::SensorHub& hub() { return hub_; }
  const Controller& controller() const { return ctl_; }
  rt::LoopState state() const { return state_; }
  bool changed() const { return changed_; }          // the state changed this cycle
  bool law_started() const { return law_started_; }  // control.force_law took over this cycle
  bool script_started() const { return changed_ && state_ == rt::LoopState::normal && ctl_.script; }
  // The whole state (floating: the base from the anchor), after the last cycle.
  const model::VectorX& q_model() const { return m_.floating() ? qf_ : q_; }
  const model::VectorX& v_model() const { return m_.floating() ? vf_ : v_; }
  std::uint32_t stale_mask() const { return sup_.stale_mask(); }
  std::uint64_t limited() const { return limited_; }
  std::uint64_t non_finite() const { return non_finite_; }
  // FloatingTsid's QP steps that fell back to the equality law (infeasible, too large); none without it.
  control::FloatingTsid::QpFallbacks qp_fallbacks() const {
    return ctl_.floating ? ctl_.floating->qp_fallbacks() : control::FloatingTsid::QpFallbacks{};
  }
  const model::VectorX& tau() const { return tau_; }
  const Estimator& estimator() const { return *est_; }

  // A validated reference (rt::validate_reference): applied before the next cycle. A frame task's
  // values follow its axes [x y z rx ry rz]; rotational positions are a rotation vector (world).
  // Returns false for a task it does not know (never, once validated).
  bool apply(const rt::TaskReference& r) {
    control::Task* t = nullptr;
    for (auto& o : ctl_.owned)
      if (std::strncmp(o->name().c_str(), r.task, sizeof r.task) == 0) t = o.get();
    if (!t) return false;
    using F = rt::TaskReference::Field;
    if (r.field == F::enable) {
      t->enabled = r.values[0] != 0;
      return true;
    }
    if (r.field == F::gains) {
      t->kp = r.values[0], t->kd = r.values[1];
      return true;
    }
    // The values follow the task's axes (a force task's force is its position field).
    const rt::TaskConfig& tc = *cfg_.task(t->name());  // not in the loop: a reference is rare
    model::Vector6 v = model::Vector6::Zero();
    for (int a = 0, k = 0; a < 6 && k < r.count; ++a)
      if (tc.axes[static_cast<std::size_t>(a)]) v[a] = r.values[k++];
    const auto field = r.field == F::velocity       ? control::ReferenceField::velocity
                       : r.field == F::acceleration ? control::ReferenceField::acceleration
                                                    : control::ReferenceField::position;
    t->set_reference(field, v, tc.axes);
    return true;
  }

  // The last cycle's state, for the DDS side (no allocation).
  void fill(Snapshot& s) const {
    s.state = state_, s.stale_mask = sup_.stale_mask(), s.seq = seq_, s.limited = limited_, s.non_finite = non_finite_;
    s.qp_fallbacks = qp_fallbacks();
    s.joints = nj_;
    for (int i = 0; i < nj_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.q[k] = q_[i], s.v[k] = v_[i], s.tau_command[k] = tau_[i];
      s.tau_measured[k] = i < hub_.tau().size() ? hub_.tau()[i] : 0.0;
    }
    s.ft_count = static_cast<int>(hub_.ft().size());
    for (std::size_t i = 0; i < hub_.ft().size(); ++i) {
      const auto& f = hub_.ft()[i];
      for (int j = 0; j < 6; ++j) s.ft[i].wrench[static_cast<std::size_t>(j)] = f.wrench[j];
      s.ft[i].samples = f.samples, s.ft[i].lost = f.lost, s.ft[i].saturated = f.saturated, s.ft[i].t_ns = f.t_ns;
      s.ft[i].sync_cycle = f.sync.started() ? f.cycle : 0;
    }
    s.skin_count = 0;
    for (std::size_t p = 0; p < cfg_.skin.size(); ++p) {
      const auto& sc = cfg_.skin[p];
      const auto& hs = hub_.skin()[p];
      for (std::size_t b = 0; b < sc.addresses.size(); ++b) {
        auto& o = s.skin[static_cast<std::size_t>(s.skin_count++)];
        o.bus = static_cast<std::uint8_t>(bus_index(sc.bus)), o.address = sc.addresses[b], o.t_ns = hs.board_t_ns[b];
        o.sync_cycle = hs.board_sync[b].started() ? hs.board_sync[b].last() : 0;
        std::memcpy(o.taxels.data(), hs.taxels.data() + b * Snapshot::kTaxelsPerBoard, Snapshot::kTaxelsPerBoard);
      }
    }
    const auto cs = est_->contacts();
    s.contact_count = static_cast<int>(std::min<std::size_t>(cs.size(), Snapshot::kContacts));
    for (int k = 0; k < s.contact_count; ++k) {
      const auto& e = cs[static_cast<std::size_t>(k)];
      auto& o = s.contacts[static_cast<std::size_t>(k)];
      o.frame = e.skin.frame, o.pressure = e.skin.pressure, o.type = static_cast<std::uint8_t>(e.type), o.has_wrench = e.has_wrench;
      for (int j = 0; j < 3; ++j) o.cop[static_cast<std::size_t>(j)] = e.skin.cop[j], o.normal[static_cast<std::size_t>(j)] = e.skin.normal[j];
      for (int j = 0; j < 6; ++j) o.wrench[static_cast<std::size_t>(j)] = e.wrench[j];
      o.ntaxels = std::min(e.skin.ntaxels, Snapshot::kContactTaxels);
      for (int j = 0; j < o.ntaxels; ++j) o.taxels[static_cast<std::size_t>(j)] = e.skin.taxels[static_cast<std::size_t>(j)];
    }
    s.task_count = static_cast<int>(ctl_.owned.size());
    for (std::size_t i = 0; i < ctl_.owned.size(); ++i) {
      const auto& t = *ctl_.owned[i];
      s.tasks[i].enabled = t.enabled;
      s.tasks[i].error = t.enabled && t.error.size() > 0 ? t.error.norm() : 0.0;
    }
  }
  // Torque frames of the last cycle, and the bus of each.
  const std::vector<proto::CanFrame>& frames() const { return frames_; }
  int bus_of(std::size_t i) const { return buses_[i]; }

  // One cycle at now_ns, after the read stage.
  void step(std::int64_t now_ns) {
    for (std::size_t i = 0; i < hub_.ft().size(); ++i) sup_.seen(static_cast<int>(i), hub_.ft()[i].t_ns);
    for (std::size_t i = 0; i < hub_.motors().size(); ++i) sup_.seen(static_cast<int>(hub_.ft().size() + i), hub_.motors()[i].t_ns);
    const rt::LoopState s = sup_.update(now_ns);
    q_ = hub_.q().head(nj_);
    v_ = hub_.v().head(nj_);
    if (ctl_.base) ctl_.base->estimate(q_, v_, qf_, vf_);
    const model::VectorX &q = q_model(), &v = v_model();
    est_->step(hub_, q, v, s == rt::LoopState::normal);  // normal: every source is fresh
    changed_ = s != state_;
    if (changed_ && s == rt::LoopState::normal) ctl_.latch(q), been_normal_ = true;
    state_ = s;
    if (cfg_.safety.safe_mode != rt::SafeMode::zero_torque) {  // stand's too, before its first latch
      safe_ = model::gravity_torques(m_, ctl_.d, q).tail(nj_);
      safe_.noalias() -= cfg_.safety.damping * v_;
    } else {
      safe_.setZero();
    }
    if (changed_) law_on_ = false;
    law_started_ = false;
    if (state_ == rt::LoopState::normal && ctl_.law && (law_on_ || est_->tared(static_cast<std::size_t>(ctl_.law_ft)))) {
      if (!law_on_) ctl_.law->start(ctl_.d, q_), law_on_ = law_started_ = true;
      for (const auto& c : est_->contacts())
        if (c.skin.frame == ctl_.law_skin_frame) {
          ctl_.law->set_skin_contact(c.skin.cop);
          break;
        }
      tau_ = ctl_.law->update(ctl_.d, q_, v_, est_->external_force_world(static_cast<std::size_t>(ctl_.law_ft)), dt_);
    } else if (state_ == rt::LoopState::normal) {
      if (ctl_.script) ctl_.script->update();
      if (ctl_.floating) tau_ = ctl_.floating->compute(qf_, vf_, dt_);
      else tau_ = ctl_.solver->solve(m_, ctl_.d, control::RobotState{q_, v_}, ctl_.tasks);
    } else if (cfg_.safety.safe_mode == rt::SafeMode::stand && ctl_.floating && been_normal_) {
      if (changed_ && ctl_.script) ctl_.script->hold();  // the references stop where they are
      if (changed_) ctl_.floating->cancel_releases();    // a sole being released is still down
      tau_ = ctl_.floating->compute(qf_, vf_, dt_);
    } else {
      tau_ = safe_;
    }
    const rt::LimitReport lr = rt::limit_torques(tau_, prev_, safe_, dt_, limits_);
    limited_ += static_cast<std::uint64_t>(lr.clamped + lr.rate_limited);
    non_finite_ += lr.non_finite;
    prev_ = tau_;
    ++seq_;
    for (int i = 0; i < static_cast<int>(hub_.motors().size()); ++i) {
      proto::TorqueCommand c;
      c.seq = seq_;
      for (int j = 0; j < 3; ++j) {
        const int k = 3 * i + j;
        if (k < nj_)
          c.torque[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::clamp(std::lround(tau_[k] / kTorqueLsb), -32767L, 32767L));
      }
      frames_[static_cast<std::size_t>(i)] = *proto::encode(c, proto::kHostAddress, hub_.motor_address(i));
      buses_[static_cast<std::size_t>(i)] = hub_.motor_bus(i);
    }
  }

 private:
  static constexpr double kTorqueLsb = proto::lsb_of<proto::TorqueCommand>("torque");  // N·m per count
  static_assert(kTorqueLsb > 0.0);
  static const rt::ControllerConfig& require_bound(const rt::ControllerConfig& c) {
    if (!bound(c)) throw rt::ConfigError(c.path + ": an F/T sensor or a skin patch is not bound to the model yet (runtime::bind_to_model)");
    return c;
  }
  const rt::ControllerConfig& cfg_;
  const model::Model& m_;
  Controller ctl_;
  rt::SensorHub hub_;
  rt::StaleSupervisor sup_;
  rt::TorqueLimits limits_;
  double dt_;
  int nj_;  // joints (the model's nv less a floating base's 6)
  model::VectorX q_, v_, tau_, prev_, safe_, qf_, vf_;
  rt::LoopState state_ = rt::LoopState::safe;
  bool been_normal_ = false;  // stand: the floating controller has references only once latched
  bool changed_ = false, law_on_ = false, law_started_ = false;
  std::uint8_t seq_ = 0;
  std::uint64_t limited_ = 0, non_finite_ = 0;
  std::vector<proto::CanFrame> frames_;
  std::vector<int> buses_;
  std::unique_ptr<Estimator> est_;

  int bus_index(const std::string& name) const {
    for (std::size_t i = 0; i < cfg_.buses.size(); ++i)
      if (cfg_.buses[i].interface == name) return static_cast<int>(i);
    return 0;
  }
};

}  // namespace skinwbc::runtime
