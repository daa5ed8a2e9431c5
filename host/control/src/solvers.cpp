#include "skinwbc/control/solvers.hpp"

#include <Eigen/Eigenvalues>

namespace skinwbc::control {

const DofVector& Tsid::solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) {
  tasks.update(m, d, s);
  const int n = m.nv;
  qdd_.setZero(n);
  N_.setIdentity(n, n);
  TaskJacobian A;
  TaskVector r;
  for (auto& L : tasks.levels()) {
    if (L.J.rows() == 0) continue;
    // (5.19): q̈_i = q̈_{i+1} + (J_i N_p(i))^+ (ẍ_i* - J̇_i q̇ - J_i q̈_{i+1})
    A.noalias() = L.J * N_;
    r = L.xdd - L.drift;
    r.noalias() -= L.J * qdd_;
    pinv_.compute(A);
    pinv_.solve_damped(A, r, damping, tmp_);
    qdd_ += tmp_;
    pinv_.remove_row_space(A, N_);  // N_p(i-1) = N_p(i) - (J_i N_p(i))^+ J_i N_p(i)
  }
  if (auto* p = tasks.posture()) qdd_.noalias() += N_ * p->desired(s);  // N_p(0) q̈_0*
  // τ = M q̈* + h (one RNEA) + J_c^T f_d (5.21)
  tau_ = model::rnea(m, d, s.q, s.v, qdd_);
  tasks.add_contact_torques(tau_);
  return tau_;
}

const DofVector& UnifiedFramework::solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) {
  tasks.update(m, d, s);
  const int n = m.nv;
  // In y = W^-1/2 q̈ the W-weighted pseudoinverses and projectors are the ordinary ones.
  tmp_.setOnes(n);
  if (weight.size() == n) tmp_ = weight.cwiseSqrt();
  const DofVector S = tmp_;
  qdd_.setZero(n);
  N_.setIdentity(n, n);
  TaskJacobian A, Js;
  TaskVector r;
  for (auto& L : tasks.levels()) {
    if (L.J.rows() == 0) continue;
    // The task alone, y_i = (J S)^+ (ẍ_i* - J̇_i q̇), then projected: y += N_p(i) y_i.
    Js = L.J * S.asDiagonal();
    r = L.xdd - L.drift;
    pinv_.compute(Js);
    pinv_.solve_damped(Js, r, damping, tmp_);
    qdd_.noalias() += N_ * tmp_;
    A.noalias() = Js * N_;
    pinv_.compute(A);
    pinv_.remove_row_space(A, N_);
  }
  if (auto* p = tasks.posture()) {
    tmp_ = p->desired(s).cwiseQuotient(S);
    qdd_.noalias() += N_ * tmp_;
  }
  qdd_ = qdd_.cwiseProduct(S);
  tau_ = model::rnea(m, d, s.q, s.v, qdd_);  // τ = M q̈ + h
  tasks.add_contact_torques(tau_);
  return tau_;
}

const DofVector& Wbcf::solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) {
  tasks.update(m, d, s);
  const int n = m.nv;
  M_ = model::crba(m, d, s.q);
  h_ = model::nonlinear_effects(m, d, s.q, s.v);
  ldlt_.compute(M_);
  Minv_.setIdentity(n, n);
  Minv_ = ldlt_.solve(Minv_);
  tau_.setZero(n);
  tmp_.setZero(n);
  tasks.add_contact_torques(tmp_);  // the contact forces' torques: balanced by the environment
  N_.setIdentity(n, n);             // I - sum_j J̄_p(j) J_p(j)
  for (auto& L : tasks.levels()) {
    const int k = static_cast<int>(L.J.rows());
    if (k == 0) continue;
    // (5.8): J_p = J N, Λ_p = (J_p M^-1 J_p^T)^-1, F_p = Λ_p (ẍ* - J̇q̇ + J M^-1 (h - τ_higher))
    Jp_.noalias() = L.J * N_;
    r_ = h_ - tau_;  // what the higher levels' motion torques leave
    TaskVector rhs = L.xdd - L.drift;
    rhs.noalias() += L.J * (Minv_ * r_);
    TaskJacobian JpMinv;
    JpMinv.noalias() = Jp_ * Minv_;
    model::Matrix6 G = model::Matrix6::Zero();
    G.topLeftCorner(k, k).noalias() = JpMinv * Jp_.transpose();
    Eigen::SelfAdjointEigenSolver<model::Matrix6> e6(G);
    const double top = std::max(e6.eigenvalues().maxCoeff(), 1e-300);
    model::Matrix6 Ld = model::Matrix6::Zero(), Lu = model::Matrix6::Zero();  // damped, and the projector's
    for (int j = 0; j < 6; ++j) {
      const double lam = std::max(e6.eigenvalues()[j], 0.0);
      const auto v = e6.eigenvectors().col(j);
      if (lam <= 1e-12 * top) continue;  // outside the numerical range (and the padding)
      Ld.noalias() += v * v.transpose() / (lam + damping * damping);
      Lu.noalias() += v * v.transpose() / lam;
    }
    TaskVector F = Ld.topLeftCorner(k, k) * rhs;
    tau_.noalias() += Jp_.transpose() * F;
    // J̄_p = M^-1 J_p^T Λ_p; N -= J̄_p J_p
    Jbar_.noalias() = JpMinv.transpose() * Lu.topLeftCorner(k, k);
    N_.noalias() -= Jbar_ * Jp_;
  }
  if (auto* p = tasks.posture()) {
    // The posture: J = I, so J_p = N and Λ_p = (N M^-1 N^T)^+ (an n x n pseudoinverse).
    const DofVector& q0 = p->desired(s);
    r_ = h_ - tau_;
    tmp_ = q0 + Minv_ * r_;
    big_.noalias() = N_ * Minv_ * N_.transpose();
    es_.compute(big_);
    const double top = std::max(es_.eigenvalues().maxCoeff(), 1e-300);
    r_.noalias() = es_.eigenvectors().transpose() * tmp_;
    for (int j = 0; j < n; ++j) {
      const double lam = std::max(es_.eigenvalues()[j], 0.0);
      r_[j] = lam > 1e-8 * top ? r_[j] / (lam + damping * damping) : 0.0;
    }
    tmp_.noalias() = es_.eigenvectors() * r_;
    tau_.noalias() += N_.transpose() * tmp_;
  }
  // Hybrid (§5.3.2): the contact forces on top (Ω_f f*), outside the motion hierarchy, which they
  // do not accelerate while the contact holds.
  tasks.add_contact_torques(tau_);
  return tau_;
}

}  // namespace skinwbc::control
