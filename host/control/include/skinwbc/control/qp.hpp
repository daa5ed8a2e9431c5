// A dense strictly convex QP by Goldfarb and Idnani's dual active-set method (Math. Prog. 27, 1983):
//   min ½ xᵀ G x + gᵀ x   s.t.   A_eq x = b_eq,   A_in x >= b_in
// for the small problems of whole-body control (friction cones, unilateral contacts, torque
// limits). G must be positive definite. Fixed maximum sizes: nothing allocates after
// construction. Debian has no maintained C++ QP package; this is ours.
#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace skinwbc::control {

template <int MaxN, int MaxM>
class QpSolver {
 public:
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxN, 1>;
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxN, MaxN>;
  using ConVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxM, 1>;
  using ConMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MaxM, MaxN>;
  enum class Status { optimal, infeasible, not_convex, too_large, iteration_limit };

  QpSolver() : llt_(MaxN) {}

  // Solves; x holds the solution when optimal. Equalities first in the multipliers.
  Status solve(const Mat& G, const Vec& g, const ConMat& Aeq, const ConVec& beq, const ConMat& Ain, const ConVec& bin, Vec& x) {
    const int n = static_cast<int>(G.rows()), me = static_cast<int>(Aeq.rows()), mi = static_cast<int>(Ain.rows());
    if (n > MaxN || me + mi > MaxM || me > n) return Status::too_large;
    iterations_ = 0;
    llt_.compute(G);
    if (llt_.info() != Eigen::Success) return Status::not_convex;
    // J = L^-T (columns: an orthonormal basis in the metric of G), R empty; x = -G^-1 g.
    J_.setIdentity(n, n);
    llt_.matrixU().solveInPlace(J_);  // U^-1 = L^-T
    R_.setZero(n, n);
    x = -llt_.solve(g);
    iq_ = 0;
    u_.setZero(me + mi);
    active_.resize(me + mi);
    Vec np(n);
    // The equalities: each is added with a full step (never dropped).
    for (int k = 0; k < me; ++k) {
      np = Aeq.row(k).transpose();
      d_.noalias() = J_.transpose() * np;
      update_z(n);
      update_r();
      const double s = np.dot(x) - beq[k];
      const double zn = z_.dot(np);
      const double t2 = std::abs(zn) > kEps ? -s / zn : 0.0;
      x += t2 * z_;
      for (int i = 0; i < iq_; ++i) u_[i] -= t2 * r_[i];
      u_[iq_] = t2;
      active_[iq_] = -1 - k;                              // equality k
      if (!add_constraint(n)) return Status::infeasible;  // dependent equalities
    }
    // The inequalities: add the most violated until none is.
    in_active_.fill(false);
    for (;;) {
      if (++iterations_ > 10 * (n + me + mi) + 50) return Status::iteration_limit;
      int p = -1;
      double worst = -kFeasibility * (1 + (mi > 0 ? bin.cwiseAbs().maxCoeff() : 0.0));
      slack_.noalias() = Ain * x;  // all slacks at once (column-major: vectorised)
      slack_ -= bin;
      for (int i = 0; i < mi; ++i)
        if (!in_active_[static_cast<std::size_t>(i)] && slack_[i] < worst) worst = slack_[i], p = i;
      if (p < 0) return Status::optimal;
      np = Ain.row(p).transpose();
      double up = 0;  // the multiplier of p as it enters
      for (;;) {
        d_.noalias() = J_.transpose() * np;
        update_z(n);
        update_r();
        // Partial (dual) step: the largest that keeps the active inequalities' multipliers >= 0.
        double t1 = kInf;
        int l = -1;
        for (int i = me; i < iq_; ++i)
          if (r_[i] > kEps && u_[i] / r_[i] < t1) t1 = u_[i] / r_[i], l = i;
        // Full (primal) step: enough to satisfy p.
        const double zn = z_.dot(np);
        const double s = np.dot(x) - bin[p];
        const double t2 = std::abs(z_.squaredNorm()) > kEps * kEps ? -s / zn : kInf;
        const double t = std::min(t1, t2);
        if (t >= kInf) return Status::infeasible;
        if (t2 >= kInf) {  // dual step only: drop l and retry p
          for (int i = 0; i < iq_; ++i) u_[i] -= t * r_[i];
          up += t;
          drop_constraint(n, l, mi);
          continue;
        }
        x += t * z_;
        for (int i = 0; i < iq_; ++i) u_[i] -= t * r_[i];
        up += t;
        if (t == t2) {  // full step: p joins the active set
          u_[iq_] = up;
          active_[iq_] = p;
          if (!add_constraint(n)) return Status::infeasible;
          in_active_[static_cast<std::size_t>(p)] = true;
          break;
        }
        drop_constraint(n, l, mi);  // partial step: l leaves, p is tried again
      }
    }
  }

  int iterations() const { return iterations_; }
  int active_count() const { return iq_; }
  // Lagrange multipliers by constraint (equalities, then inequalities), after an optimal solve.
  void multipliers(int me, int mi, ConVec& lambda) const {
    lambda.setZero(me + mi);
    for (int i = 0; i < iq_; ++i) {
      const int a = active_[i];
      lambda[a < 0 ? -1 - a : me + a] = u_[i];
    }
  }

 private:
  static constexpr double kEps = 1e-14, kInf = 1e300, kFeasibility = 1e-10;

  void update_z(int n) { z_.noalias() = J_.rightCols(n - iq_) * d_.tail(n - iq_); }
  void update_r() {
    r_.resize(iq_);
    for (int i = iq_ - 1; i >= 0; --i) {
      double s = d_[i];
      for (int j = i + 1; j < iq_; ++j) s -= R_(i, j) * r_[j];
      r_[i] = s / R_(i, i);
    }
  }
  // Givens rotations zero d below iq (rotating J's columns alike); R gains the column d[0..iq].
  bool add_constraint(int n) {
    for (int j = n - 1; j >= iq_ + 1; --j) {
      double cc = d_[j - 1], ss = d_[j];
      const double h = std::hypot(cc, ss);
      if (h == 0) continue;
      d_[j] = 0;
      ss /= h, cc /= h;
      if (cc < 0) cc = -cc, ss = -ss, d_[j - 1] = -h;
      else d_[j - 1] = h;
      const double xny = ss / (1 + cc);
      for (int k = 0; k < n; ++k) {
        const double t1 = J_(k, j - 1), t2 = J_(k, j);
        J_(k, j - 1) = t1 * cc + t2 * ss;
        J_(k, j) = xny * (t1 + J_(k, j - 1)) - t2;
      }
    }
    for (int i = 0; i <= iq_; ++i) R_(i, iq_) = d_[i];
    ++iq_;
    return std::abs(d_[iq_ - 1]) > kEps * (1 + R_.topLeftCorner(iq_, iq_).cwiseAbs().maxCoeff());
  }
  // Removes the active constraint at position l; restores R upper triangular by Givens rotations.
  void drop_constraint(int n, int l, int mi) {
    (void)mi;
    if (active_[l] >= 0) in_active_[static_cast<std::size_t>(active_[l])] = false;
    for (int i = l; i < iq_ - 1; ++i) {
      active_[i] = active_[i + 1];
      u_[i] = u_[i + 1];
      R_.col(i) = R_.col(i + 1);
    }
    u_[iq_ - 1] = 0;
    active_[iq_ - 1] = 0;
    R_.col(iq_ - 1).setZero();
    --iq_;
    for (int j = l; j < iq_; ++j) {
      double cc = R_(j, j), ss = R_(j + 1, j);
      const double h = std::hypot(cc, ss);
      if (h == 0) continue;
      cc /= h, ss /= h;
      R_(j + 1, j) = 0;
      if (cc < 0) R_(j, j) = -h, cc = -cc, ss = -ss;
      else R_(j, j) = h;
      const double xny = ss / (1 + cc);
      for (int k = j + 1; k < iq_; ++k) {
        const double t1 = R_(j, k), t2 = R_(j + 1, k);
        R_(j, k) = t1 * cc + t2 * ss;
        R_(j + 1, k) = xny * (t1 + R_(j, k)) - t2;
      }
      for (int k = 0; k < n; ++k) {
        const double t1 = J_(k, j), t2 = J_(k, j + 1);
        J_(k, j) = t1 * cc + t2 * ss;
        J_(k, j + 1) = xny * (J_(k, j) + t1) - t2;
      }
    }
  }

  Eigen::LLT<Mat> llt_;
  Mat J_, R_;
  Vec d_, z_;
  ConVec slack_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxN, 1> r_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxM, 1> u_;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, MaxM, 1> active_;
  std::array<bool, MaxM> in_active_{};
  int iq_ = 0, iterations_ = 0;
};

}  // namespace skinwbc::control
