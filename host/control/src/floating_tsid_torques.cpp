// FloatingTsid's torques: (6.29) for the supports, or the inequality QP (§6.3.4).
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "floating_tsid_types.hpp"
#include "skinwbc/control/qp.hpp"

namespace skinwbc::control {

using namespace floating_detail;

// (6.29): τ* = (V_2ᵀ Sᵀ)⁺ V_2ᵀ b, V_2 a basis of null(J_c); then the supports' forces on the
// robot f_c = (J_cᵀ)⁺ (b - Sᵀ τ*) (exact: b - Sᵀ τ* lies in range(J_cᵀ) when sufficiently
// constrained). Forces are reported as the robot's on the environment, -f_c. The thesis's f* is
// the environment's on the robot: b = M q̈* + h - J_fᵀ f*_thesis = M q̈* + h + J_fᵀ f*.
void FloatingTsid::distribute(const Indices& support, const DofVector& b, bool qp, model::VectorX& tau) {
  const int nv = m_.nv;
  int k = 0;
  for (int i : support) k += contacts_[static_cast<std::size_t>(i)].dim();
  if (k == 0) {
    tau = b.tail(n_);
    return;
  }
  RowsMatrix Jc(k, nv);
  int r = 0;
  for (int i : support) {
    const auto& c = contacts_[static_cast<std::size_t>(i)];
    Jc.middleRows(r, c.dim()) = c.J;
    r += c.dim();
  }
  unsigned mask = 0;
  for (int i : support) mask |= 1u << i;
  sufficiency_ = sufficiency_table_[mask];
  qp_status_ = QpStatus::unused;
  if (qp) {
    qp_status_ = solve_qp(support, b, tau);
    if (qp_status_ == QpStatus::optimal) return;
    ++(qp_status_ == QpStatus::too_large ? qp_fallbacks_.too_large : qp_fallbacks_.infeasible);  // the equality law instead
  }
  if (sufficiency_.sufficient) {
    // Sufficiently constrained, {τ : V_2ᵀ (b - Sᵀ τ) = 0} = {b_j - J_c,jᵀ f : J_c,bᵀ f = b_b} and
    // (6.29)'s τ* is its least-norm element: min ||b_j - J_c,jᵀ f||² s.t. J_c,bᵀ f = b_b, a KKT
    // system of k + 6 unknowns in place of the SVD of J_c (f: the environment's force on the robot).
    const JointRows A = Jc.rightCols(n_).transpose(), E = Jc.leftCols<6>().transpose();
    KktMatrix K = KktMatrix::Zero(k + 6, k + 6);
    K.topLeftCorner(k, k).noalias() = A.transpose() * A;
    K.topRightCorner(k, 6) = E.transpose();
    K.bottomLeftCorner(6, k) = E;
    KktVector rhs(k + 6);
    rhs.head(k).noalias() = A.transpose() * b.tail(n_);
    rhs.tail<6>() = b.head<6>();
    const Eigen::PartialPivLU<KktMatrix> lu(K);
    const KktVector x = lu.solve(rhs);
    if (x.allFinite()) {
      tau = b.tail(n_);
      tau.noalias() -= A * x.head(k);
      r = 0;
      for (int i : support) {
        auto& c = contacts_[static_cast<std::size_t>(i)];
        c.force = -x.segment(r, c.dim());  // robot on environment
        r += c.dim();
      }
      return;
    }
  }
  // Rank-deficient supports (§6.3.4): by SVD, with the heap.
  Eigen::JacobiSVD<MatrixXd> svd(MatrixXd(Jc), Eigen::ComputeFullV);
  svd.setThreshold(1e-10);
  const int rank = static_cast<int>(svd.rank());
  const MatrixXd V2 = svd.matrixV().rightCols(nv - rank);
  tau = pinv(V2.bottomRows(n_).transpose()) * (V2.transpose() * b);
  VectorXd rest = b;
  rest.tail(n_) -= tau;
  const VectorXd f = -(pinv(MatrixXd(Jc.transpose())) * rest);  // robot on environment
  r = 0;
  for (int i : support) {
    auto& c = contacts_[static_cast<std::size_t>(i)];
    c.force = f.segment(r, c.dim());
    r += c.dim();
  }
}

// min ||τ||² + ε ||λ||² over the corner forces λ, s.t. the base rows of the dynamics
// J_c,bᵀ G λ = b_b, each corner in its inner friction pyramid (|λ·t| <= mu/√2 (-λ·n),
// -λ·n >= min_normal), and |τ| <= the effort limits, with τ = b_j - J_c,jᵀ G λ.
FloatingTsid::QpStatus FloatingTsid::solve_qp(const Indices& support, const DofVector& b, model::VectorX& tau) {
  // λ: each support's generator columns (Contact::force_generator), 5 pyramid rows a corner.
  int nl = 0, ncone = 0;
  for (int i : support) {
    const auto& c = contacts_[static_cast<std::size_t>(i)];
    nl += c.generator_cols();
    ncone += 5 * static_cast<int>(c.corners.size());
  }
  int nlim = 0;
  if (inequalities.torque_limits)
    for (int j = 1; j <= m_.nbodies(); ++j)
      if (m_.joints[static_cast<std::size_t>(j)].type != model::JointType::free_flyer && m_.joints[static_cast<std::size_t>(j)].effort_limit < 1e20)
        nlim += 2;
  if (nl > 32 || ncone + nlim > 128) return QpStatus::too_large;
  using CornerCols = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxDofs, 32>;
  CornerCols JG = CornerCols::Zero(m_.nv, nl);  // J_cᵀ G: nv x nl
  Qp::ConMat cone = Qp::ConMat::Zero(ncone, nl);
  Qp::ConVec cone_b = Qp::ConVec::Zero(ncone);
  int col = 0, row = 0;
  for (int i : support) {
    const auto& c = contacts_[static_cast<std::size_t>(i)];
    const int nc = c.generator_cols();
    JG.middleCols(col, nc).noalias() = c.J.transpose() * c.force_generator();
    Eigen::Matrix<double, 5, 3> A;
    Eigen::Matrix<double, 5, 1> bb;
    c.friction_pyramid(A, bb);
    for (int j = 0; j < static_cast<int>(c.corners.size()); ++j) {
      cone.block<5, 3>(row, col + 3 * j) = A;
      cone_b.segment<5>(row) = bb;
      row += 5;
    }
    col += nc;
  }
  JG = -JG;  // Sᵀτ = b - J_cᵀ f_env = b + J_cᵀ G λ (λ: robot on environment)
  const CornerCols A = JG.bottomRows(n_);
  Qp::Mat H(nl, nl);
  H.noalias() = A.transpose() * A;
  H.diagonal().array() += inequalities.regularization;
  Qp::Vec g(nl);
  g.noalias() = -A.transpose() * b.tail(n_);
  Qp::ConMat Aeq = JG.topRows<6>();
  Qp::ConVec beq = b.head<6>();
  Qp::ConMat Ain(ncone + nlim, nl);
  Qp::ConVec bin(ncone + nlim);
  Ain.topRows(ncone) = cone;
  bin.head(ncone) = cone_b;
  row = ncone;
  for (int j = 1; j <= m_.nbodies() && inequalities.torque_limits; ++j) {
    const auto& jt = m_.joints[static_cast<std::size_t>(j)];
    if (jt.type == model::JointType::free_flyer || jt.effort_limit >= 1e20) continue;
    const int iv = jt.idx_v - 6;
    Ain.row(row) = -A.row(iv), bin[row++] = -jt.effort_limit - b[6 + iv];  // τ >= -L
    Ain.row(row) = A.row(iv), bin[row++] = b[6 + iv] - jt.effort_limit;    // τ <= L
  }
  if (!qp_) qp_ = std::make_unique<Qp>();
  Qp::Vec x(nl);
  const auto st = qp_->solve(H, g, Aeq, beq, Ain, bin, x);
  qp_iterations_ = qp_->iterations();
  if (st != Qp::Status::optimal) return QpStatus::infeasible;
  lambda_ = x;
  tau = b.tail(n_);
  tau.noalias() -= A * x;
  // Each support's wrench G λ.
  col = 0;
  for (int i : support) {
    auto& c = contacts_[static_cast<std::size_t>(i)];
    const int nc = c.generator_cols();
    c.force.noalias() = c.force_generator() * x.segment(col, nc);
    col += nc;
  }
  return QpStatus::optimal;
}

}  // namespace skinwbc::control
