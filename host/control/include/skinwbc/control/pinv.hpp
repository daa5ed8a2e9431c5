// Pseudoinverses: pinv(A) of any matrix (allocates: for set-up and the experiments), and Pinv for
// an m x n task matrix A (m <= 6) from the eigen-decomposition of A A^T, which is A's SVD
// (sigma_k^2 = lambda_k, right singular vectors A^T v_k / sigma_k): fixed 6x6, no allocation.
#pragma once
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "skinwbc/control/types.hpp"

namespace skinwbc::control {

// A^+ by a complete orthogonal decomposition; singular values below tol (relative) count as zero.
inline Eigen::MatrixXd pinv(const Eigen::MatrixXd& A, double tol = 1e-10) {
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  cod.setThreshold(tol);
  return cod.pseudoInverse();
}

class Pinv {
 public:
  // Decomposes A. rank_tol is relative to the largest singular value squared.
  void compute(const TaskJacobian& A, double rank_tol = 1e-12) {
    m_ = static_cast<int>(A.rows());
    model::Matrix6 AAt = model::Matrix6::Zero();
    AAt.topLeftCorner(m_, m_).noalias() = A * A.transpose();
    es_.compute(AAt);
    lam_ = es_.eigenvalues();
    const double top = std::max(lam_.maxCoeff(), 0.0);
    rank_ = 0;
    for (int k = 0; k < 6; ++k) {
      keep_[k] = lam_[k] > rank_tol * top && lam_[k] > 1e-300;
      rank_ += keep_[k];
    }
  }
  int rank() const { return rank_; }
  // x = A^T (A A^T + damping^2 I)^-1 r: the damped least-squares solution (Chiaverini 1997).
  void solve_damped(const TaskJacobian& A, const TaskVector& r, double damping, DofVector& x) const {
    model::Vector6 y = model::Vector6::Zero();
    y.head(m_) = r;
    y = es_.eigenvectors().transpose() * y;
    for (int k = 0; k < 6; ++k) y[k] = damping > 0 ? y[k] / (std::max(lam_[k], 0.0) + damping * damping) : keep_[k] ? y[k] / lam_[k] : 0.0;
    const model::Vector6 z = es_.eigenvectors() * y;
    x.noalias() = A.transpose() * z.head(m_);
  }
  // P -= A^+ A (undamped): removes A's row space from the projector P (symmetric, n x n).
  void remove_row_space(const TaskJacobian& A, DofMatrix& P) const {
    for (int k = 0; k < 6; ++k) {
      if (!keep_[k]) continue;
      const DofVector u = (A.transpose() * es_.eigenvectors().col(k).head(m_)) / std::sqrt(lam_[k]);
      P.noalias() -= u * u.transpose();
    }
  }

 private:
  Eigen::SelfAdjointEigenSolver<model::Matrix6> es_;
  model::Vector6 lam_ = model::Vector6::Zero();
  bool keep_[6] = {};
  int m_ = 0, rank_ = 0;
};

}  // namespace skinwbc::control
