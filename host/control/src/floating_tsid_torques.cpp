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
  // The generator G: the contact's selected wrench rows from its corner forces.
  int nl = 0, k = 0, ncone = 0;
  for (int i : support) {
    const auto& c = contacts_[static_cast<std::size_t>(i)];
    const int corners = c.corners.empty() ? 0 : static_cast<int>(c.corners.size());
    nl += corners ? 3 * corners : c.dim();
    ncone += 5 * corners;
    k += c.dim();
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
    if (c.corners.empty()) {
      JG.middleCols(col, c.dim()) = c.J.transpose();
      col += c.dim();
      continue;
    }
    const model::Matrix3 R = model::frame_placement(m_, d_, c.frame).R;
    const model::Vector3 nrm = R.col(2), t1 = R.col(0), t2 = R.col(1);
    const double mu = c.mu / std::sqrt(2.0);
    for (const auto& corner : c.corners) {
      Eigen::Matrix<double, 6, 3> W;  // [I; [R r]×]: the corner's force as a wrench at the frame
      W.topRows<3>().setIdentity();
      W.bottomRows<3>() = model::skew(R * corner);
      Eigen::Matrix<double, Dynamic, 3, 0, 6, 3> Gs(c.dim(), 3);
      for (int a = 0, rr = 0; a < 6; ++a)
        if (c.axes[static_cast<std::size_t>(a)]) Gs.row(rr++) = W.row(a);
      JG.middleCols<3>(col) = c.J.transpose() * Gs;
      cone.block<1, 3>(row, col) = -nrm.transpose();
      cone_b[row++] = c.min_normal;
      for (const model::Vector3& t : {t1, t2}) {
        cone.block<1, 3>(row++, col) = (-mu * nrm - t).transpose();
        cone.block<1, 3>(row++, col) = (-mu * nrm + t).transpose();
      }
      col += 3;
    }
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
  const RowsVector f_all = [&] {
    RowsVector f(k);
    int cc = 0, rr = 0;
    for (int i : support) {
      const auto& c = contacts_[static_cast<std::size_t>(i)];
      if (c.corners.empty()) {
        f.segment(rr, c.dim()) = x.segment(cc, c.dim());
        cc += c.dim();
      } else {
        const model::Matrix3 R = model::frame_placement(m_, d_, c.frame).R;
        Vector6 w = Vector6::Zero();
        for (const auto& corner : c.corners) {
          const model::Vector3 fi = x.segment<3>(cc);
          w.head<3>() += fi;
          w.tail<3>() += (R * corner).cross(fi);
          cc += 3;
        }
        for (int a = 0, s = 0; a < 6; ++a)
          if (c.axes[static_cast<std::size_t>(a)]) f[rr + s++] = w[a];
      }
      rr += c.dim();
    }
    return f;
  }();
  int rr = 0;
  for (int i : support) {
    auto& c = contacts_[static_cast<std::size_t>(i)];
    c.force = f_all.segment(rr, c.dim());
    rr += c.dim();
  }
  return QpStatus::optimal;
}

}  // namespace skinwbc::control
