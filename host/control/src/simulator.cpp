#include "skinwbc/control/simulator.hpp"

#include <Eigen/Geometry>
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
  c.R_anchor = model::frame_placement(m_, d_, frame).R;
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
    c.moment.setZero();
    if (!c.active) continue;
    const auto& J = model::frame_jacobian(m_, d_, c.frame, model::ReferenceFrame::local_world_aligned);
    const model::SE3 X = model::frame_placement(m_, d_, c.frame);
    const model::Vector3 xd = J.topRows<3>() * v_, w = J.bottomRows<3>() * v_;
    const Eigen::AngleAxisd aa(X.R * c.R_anchor.transpose());
    const model::Vector3 rot = aa.angle() * aa.axis();
    for (int a = 0; a < 3; ++a) {
      if (c.axes[static_cast<std::size_t>(a)]) c.force[a] = c.k * (X.p[a] - c.anchor[a]) + c.d * xd[a];
      if (c.rot_axes[static_cast<std::size_t>(a)]) c.moment[a] = c.k_rot * rot[a] + c.d_rot * w[a];
    }
    // The environment pushes back: -force, -moment.
    rhs_.noalias() -= J.topRows<3>().transpose() * c.force + J.bottomRows<3>().transpose() * c.moment;
  }
  qdd_ = ldlt_.solve(rhs_);
  v_ += dt_ * qdd_;
  q_ += dt_ * v_;
  t_ += dt_;
}

}  // namespace skinwbc::control
