#include "skinwbc/sim/simulator.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

namespace skinwbc::sim {

Simulator::Simulator(const model::Model& m, double dt) : m_(m), d_(m), dt_(dt) {
  if (!(dt > 0)) throw std::invalid_argument("Simulator: the step must be > 0");
  reset(m.neutral(), model::VectorX::Zero(m.nv));
}

void Simulator::reset(const model::VectorX& q, const model::VectorX& v) {
  if (q.size() != m_.nq || v.size() != m_.nv) throw std::invalid_argument("Simulator::reset: q or v has the wrong size");
  q_ = q, v_ = v, qdd_ = model::VectorX::Zero(m_.nv), rhs_ = qdd_;
  t_ = 0;
}

SpringContact& Simulator::add_contact_here(int frame, std::array<bool, 3> axes, const model::Vector3& offset) {
  model::forward_kinematics(m_, d_, q_);
  SpringContact c;
  c.frame = frame;
  c.axes = axes;
  c.offset = offset;
  const model::SE3 X = model::frame_placement(m_, d_, frame);
  c.anchor = X.p + X.R * offset;
  c.R_anchor = X.R;
  contacts.push_back(c);
  return contacts.back();
}

SpringContact& Simulator::add_surface_contact(int frame, const model::Vector3& offset, const model::Vector3& normal, double mu) {
  SpringContact& c = add_contact_here(frame, {true, true, true}, offset);
  c.unilateral = true;
  c.normal = normal.normalized();
  c.mu = mu;
  return c;
}

void Simulator::advance(const model::VectorX& tau, double duration) {
  const int steps = std::max(1, static_cast<int>(duration / dt_ + 0.5));
  for (int k = 0; k < steps; ++k) step(tau);
}

void Simulator::step(const model::VectorX& tau) {
  const model::MatrixX& M = model::crba(m_, d_, q_);
  ldlt_.compute(M);
  // τ over the actuated joints (the base is passive), or over all nv.
  rhs_ = -model::nonlinear_effects(m_, d_, q_, v_);
  if (tau.size() == m_.nv) rhs_ += tau;
  else if (m_.floating() && tau.size() == m_.nv - 6) rhs_.tail(m_.nv - 6) += tau;
  else throw std::invalid_argument("Simulator: tau has the wrong size");
  model::forward_kinematics(m_, d_, q_);
  for (auto& c : contacts) {
    c.force.setZero();
    c.moment.setZero();
    if (!c.active) continue;
    const auto& J = model::frame_jacobian(m_, d_, c.frame, model::ReferenceFrame::local_world_aligned);
    const model::SE3 X = model::frame_placement(m_, d_, c.frame);
    const model::Vector3 r = X.R * c.offset, p = X.p + r;
    Jp_ = J.topRows<3>() - model::skew(r) * J.bottomRows<3>();  // the point's linear Jacobian
    const model::Vector3 xd = Jp_ * v_, w = J.bottomRows<3>() * v_;
    if (c.unilateral) {
      const model::Vector3& n = c.normal;
      const double depth = -(p - c.anchor).dot(n);
      c.touching = depth > 0;
      if (!c.touching) {  // in the air: the tangential anchor follows the point
        c.anchor = p + depth * n;
        continue;
      }
      const double fn = std::max(0.0, c.k * depth - c.d * xd.dot(n));  // the environment's push, >= 0
      const model::Vector3 dp = p - c.anchor, dt = dp - dp.dot(n) * n, vt = xd - xd.dot(n) * n;
      model::Vector3 ft = c.mu == 0 ? model::Vector3::Zero() : model::Vector3(c.k * dt + c.d * vt);  // robot on env
      if (c.mu > 0 && ft.norm() > c.mu * fn) {  // sliding: the spring stretches no further than the cone
        ft *= c.mu * fn / ft.norm();
        model::Vector3 a_new = p - ft / c.k;
        a_new += (c.anchor - a_new).dot(n) * n;  // stays on the surface
        c.slip += (a_new - c.anchor).norm();
        c.anchor = a_new;
      }
      c.force = ft - fn * n;
    } else {
      const Eigen::AngleAxisd aa(X.R * c.R_anchor.transpose());
      const model::Vector3 rot = aa.angle() * aa.axis();
      for (int a = 0; a < 3; ++a) {
        if (c.axes[static_cast<std::size_t>(a)]) c.force[a] = c.k * (p[a] - c.anchor[a]) + c.d * xd[a];
        if (c.rot_axes[static_cast<std::size_t>(a)]) c.moment[a] = c.k_rot * rot[a] + c.d_rot * w[a];
      }
    }
    // The environment pushes back: -force, -moment.
    rhs_.noalias() -= Jp_.transpose() * c.force + J.bottomRows<3>().transpose() * c.moment;
  }
  qdd_ = ldlt_.solve(rhs_);
  v_ += dt_ * qdd_;
  integrate();
  t_ += dt_;
}

// q ⊕ v dt: the free flyer's position by R v_lin, its orientation by exp(ω dt) in the base frame.
void Simulator::integrate() {
  if (!m_.floating()) {
    q_ += dt_ * v_;
    return;
  }
  Eigen::Quaterniond quat(q_[6], q_[3], q_[4], q_[5]);
  quat.normalize();
  q_.head<3>() += dt_ * (quat.toRotationMatrix() * v_.head<3>());
  const model::Vector3 w = dt_ * v_.segment<3>(3);
  const double a = w.norm();
  const Eigen::Quaterniond dq = a > 1e-12 ? Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a)) : Eigen::Quaterniond::Identity();
  quat = (quat * dq).normalized();
  q_.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
  q_.tail(m_.nq - 7) += dt_ * v_.tail(m_.nv - 6);
}

}  // namespace skinwbc::sim
