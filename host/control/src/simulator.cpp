#include "skinwbc/control/simulator.hpp"

#include <stdexcept>

namespace skinwbc::control {

Simulator::Simulator(const model::Model& m, double dt) : m_(m), d_(m), dt_(dt) {
  if (m.floating()) throw std::invalid_argument("the fixed-base simulator needs a fixed-base model");
  reset(m.neutral(), model::VectorX::Zero(m.nv));
}

void Simulator::reset(const model::VectorX& q, const model::VectorX& v) {
  q_ = q, v_ = v, qdd_ = model::VectorX::Zero(m_.nv), rhs_ = qdd_;
  t_ = 0;
}

SpringContact& Simulator::add_contact_here(int frame, std::array<bool, 3> axes) {
  model::forward_kinematics(m_, d_, q_);
  SpringContact c;
  c.frame = frame;
  c.axes = axes;
  c.anchor = model::frame_placement(m_, d_, frame).p;
  contacts.push_back(c);
  return contacts.back();
}

void Simulator::advance(const model::VectorX& tau, double duration) {
  const int steps = std::max(1, static_cast<int>(duration / dt_ + 0.5));
  for (int k = 0; k < steps; ++k) step(tau);
}

void Simulator::step(const model::VectorX& tau) {
  const model::MatrixX& M = model::crba(m_, d_, q_);
  ldlt_.compute(M);
  rhs_ = tau - model::nonlinear_effects(m_, d_, q_, v_);
  model::forward_kinematics(m_, d_, q_);
  for (auto& c : contacts) {
    c.force.setZero();
    if (!c.active) continue;
    const auto& J = model::frame_jacobian(m_, d_, c.frame, model::ReferenceFrame::local_world_aligned);
    const model::Vector3 x = model::frame_placement(m_, d_, c.frame).p, xd = J.topRows<3>() * v_;
    for (int a = 0; a < 3; ++a)
      if (c.axes[static_cast<std::size_t>(a)]) c.force[a] = c.k * (x[a] - c.anchor[a]) + c.d * xd[a];
    rhs_.noalias() -= J.topRows<3>().transpose() * c.force;  // the environment pushes back: -force
  }
  qdd_ = ldlt_.solve(rhs_);
  v_ += dt_ * qdd_;
  q_ += dt_ * v_;
  t_ += dt_;
}

}  // namespace skinwbc::control
