#include "skinwbc/control/floating.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <stdexcept>

namespace skinwbc::control {

FloatingBase::FloatingBase(const model::Model& m) : n_(m.nv - 6) {
  if (!m.floating()) throw std::invalid_argument(m.name + ": FloatingBase needs a floating-base model");
  Mbj_.resize(6, n_);
  h_.resize(m.nv), qdd_.resize(m.nv), tau_.resize(n_);
}

void FloatingBase::update(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v) {
  const model::MatrixX& M = model::crba(m, d, q);
  Mb_ = M.topLeftCorner<6, 6>();
  Mbj_ = M.topRightCorner(6, n_);
  llt_.compute(Mb_);
  h_ = model::nonlinear_effects(m, d, q, v);
}

// (6.7) in hybrid-dynamics form: q̈_b = -M_b⁻¹ (M_bj q̈_j* + h_b), τ = (M q̈ + h)_j.
const model::VectorX& FloatingBase::collocated(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                               model::ConstRefVector qdd_j, model::Vector6* xdd_b) {
  model::Vector6 b = h_.head<6>();
  b.noalias() += Mbj_ * qdd_j;
  qdd_.head<6>() = -llt_.solve(b);
  qdd_.tail(n_) = qdd_j;
  if (xdd_b) *xdd_b = qdd_.head<6>();
  tau_ = model::rnea(m, d, q, v, qdd_).tail(n_);
  return tau_;
}

// (6.10): q̈_j* = -M_bj⁺ (M_b ẍ_b* + h_b) + (I - M_bj⁺ M_bj) N_j τ̃0, then (6.7).
const model::VectorX& FloatingBase::noncollocated(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                                  const model::Vector6& xdd_b, const model::VectorX* tau0) {
  r_ = -(Mb_ * xdd_b + h_.head<6>());
  pinv_.compute(Mbj_);
  pinv_.solve_damped(Mbj_, r_, damping, qj_);
  if (tau0) {
    // N_j τ̃0 = (M_j - M_bjᵀ M_b⁻¹ M_bj)⁻¹ τ̃0, projected on M_bj's null space.
    const Eigen::MatrixXd Mj = d.M.bottomRightCorner(n_, n_);
    const Eigen::MatrixXd Nj_inv = Mj - Mbj_.transpose() * llt_.solve(Eigen::MatrixXd(Mbj_));
    tmp_ = Nj_inv.ldlt().solve(*tau0);
    P_.setIdentity(n_, n_);
    pinv_.remove_row_space(Mbj_, P_);
    qj_.noalias() += P_ * tmp_;
  }
  return collocated(m, d, q, v, qj_);
}

// (6.11): q̈_j* = Ĵ⁺ (ẍ* - J̇q̇ + J_b M_b⁻¹ h_b) + (I - Ĵ⁺ Ĵ) q̈_j0, Ĵ = J_j - J_b M_b⁻¹ M_bj.
const model::VectorX& FloatingBase::task_space(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                               const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& drift,
                                               const Eigen::Ref<const Eigen::VectorXd>& xdd, const model::VectorX* qdd_j0) {
  if (J.rows() > kMaxTaskDim || J.cols() != n_ + 6) throw std::invalid_argument("task_space: J must be m x (n + 6), m <= 6");
  const auto Jb = J.leftCols<6>();
  Jhat_ = J.rightCols(n_);
  Jhat_.noalias() -= Jb * llt_.solve(Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs>(Mbj_));
  r_ = xdd - drift;
  r_.noalias() += Jb * llt_.solve(h_.head<6>());
  pinv_.compute(Jhat_);
  pinv_.solve_damped(Jhat_, r_, damping, qj_);
  if (qdd_j0) {
    P_.setIdentity(n_, n_);
    pinv_.remove_row_space(Jhat_, P_);
    qj_.noalias() += P_ * *qdd_j0;
  }
  return collocated(m, d, q, v, qj_);
}

}  // namespace skinwbc::control

namespace skinwbc::control {

namespace {
using Eigen::MatrixXd;
using Eigen::VectorXd;
// An orthonormal basis of J's null space (V_2 of its SVD).
MatrixXd null_basis(const MatrixXd& J, int* rank = nullptr) {
  Eigen::JacobiSVD<MatrixXd> svd(J, Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  const int r = static_cast<int>(svd.rank());
  if (rank) *rank = r;
  return svd.matrixV().rightCols(J.cols() - r);
}
}  // namespace

SufficiencyReport sufficiently_constrained(const MatrixXd& Jc, int n, double threshold) {
  SufficiencyReport s;
  int k = 0;
  const MatrixXd V2 = null_basis(Jc, &k);
  s.needed = static_cast<int>(Jc.cols()) - k;           // n + 6 - k, k the rank of J_c
  const MatrixXd V2tSt = V2.bottomRows(n).transpose();  // V_2ᵀ Sᵀ: the rows of V_2 for the joints
  Eigen::JacobiSVD<MatrixXd> svd(V2tSt);
  const VectorXd sv = svd.singularValues();
  const double top = sv.size() ? sv[0] : 0;
  for (int i = 0; i < sv.size(); ++i) s.rank += sv[i] > threshold * top;
  s.smallest = s.needed > 0 && s.needed <= sv.size() ? sv[s.needed - 1] : 0;
  s.sufficient = s.rank == s.needed;
  return s;
}

VectorXd constrained_forward_dynamics(const MatrixXd& M, const VectorXd& h, const Constraints& c, const VectorXd& tau) {
  const int nv = static_cast<int>(M.rows());
  const MatrixXd Jp = pinv(c.Jc);
  const MatrixXd Nc = MatrixXd::Identity(nv, nv) - Jp * c.Jc;
  const MatrixXd Mc = Nc.transpose() * M + Jp * c.Jc;
  VectorXd Stau = VectorXd::Zero(nv);
  Stau.tail(tau.size()) = tau;
  return Mc.fullPivLu().solve(Nc.transpose() * (Stau - h) - Jp * c.drift);
}

VectorXd constrained_joint_control(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v, const Constraints& c,
                                   const VectorXd& qdd_star) {
  const int n = m.nv - 6;
  const MatrixXd V2 = null_basis(c.Jc);
  const VectorXd b = model::rnea(m, d, q, v, qdd_star);  // M q̈* + h
  return pinv(V2.bottomRows(n).transpose()) * (V2.transpose() * b);
}

VectorXd constrained_task_accelerations(const Constraints& c, const std::vector<FloatingTask>& tasks, const VectorXd& qdd0) {
  const int nv = static_cast<int>(c.Jc.cols());
  const MatrixXd Jp = pinv(c.Jc);
  VectorXd qdd = -Jp * c.drift;                          // q̈_{N+1}
  MatrixXd Np = MatrixXd::Identity(nv, nv) - Jp * c.Jc;  // N_p(N) = N_c
  for (const auto& t : tasks) {                          // top priority first: (6.26) from i = N down
    const MatrixXd A = t.J * Np;
    const MatrixXd Ap = pinv(A);
    qdd += Ap * (t.xdd - t.drift - t.J * qdd);
    Np -= Ap * A;
  }
  if (qdd0.size() == nv) qdd += Np * qdd0;
  return qdd;
}

VectorXd partial_force_control(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v, const Constraints& support,
                               const MatrixXd& Jf, const VectorXd& f_star, const VectorXd& qdd_star) {
  const int n = m.nv - 6;
  const MatrixXd V2 = null_basis(support.Jc);
  VectorXd b = model::rnea(m, d, q, v, qdd_star);  // M q̈* + h
  b.noalias() -= Jf.transpose() * f_star;
  return pinv(V2.bottomRows(n).transpose()) * (V2.transpose() * b);
}

VectorXd complete_force_control(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v, const FloatingBase& fb,
                                const Constraints& c, const VectorXd& f_star, const VectorXd& qdd_j0) {
  const int n = m.nv - 6;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> Mb(fb.Mb());
  const MatrixXd Jcb = c.Jc.leftCols<6>();
  const MatrixXd JS = c.Jc.rightCols(n) - Jcb * Mb.solve(MatrixXd(fb.Mbj()));  // J_c S̄
  const VectorXd hb = fb.h().head<6>();
  const MatrixXd JSp = pinv(JS);
  VectorXd qdd_j = JSp * (Jcb * Mb.solve(hb - Jcb.transpose() * f_star) - c.drift);
  if (qdd_j0.size() == n) qdd_j += qdd_j0 - JSp * (JS * qdd_j0);
  VectorXd qdd(m.nv);
  qdd.head<6>() = Mb.solve(Jcb.transpose() * f_star - hb - fb.Mbj() * qdd_j);
  qdd.tail(n) = qdd_j;
  VectorXd b = model::rnea(m, d, q, v, qdd);
  b.noalias() -= c.Jc.transpose() * f_star;
  return b.tail(n);
}

Constraints stack(const Constraints& a, const Constraints& b) {
  Constraints c;
  c.Jc.resize(a.Jc.rows() + b.Jc.rows(), a.Jc.cols());
  c.Jc << a.Jc, b.Jc;
  c.drift.resize(a.drift.size() + b.drift.size());
  c.drift << a.drift, b.drift;
  return c;
}

}  // namespace skinwbc::control
