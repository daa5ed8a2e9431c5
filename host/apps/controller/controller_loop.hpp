// The controller's cycle without the I/O: check -> control -> torque frames, on the SensorHub
// that the read stage filled. All buffers are sized at construction: a cycle allocates nothing
// (tests/unit/runtime/controller_loop_test.cpp counts it).
#pragma once
#include <cstdio>
#include <memory>
#include <vector>

#include "skinwbc/control/experiments.hpp"
#include "skinwbc/control/solvers.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/proto/codec.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/safety.hpp"
#include "skinwbc/rt/sensor_hub.hpp"

namespace skinwbc::app {

struct Controller {
  const rt::ControllerConfig& cfg;
  const model::Model& m;
  model::Data d{m};
  std::vector<std::unique_ptr<control::Task>> owned;
  control::TaskSet tasks;
  control::PostureTask posture{m};
  std::unique_ptr<control::TaskSolver> solver;

  Controller(const rt::ControllerConfig& c, const model::Model& model) : cfg(c), m(model) {
    for (const auto& t : c.tasks) {
      if (t.kind == rt::TaskKind::force_rigid || t.kind == rt::TaskKind::force_soft)
        throw rt::ConfigError(c.path + ": task '" + t.name + "': force tasks are not in the controller yet");
      if (t.kind == rt::TaskKind::frame) {
        auto ft = std::make_unique<control::FrameTask>(t.name, m, m.frame_id(t.frame), t.axes);
        ft->kp = t.kp, ft->kd = t.kd;
        owned.push_back(std::move(ft));
      } else {
        auto ct = std::make_unique<control::ComTask>(t.name, m, std::array<bool, 3>{t.axes[0], t.axes[1], t.axes[2]});
        ct->kp = t.kp, ct->kd = t.kd;
        owned.push_back(std::move(ct));
      }
      tasks.add(*owned.back(), t.priority);
    }
    posture.kp = c.posture_kp, posture.kd = c.posture_kd;
    tasks.set_posture(posture);
    if (c.solver == rt::SolverKind::tsid) solver = std::make_unique<control::Tsid>();
    else if (c.solver == rt::SolverKind::uf) solver = std::make_unique<control::UnifiedFramework>();
    else solver = std::make_unique<control::Wbcf>();
  }
  // References where the robot is now (on entering normal control).
  void latch(const model::VectorX& q) {
    model::forward_kinematics(m, d, q);
    for (auto& t : owned) {
      if (auto* f = dynamic_cast<control::FrameTask*>(t.get())) {
        const model::SE3 X = model::frame_placement(m, d, f->frame());
        f->set_reference(X.p);
        f->R_r = X.R;
      } else if (auto* c = dynamic_cast<control::ComTask*>(t.get())) {
        c->p_r = model::center_of_mass(m, d);
      }
    }
    posture.q_r = q;
  }
};

class ControlLoop {
 public:
  ControlLoop(const rt::ControllerConfig& c, const model::Model& m)
      : cfg_(c), m_(m), ctl_(c, m), hub_(c), limits_{c.safety.torque_limit, c.safety.torque_rate_limit}, dt_(1.0 / c.rt.rate_hz) {
    if (hub_.joints() < m.nv)
      throw rt::ConfigError(c.path + ": " + std::to_string(hub_.motors().size()) + " motor boards drive " + std::to_string(hub_.joints()) +
                            " joints; the model has " + std::to_string(m.nv));
    for (std::size_t i = 0; i < c.ft_sensors.size(); ++i) sup_.add_source(static_cast<std::int64_t>(c.safety.stale_ft_ms * 1e6));
    for (std::size_t i = 0; i < hub_.motors().size(); ++i) sup_.add_source(static_cast<std::int64_t>(c.safety.stale_board_ms * 1e6));
    q_ = v_ = tau_ = prev_ = safe_ = model::VectorX::Zero(m.nv);
    frames_.resize(hub_.motors().size());
    buses_.resize(hub_.motors().size());
  }
  rt::SensorHub& hub() { return hub_; }
  const Controller& controller() const { return ctl_; }
  rt::LoopState state() const { return state_; }
  bool changed() const { return changed_; }  // the state changed this cycle
  std::uint32_t stale_mask() const { return sup_.stale_mask(); }
  std::uint64_t limited() const { return limited_; }
  std::uint64_t non_finite() const { return non_finite_; }
  const model::VectorX& tau() const { return tau_; }
  // Torque frames of the last cycle, and the bus of each.
  const std::vector<proto::CanFrame>& frames() const { return frames_; }
  int bus_of(std::size_t i) const { return buses_[i]; }

  // One cycle at now_ns, after the read stage.
  void step(std::int64_t now_ns) {
    for (std::size_t i = 0; i < hub_.ft().size(); ++i) sup_.seen(static_cast<int>(i), hub_.ft()[i].t_ns);
    for (std::size_t i = 0; i < hub_.motors().size(); ++i) sup_.seen(static_cast<int>(hub_.ft().size() + i), hub_.motors()[i].t_ns);
    const rt::LoopState s = sup_.update(now_ns);
    q_ = hub_.q().head(m_.nv);
    v_ = hub_.v().head(m_.nv);
    changed_ = s != state_;
    if (changed_ && s == rt::LoopState::normal) ctl_.latch(q_);
    state_ = s;
    if (cfg_.safety.safe_mode == rt::SafeMode::gravity_damping) {
      safe_ = model::gravity_torques(m_, ctl_.d, q_);
      safe_.noalias() -= cfg_.safety.damping * v_;
    } else {
      safe_.setZero();
    }
    if (state_ == rt::LoopState::normal) tau_ = ctl_.solver->solve(m_, ctl_.d, control::RobotState{q_, v_}, ctl_.tasks);
    else tau_ = safe_;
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
        if (k < m_.nv) c.torque[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::clamp(std::lround(tau_[k] / 1e-2), -32767L, 32767L));
      }
      frames_[static_cast<std::size_t>(i)] = *proto::encode(c, proto::kHostAddress, hub_.motor_address(i));
      buses_[static_cast<std::size_t>(i)] = hub_.motor_bus(i);
    }
  }

 private:
  const rt::ControllerConfig& cfg_;
  const model::Model& m_;
  Controller ctl_;
  rt::SensorHub hub_;
  rt::StaleSupervisor sup_;
  rt::TorqueLimits limits_;
  double dt_;
  model::VectorX q_, v_, tau_, prev_, safe_;
  rt::LoopState state_ = rt::LoopState::safe;
  bool changed_ = false;
  std::uint8_t seq_ = 0;
  std::uint64_t limited_ = 0, non_finite_ = 0;
  std::vector<proto::CanFrame> frames_;
  std::vector<int> buses_;
};

}  // namespace skinwbc::app
