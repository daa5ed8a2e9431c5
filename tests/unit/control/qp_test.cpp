// The Goldfarb-Idnani QP against brute force over every active set (small problems) and against
// the KKT conditions (problems of whole-body size); infeasibility is reported; no allocation.
#include <gtest/gtest.h>

#include "../count_allocations.hpp"

#include <Eigen/Dense>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "skinwbc/control/qp.hpp"

using namespace skinwbc::control;
using Qp = QpSolver<64, 128>;

namespace {
struct Problem {
  Qp::Mat G;
  Qp::Vec g;
  Qp::ConMat Ae, Ai;
  Qp::ConVec be, bi;
};
Problem random_problem(std::mt19937& rng, int n, int me, int mi) {
  std::normal_distribution<double> N(0, 1);
  Problem p;
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = N(rng);
  p.G = B * B.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
  p.g.resize(n);
  for (int i = 0; i < n; ++i) p.g[i] = 3 * N(rng);
  p.Ae.resize(me, n);
  p.be.resize(me);
  p.Ai.resize(mi, n);
  p.bi.resize(mi);
  // Feasible by construction: a point x0 satisfies everything.
  Eigen::VectorXd x0(n);
  for (int i = 0; i < n; ++i) x0[i] = N(rng);
  for (int k = 0; k < me; ++k) {
    for (int i = 0; i < n; ++i) p.Ae(k, i) = N(rng);
    p.be[k] = p.Ae.row(k).dot(x0);
  }
  for (int k = 0; k < mi; ++k) {
    for (int i = 0; i < n; ++i) p.Ai(k, i) = N(rng);
    p.bi[k] = p.Ai.row(k).dot(x0) - std::abs(N(rng));
  }
  return p;
}
double objective(const Problem& p, const Eigen::VectorXd& x) { return 0.5 * x.dot(p.G * x) + p.g.dot(x); }
}  // namespace

TEST(Qp, MatchesBruteForceOverEveryActiveSet) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 4, me = trial % 3 == 0 ? 1 : 0, mi = 1 + trial % 7;
    const Problem p = random_problem(rng, n, me, mi);
    Qp qp;
    Qp::Vec x;
    ASSERT_EQ(qp.solve(p.G, p.g, p.Ae, p.be, p.Ai, p.bi, x), Qp::Status::optimal) << trial;
    // Brute force: every subset of inequalities held as equalities; the best feasible, KKT point.
    double best = 1e300;
    Eigen::VectorXd xbest;
    for (int mask = 0; mask < (1 << mi); ++mask) {
      const int k = me + __builtin_popcount(mask);
      if (k > n) continue;
      Eigen::MatrixXd A(k, n);
      Eigen::VectorXd b(k);
      int r = 0;
      for (int e = 0; e < me; ++e) A.row(r) = p.Ae.row(e), b[r++] = p.be[e];
      for (int i = 0; i < mi; ++i)
        if (mask & (1 << i)) A.row(r) = p.Ai.row(i), b[r++] = p.bi[i];
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
      K.topLeftCorner(n, n) = p.G;
      K.topRightCorner(n, k) = -A.transpose();
      K.bottomLeftCorner(k, n) = A;
      Eigen::VectorXd rhs(n + k);
      rhs << -p.g, b;
      const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
      const Eigen::VectorXd xs = sol.head(n), lam = sol.tail(k);
      if ((K * sol - rhs).norm() > 1e-8) continue;
      if (((p.Ai * xs - p.bi).array() < -1e-9).any()) continue;
      if ((lam.tail(k - me).array() < -1e-9).any()) continue;
      if (objective(p, xs) < best) best = objective(p, xs), xbest = xs;
    }
    ASSERT_LT(best, 1e299) << trial;
    EXPECT_NEAR(objective(p, x), best, 1e-8 * (1 + std::abs(best))) << trial;
    EXPECT_LT((Eigen::VectorXd(x) - xbest).norm(), 1e-6 * (1 + xbest.norm())) << trial;
  }
}

TEST(Qp, SatisfiesKktOnWholeBodySizedProblems) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 41, me = 6, mi = 80;  // 23 joints + 6 base + 12 forces; 6 dynamics rows; cones and limits
    const Problem p = random_problem(rng, n, me, mi);
    Qp qp;
    Qp::Vec x;
    ASSERT_EQ(qp.solve(p.G, p.g, p.Ae, p.be, p.Ai, p.bi, x), Qp::Status::optimal);
    EXPECT_GT(qp.active_count(), me);  // inequalities are at work
    Qp::ConVec lam;
    qp.multipliers(me, mi, lam);
    const Eigen::VectorXd grad = p.G * x + p.g - p.Ae.transpose() * lam.head(me) - p.Ai.transpose() * lam.tail(mi);
    EXPECT_LT(grad.norm(), 1e-7 * (1 + p.g.norm()));  // stationarity
    EXPECT_LT((p.Ae * x - p.be).norm(), 1e-8);        // equalities
    const Eigen::VectorXd s = p.Ai * x - p.bi;
    EXPECT_GT(s.minCoeff(), -1e-8);                                       // inequalities
    EXPECT_GT(lam.tail(mi).minCoeff(), -1e-10);                           // dual feasibility
    EXPECT_LT(s.cwiseProduct(lam.tail(mi)).cwiseAbs().maxCoeff(), 1e-7);  // complementarity
  }
}

TEST(Qp, ReportsInfeasibilityAndIndefiniteness) {
  Qp qp;
  Qp::Mat G = Qp::Mat::Identity(2, 2);
  Qp::Vec g = Qp::Vec::Zero(2), x;
  Qp::ConMat Ae(0, 2), Ai(2, 2);
  Qp::ConVec be(0), bi(2);
  Ai << 1, 0, -1, 0;  // x0 >= 1 and x0 <= -1
  bi << 1, 1;
  EXPECT_EQ(qp.solve(G, g, Ae, be, Ai, bi, x), Qp::Status::infeasible);
  G(1, 1) = -1;
  EXPECT_EQ(qp.solve(G, g, Ae, be, Ai, bi, x), Qp::Status::not_convex);
}

TEST(Qp, AllocatesNothingPerSolve) {
  std::mt19937 rng(3);
  const Problem p = random_problem(rng, 41, 6, 80);
  Qp qp;
  Qp::Vec x;
  qp.solve(p.G, p.g, p.Ae, p.be, p.Ai, p.bi, x);
  const long before = g_allocs.load();
  for (int k = 0; k < 100; ++k) ASSERT_EQ(qp.solve(p.G, p.g, p.Ae, p.be, p.Ai, p.bi, x), Qp::Status::optimal);
  EXPECT_EQ(g_allocs.load() - before, 0);
}
