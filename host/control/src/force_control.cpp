#include "skinwbc/control/force_control.hpp"

namespace skinwbc::control {

Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs> point_jacobian(const model::Model& m, model::Data& d, int frame, const Vector3& offset) {
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs> J = model::frame_jacobian(m, d, frame, model::ReferenceFrame::local_world_aligned);
  J.topRows<3>() -= model::skew(offset) * J.bottomRows<3>();  // v_p = v_o - offset x ω
  return J;
}

model::VectorX wrench_control(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                              const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs>& J, int rows, const Vector6& w_d, const Vector6& w,
                              const WrenchControlGains& g) {
  model::VectorX tau(m.nv);
  wrench_control(m, d, q, v, J, rows, w_d, w, g, tau);
  return tau;
}

void wrench_control(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs>& J, int rows, const Vector6& w_d, const Vector6& w,
                    const WrenchControlGains& g, model::VectorX& tau) {
  const Vector6 cmd = w_d + g.k_p * (w_d - w);
  tau = model::nonlinear_effects(m, d, q, v);
  tau.noalias() -= g.k_d * v;                                     // h̃ - k_d q̇
  tau.noalias() -= J.topRows(rows).transpose() * cmd.head(rows);  // -J^T (...)
}

model::VectorX ParallelForcePositionControl::update(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                                                    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_e,
                                                    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_c, const Vector3& x,
                                                    const Vector3& xd, const Vector3& x_d, const Vector3& xd_d, const Vector3& f, double dt) {
  model::VectorX tau(m.nv);
  update(m, d, q, v, J_e, J_c, x, xd, x_d, xd_d, f, dt, tau);
  return tau;
}

void ParallelForcePositionControl::update(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                                          const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_e,
                                          const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_c, const Vector3& x, const Vector3& xd,
                                          const Vector3& x_d, const Vector3& xd_d, const Vector3& f, double dt, model::VectorX& tau) {
  // The adaptive force direction: the measured one, once in contact.
  f_d = adaptive_direction && f.norm() > f_N / 2 ? Vector3(f_N * f.normalized()) : Vector3(f_N * approach.normalized());
  integral += (f_d - f) * dt;
  const Vector3 F_p = k_p * (x_d - x) + k_v * (xd_d - xd);
  const Vector3 F_c = -k_f * (f_d - f) - k_i * integral;
  tau = model::nonlinear_effects(m, d, q, v);
  tau.noalias() -= k_d * v;
  tau.noalias() += J_c.transpose() * (F_c - f_d);
  tau.noalias() += J_e.transpose() * F_p;
}

}  // namespace skinwbc::control
