// Unconstrained floating-base PFL (§6.2) on the 23-DoF humanoid with a free flyer, for random
// states: each law's τ* against a brute-force solve of the thesis's minimisation problem, written
// with the whole M⁻¹ (a generic equality-constrained least squares by its KKT system), and the
// motion it produces by forward dynamics q̈ = M⁻¹ (Sᵀ τ - h).
#include <gtest/gtest.h>

#include <random>

#include "skinwbc/control/floating.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
model::Model humanoid() {
  model::UrdfOptions o;
  o.floating_base = true;
  return model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/humanoid23.urdf", o);
}

// argmin ||A x - b||² s.t. C x = e (KKT, full-pivot LU).
VectorXd constrained_lsq(const MatrixXd& A, const VectorXd& b, const MatrixXd& C, const VectorXd& e) {
  const int n = static_cast<int>(A.cols()), k = static_cast<int>(C.rows());
  MatrixXd K = MatrixXd::Zero(n + k, n + k);
  K.topLeftCorner(n, n) = A.transpose() * A;
  K.topRightCorner(n, k) = C.transpose();
  K.bottomLeftCorner(k, n) = C;
  VectorXd rhs(n + k);
  rhs << A.transpose() * b, e;
  return K.fullPivLu().solve(rhs).head(n);
}

struct Case {
  VectorXd q, v;
};
Case random_state(const model::Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Case c{m.neutral(), VectorXd::Zero(m.nv)};
  Eigen::Quaterniond r(U(rng), U(rng), U(rng), U(rng));
  r.normalize();
  c.q.segment<3>(0) << U(rng), U(rng), 0.8 + 0.1 * U(rng);
  c.q.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  for (int i = 7; i < m.nq; ++i) c.q[i] = 0.6 * U(rng);
  for (int i = 0; i < m.nv; ++i) c.v[i] = U(rng);
  return c;
}
}  // namespace

class Pfl : public ::testing::Test {
 protected:
  model::Model m = humanoid();
  model::Data d{m};
  control::FloatingBase fb{m};
  std::mt19937 rng{7};
  int n = m.nv - 6;
  // The whole-M quantities of the oracle.
  MatrixXd Minv, S;
  VectorXd h;
  void prepare(const Case& c) {
    fb.update(m, d, c.q, c.v);
    const MatrixXd M = d.M;
    Minv = M.inverse();
    h = fb.h();
    S = MatrixXd::Zero(n, m.nv);
    S.rightCols(n).setIdentity();
  }
  VectorXd forward(const VectorXd& tau) const { return Minv * (S.transpose() * tau - h); }
  // S̄ = [-M_b⁻¹ M_bj; I] (6.5), from the blocks.
  MatrixXd S_bar() const {
    MatrixXd Sb = MatrixXd::Zero(m.nv, n);
    Sb.topRows<6>() = -MatrixXd(fb.Mb()).ldlt().solve(MatrixXd(fb.Mbj()));
    Sb.bottomRows(n).setIdentity();
    return Sb;
  }
};

TEST_F(Pfl, CollocatedIsTheUniqueArgmin) {
  for (int trial = 0; trial < 5; ++trial) {
    const Case c = random_state(m, rng);
    prepare(c);
    const VectorXd qdd_j = VectorXd::Random(n);
    model::Vector6 xb;
    const VectorXd tau = fb.collocated(m, d, c.q, c.v, qdd_j, &xb);
    // min ||S q̈ - q̈_j*|| s.t. the dynamics: A = S M⁻¹ Sᵀ, b = q̈_j* + S M⁻¹ h.
    const VectorXd oracle = (S * Minv * S.transpose()).fullPivLu().solve(qdd_j + S * Minv * h);
    EXPECT_LT((tau - oracle).norm(), 1e-8 * (1 + oracle.norm()));
    const VectorXd qdd = forward(tau);
    EXPECT_LT((qdd.tail(n) - qdd_j).norm(), 1e-8);
    EXPECT_LT((qdd.head<6>() - xb).norm(), 1e-8);  // ẍ_b = -M_b⁻¹ (M_bj q̈_j* + h_b)
  }
}

TEST_F(Pfl, NonCollocatedDrivesTheBaseAndUsesTheNullSpaceAsTheThesisSays) {
  for (int trial = 0; trial < 5; ++trial) {
    const Case c = random_state(m, rng);
    prepare(c);
    // Strong inertial coupling on the humanoid: rank M_bj = 6.
    Eigen::FullPivLU<MatrixXd> lu(MatrixXd(fb.Mbj()));
    ASSERT_EQ(lu.rank(), 6);
    const model::Vector6 xdd_b = model::Vector6::Random();
    const VectorXd tau0 = VectorXd::Random(n) * 5;
    const VectorXd tau = fb.noncollocated(m, d, c.q, c.v, xdd_b, &tau0);
    EXPECT_LT((forward(tau).head<6>() - xdd_b).norm(), 1e-8);
    // (6.10) minimises ||N_j (τ - S̄ᵀ h - τ̃0)|| among the τ that reach ẍ_b*.
    const MatrixXd Nj = S * Minv * S.transpose();
    const MatrixXd Sbar = S_bar();
    const MatrixXd U = MatrixXd::Identity(m.nv, m.nv).topRows<6>();
    const VectorXd oracle = constrained_lsq(Nj, Nj * (Sbar.transpose() * h + tau0), U * Minv * S.transpose(), xdd_b + U * Minv * h);
    EXPECT_LT((tau - oracle).norm(), 1e-6 * (1 + oracle.norm()));
  }
}

TEST_F(Pfl, TaskSpaceReachesTheTaskAndIsClosestToQddj0) {
  const int hand = m.frame_id("r_hand");
  for (int trial = 0; trial < 5; ++trial) {
    const Case c = random_state(m, rng);
    prepare(c);
    model::forward_kinematics(m, d, c.q);
    const MatrixXd J = model::frame_jacobian(m, d, hand, model::ReferenceFrame::local_world_aligned).topRows<3>();
    const VectorXd drift = VectorXd::Random(3), xdd = VectorXd::Random(3) * 2, qdd_j0 = VectorXd::Random(n);
    const VectorXd tau = fb.task_space(m, d, c.q, c.v, J, drift, xdd, &qdd_j0);
    const VectorXd qdd = forward(tau);
    EXPECT_LT((J * qdd + drift - xdd).norm(), 1e-8);
    // Among the τ that reach ẍ*, q̈_j = N_j τ - S M⁻¹ h closest to q̈_j0 (W = I).
    const MatrixXd Nj = S * Minv * S.transpose();
    const VectorXd oracle = constrained_lsq(Nj, qdd_j0 + S * Minv * h, J * Minv * S.transpose(), xdd - drift + J * Minv * h);
    EXPECT_LT((tau - oracle).norm(), 1e-6 * (1 + oracle.norm()));
    // The generalized Jacobian is J S̄.
    const MatrixXd Sbar = S_bar();
    EXPECT_LT((MatrixXd(fb.generalized_jacobian()) - J * Sbar).norm(), 1e-9);
  }
}

// J = S, ẍ* = q̈_j*: task-space PFL is the collocated one (appendix B.5).
TEST_F(Pfl, CollocatedIsTaskSpaceWithJEqualS) {
  const Case c = random_state(m, rng);
  prepare(c);
  MatrixXd J = MatrixXd::Zero(6, m.nv);
  J.block(0, 6, 6, 6).setIdentity();  // the first six joints: a task of at most 6 rows
  const VectorXd qdd_j = VectorXd::Random(n);
  const VectorXd zero = VectorXd::Zero(6);
  const VectorXd tau_c = fb.collocated(m, d, c.q, c.v, qdd_j);
  VectorXd qdd_rest = qdd_j;
  const VectorXd tau_t = fb.task_space(m, d, c.q, c.v, J, zero, qdd_j.head(6), &qdd_rest);
  EXPECT_LT((tau_t - tau_c).norm(), 1e-8 * (1 + tau_c.norm()));
}

// --- constrained (§6.3): both feet in rigid 6D contact ------------------------------------------
namespace {
control::Constraints feet(const model::Model& m, model::Data& d, const VectorXd& q, std::mt19937& rng, bool point_contact = false) {
  model::forward_kinematics(m, d, q);
  control::Constraints c;
  if (point_contact) {
    c.Jc = model::frame_jacobian(m, d, m.frame_id("l_foot"), model::ReferenceFrame::local).topRows<3>();
  } else {
    c.Jc.resize(12, m.nv);
    c.Jc.topRows<6>() = model::frame_jacobian(m, d, m.frame_id("l_foot"), model::ReferenceFrame::local);
    c.Jc.bottomRows<6>() = model::frame_jacobian(m, d, m.frame_id("r_foot"), model::ReferenceFrame::local);
  }
  std::uniform_real_distribution<double> U(-1, 1);
  c.drift = VectorXd::NullaryExpr(c.Jc.rows(), [&] { return U(rng); });
  return c;
}
// The oracle of the constrained dynamics (6.13) with (6.12): [M -J_cᵀ; J_c 0] [q̈; f] = [Sᵀτ - h; -J̇_c q̇].
VectorXd kkt_forward(const MatrixXd& M, const VectorXd& h, const control::Constraints& c, const VectorXd& tau, VectorXd* f = nullptr) {
  const int nv = static_cast<int>(M.rows()), k = static_cast<int>(c.Jc.rows());
  MatrixXd K = MatrixXd::Zero(nv + k, nv + k);
  K.topLeftCorner(nv, nv) = M;
  K.topRightCorner(nv, k) = -c.Jc.transpose();
  K.bottomLeftCorner(k, nv) = c.Jc;
  VectorXd rhs = VectorXd::Zero(nv + k);
  rhs.head(nv) = -h;
  rhs.segment(6, tau.size()) += tau;
  rhs.tail(k) = -c.drift;
  const VectorXd x = K.fullPivLu().solve(rhs);
  if (f) *f = x.tail(k);
  return x.head(nv);
}
}  // namespace

TEST_F(Pfl, ConstrainedDirectDynamicsMatchesTheKktSystem) {
  for (int trial = 0; trial < 3; ++trial) {
    const Case c = random_state(m, rng);
    prepare(c);
    const auto cons = feet(m, d, c.q, rng);
    const VectorXd tau = VectorXd::Random(n) * 10;
    const VectorXd a = control::constrained_forward_dynamics(d.M, h, cons, tau);
    const VectorXd oracle = kkt_forward(d.M, h, cons, tau);
    EXPECT_LT((a - oracle).norm(), 1e-7 * (1 + oracle.norm()));
    EXPECT_LT((cons.Jc * a + cons.drift).norm(), 1e-8);  // the constraints hold
  }
}

TEST_F(Pfl, SufficientlyConstrainedWithTwoFeetNotWithOnePoint) {
  const Case c = random_state(m, rng);
  prepare(c);
  const auto two = control::sufficiently_constrained(feet(m, d, c.q, rng).Jc, n);
  EXPECT_TRUE(two.sufficient);
  EXPECT_EQ(two.needed, n + 6 - 12);
  EXPECT_EQ(two.rank, two.needed);
  const auto point = control::sufficiently_constrained(feet(m, d, c.q, rng, true).Jc, n);
  EXPECT_FALSE(point.sufficient);  // k = 3 < 6: V_2ᵀ Sᵀ is (n + 3) x n
  EXPECT_EQ(point.needed, n + 3);
  EXPECT_LE(point.rank, n);
}

// (6.23): for a sufficiently constrained robot the torques give exactly the constraint-consistent q̈*.
TEST_F(Pfl, ConstrainedJointControlGivesTheDesiredAccelerations) {
  for (int trial = 0; trial < 3; ++trial) {
    const Case c = random_state(m, rng);
    prepare(c);
    const auto cons = feet(m, d, c.q, rng);
    // A constraint-consistent q̈*: (6.25) with no task, a random q̈_0.
    const VectorXd qdd_star = control::constrained_task_accelerations(cons, {}, VectorXd::Random(m.nv));
    ASSERT_LT((cons.Jc * qdd_star + cons.drift).norm(), 1e-9);
    const VectorXd tau = control::constrained_joint_control(m, d, c.q, c.v, cons, qdd_star);
    const VectorXd qdd = kkt_forward(d.M, h, cons, tau);
    EXPECT_LT((qdd - qdd_star).norm(), 1e-7 * (1 + qdd_star.norm()));
  }
}

// (6.26): COM first, then the right hand, then the posture; both tasks are reached exactly (17
// free DoF), the posture takes what is left, and the torques make it so.
TEST_F(Pfl, HierarchyOnTwoFeetReachesEachTask) {
  const Case c = random_state(m, rng);
  prepare(c);
  const auto cons = feet(m, d, c.q, rng);
  model::forward_kinematics(m, d, c.q);
  control::FloatingTask com{model::com_jacobian(m, d), VectorXd::Random(3), VectorXd::Random(3)};
  control::FloatingTask hand{model::frame_jacobian(m, d, m.frame_id("r_hand"), model::ReferenceFrame::local_world_aligned).topRows<3>(),
                             VectorXd::Random(3), VectorXd::Random(3)};
  const VectorXd qdd0 = VectorXd::Random(m.nv);
  const VectorXd qdd_star = control::constrained_task_accelerations(cons, {com, hand}, qdd0);
  EXPECT_LT((cons.Jc * qdd_star + cons.drift).norm(), 1e-8);
  EXPECT_LT((com.J * qdd_star + com.drift - com.xdd).norm(), 1e-8);
  EXPECT_LT((hand.J * qdd_star + hand.drift - hand.xdd).norm(), 1e-8);
  const VectorXd tau = control::constrained_joint_control(m, d, c.q, c.v, cons, qdd_star);
  EXPECT_LT((kkt_forward(d.M, h, cons, tau) - qdd_star).norm(), 1e-7 * (1 + qdd_star.norm()));
  // Brute force for the lowest level: among the q̈ that keep the contacts and reach both tasks,
  // q̈* is the closest to q̈_0.
  MatrixXd C(12 + 6, m.nv);
  C << cons.Jc, com.J, hand.J;
  VectorXd e(18);
  e << -cons.drift, com.xdd - com.drift, hand.xdd - hand.drift;
  const VectorXd oracle = constrained_lsq(MatrixXd::Identity(m.nv, m.nv), qdd0, C, e);
  EXPECT_LT((qdd_star - oracle).norm(), 1e-7 * (1 + oracle.norm()));
}

// (6.29): feet supporting, the right hand on a wall (a 3D point contact) pushing with f*; COM task
// below. The robot with all 15 constraints, by the KKT oracle, must give the hand force f* and
// q̈*.
TEST_F(Pfl, PartialForceControlGivesTheHandForce) {
  for (int trial = 0; trial < 3; ++trial) {
    const Case c = random_state(m, rng);
    prepare(c);
    const auto support = feet(m, d, c.q, rng);
    model::forward_kinematics(m, d, c.q);
    control::Constraints wall;
    wall.Jc = model::frame_jacobian(m, d, m.frame_id("r_hand"), model::ReferenceFrame::local_world_aligned).topRows<3>();
    wall.drift = VectorXd::Random(3);
    const auto cf = control::stack(support, wall);
    ASSERT_TRUE(control::sufficiently_constrained(support.Jc, n).sufficient);
    control::FloatingTask com{model::com_jacobian(m, d), VectorXd::Random(3), VectorXd::Random(3)};
    const VectorXd qdd_star = control::constrained_task_accelerations(cf, {com}, VectorXd::Random(m.nv));
    const VectorXd f_star = (VectorXd(3) << 20, -3, 5).finished();  // N: f in (6.13), the wall on the hand
    const VectorXd tau = control::partial_force_control(m, d, c.q, c.v, support, wall.Jc, f_star, qdd_star);
    VectorXd f;
    const VectorXd qdd = kkt_forward(d.M, h, cf, tau, &f);
    EXPECT_LT((f.tail(3) - f_star).norm(), 1e-6 * (1 + f_star.norm()));
    EXPECT_LT((qdd - qdd_star).norm(), 1e-7 * (1 + qdd_star.norm()));
    EXPECT_LT((com.J * qdd + com.drift - com.xdd).norm(), 1e-7);
  }
}

// (6.27): all the constraint forces controlled. J_c S̄ has full row rank for one foot (6 x n) and
// for two (12 x n), so the KKT oracle with τ* must give f = f*: the argmin of ||f - f*||² is
// reached with zero residual; the q̈_j0 part must not disturb f.
TEST_F(Pfl, CompleteForceControlGivesEveryConstraintForce) {
  for (const bool both : {false, true}) {
    const Case c = random_state(m, rng);
    prepare(c);
    control::Constraints cons = feet(m, d, c.q, rng);
    if (!both) cons.Jc = MatrixXd(cons.Jc.topRows<6>()), cons.drift = VectorXd(cons.drift.head<6>());
    const int k = static_cast<int>(cons.Jc.rows());
    const VectorXd f_star = VectorXd::Random(k) * 50;
    const VectorXd tau = control::complete_force_control(m, d, c.q, c.v, fb, cons, f_star, VectorXd::Random(n));
    VectorXd f;
    const VectorXd qdd = kkt_forward(d.M, h, cons, tau, &f);
    EXPECT_LT((f - f_star).norm(), 1e-6 * (1 + f_star.norm())) << (both ? "two feet" : "one foot");
    EXPECT_LT((cons.Jc * qdd + cons.drift).norm(), 1e-7);
  }
}
