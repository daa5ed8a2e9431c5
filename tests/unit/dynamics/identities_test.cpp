// Identities that need no oracle: M a + h = RNEA(q, v, a); external wrenches enter as -J^T f;
// J̇q̇ and the COM Jacobian against finite differences.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <limits>
#include <random>

#include "robots.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

namespace {
Model humanoid(bool floating) {
  std::string u = read_text(robot_path("humanoid23"));
  if (floating) u = floating_variant(u, "pelvis");
  return model_from_urdf_string(u);
}

VectorX random_q(const Model& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  VectorX q(m.nq);
  for (int k = 0; k < m.nq; ++k) q[k] = U(rng);
  if (m.floating()) q.segment<4>(3).normalize();
  return q;
}
VectorX random_v(int n, std::mt19937_64& rng, double s = 1) {
  std::uniform_real_distribution<double> U(-s, s);
  VectorX v(n);
  for (int k = 0; k < n; ++k) v[k] = U(rng);
  return v;
}
// q (+) v dt for our conventions (free-flyer velocity in the base frame).
VectorX integrate(const Model& m, const VectorX& q, const VectorX& v, double dt) {
  VectorX r = q;
  int iv = 0;
  for (int i = 1; i <= m.nbodies(); ++i) {
    const Joint& j = m.joints[static_cast<std::size_t>(i)];
    if (j.type == JointType::free_flyer) {
      const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
      r.segment<3>(0) = q.segment<3>(0) + quat.toRotationMatrix() * v.segment<3>(0) * dt;
      const Vector3 w = v.segment<3>(3) * dt;
      Eigen::Quaterniond dq(Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? Vector3(w.normalized()) : Vector3::UnitX()));
      const Eigen::Quaterniond qn = (quat * dq).normalized();
      r.segment<4>(3) << qn.x(), qn.y(), qn.z(), qn.w();
    } else {
      r[j.idx_q] = q[j.idx_q] + v[j.idx_v] * dt;
    }
    iv += j.nv;
  }
  return r;
}

class Identities : public ::testing::TestWithParam<bool> {};
}  // namespace

TEST_P(Identities, MassMatrixTimesAccelerationPlusBiasIsRnea) {
  const Model m = humanoid(GetParam());
  Data d(m);
  std::mt19937_64 rng(1);
  for (int t = 0; t < 100; ++t) {
    const VectorX q = random_q(m, rng), v = random_v(m.nv, rng), a = random_v(m.nv, rng, 5);
    const VectorX h = nonlinear_effects(m, d, q, v);
    const MatrixX M = crba(m, d, q);
    const VectorX tau = rnea(m, d, q, v, a);
    EXPECT_LE((M * a + h - tau).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(M).eigenvalues().minCoeff(), 0.0);
    // gravity alone
    const VectorX g = gravity_torques(m, d, q);
    EXPECT_LE((g - rnea(m, d, q, VectorX::Zero(m.nv), VectorX::Zero(m.nv))).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// rnea_at_kinematics on forward_kinematics' placements and velocities is rnea, to rounding (with
// the frame quantities between, as FloatingTsid reads them); on another q's it is not. Not bit
// for bit: the two forward passes are separate instantiations, and GCC contracts a * b + c into
// FMAs in each as it sees fit (measured: 1 ulp of max(1, |tau|); the bound is 3 ulp).
TEST_P(Identities, RneaAtTheKinematicsIsRnea) {
  const Model m = humanoid(GetParam());
  Data d(m), e(m);
  std::mt19937_64 rng(3);
  const int f = m.frame_id("r_hand");
  double worst = 0;
  for (int t = 0; t < 50; ++t) {
    const VectorX q = random_q(m, rng), v = random_v(m.nv, rng), a = random_v(m.nv, rng, 5);
    const VectorX tau = rnea(m, e, q, v, a);
    forward_kinematics(m, d, q, v, d.zero);
    frame_jacobian(m, d, f, ReferenceFrame::local_world_aligned);
    frame_classical_acceleration(m, d, f, ReferenceFrame::local_world_aligned);
    com_jacobian(m, d);
    const double scale = std::max(1.0, tau.cwiseAbs().maxCoeff()), err = (rnea_at_kinematics(m, d, q, v, a) - tau).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, err);
    EXPECT_LE(err, 3 * std::numeric_limits<double>::epsilon()) << "sample " << t;
  }
  std::printf("rnea_at_kinematics - rnea: at most %.2g of max(1, |tau|) (%.1f ulp)\n", worst, worst / std::numeric_limits<double>::epsilon());
  const VectorX q = random_q(m, rng), v = random_v(m.nv, rng), a = random_v(m.nv, rng, 5);
  forward_kinematics(m, d, random_q(m, rng), v, d.zero);  // another posture's placements
  EXPECT_GT((rnea_at_kinematics(m, d, q, v, a) - rnea(m, e, q, v, a)).cwiseAbs().maxCoeff(), 1e-3);
}

TEST_P(Identities, ExternalWrenchesEnterAsMinusJacobianTranspose) {
  const Model m = humanoid(GetParam());
  Data d(m);
  std::mt19937_64 rng(2);
  const int hand = m.frame_id("r_forearm");
  const int body = m.frames[static_cast<std::size_t>(hand)].body;
  for (int t = 0; t < 50; ++t) {
    const VectorX q = random_q(m, rng), v = random_v(m.nv, rng), a = random_v(m.nv, rng);
    std::vector<Vector6> fext(static_cast<std::size_t>(m.nbodies() + 1), Vector6::Zero());
    const Vector6 w = random_v(6, rng, 10);
    fext[static_cast<std::size_t>(body)] = w;
    const VectorX tau_free = rnea(m, d, q, v, a);
    const VectorX tau_ext = rnea(m, d, q, v, a, fext);
    forward_kinematics(m, d, q);
    const Matrix6X J = frame_jacobian(m, d, hand, ReferenceFrame::local);  // the frame is the body frame
    EXPECT_LE((tau_ext - (tau_free - J.transpose() * w)).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST_P(Identities, JdotQdotMatchesFiniteDifferences) {
  const Model m = humanoid(GetParam());
  Data d(m);
  std::mt19937_64 rng(3);
  const double dt = 1e-6;
  for (const char* name : {"r_hand", "l_sole", "neck_base", "r_forearm_skin"}) {
    const int f = m.frame_id(name);
    for (int t = 0; t < 20; ++t) {
      const VectorX q = random_q(m, rng), v = random_v(m.nv, rng);
      forward_kinematics(m, d, q, v, VectorX::Zero(m.nv));
      const Vector6 drift = frame_classical_acceleration(m, d, f, ReferenceFrame::local_world_aligned);
      forward_kinematics(m, d, integrate(m, q, v, dt));
      const Matrix6X Jp = frame_jacobian(m, d, f, ReferenceFrame::local_world_aligned);
      forward_kinematics(m, d, integrate(m, q, v, -dt));
      const Matrix6X Jm = frame_jacobian(m, d, f, ReferenceFrame::local_world_aligned);
      const Vector6 fd = (Jp - Jm) / (2 * dt) * v;
      EXPECT_LE((drift - fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fd.norm())) << name;
    }
  }
}

TEST_P(Identities, ComJacobianMatchesFiniteDifferences) {
  const Model m = humanoid(GetParam());
  Data d(m);
  std::mt19937_64 rng(4);
  const double dt = 1e-6;
  for (int t = 0; t < 50; ++t) {
    const VectorX q = random_q(m, rng), v = random_v(m.nv, rng);
    forward_kinematics(m, d, q);
    const Matrix3X Jc = com_jacobian(m, d);
    forward_kinematics(m, d, integrate(m, q, v, dt));
    const Vector3 cp = center_of_mass(m, d);
    forward_kinematics(m, d, integrate(m, q, v, -dt));
    const Vector3 cm = center_of_mass(m, d);
    EXPECT_LE((Jc * v - (cp - cm) / (2 * dt)).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(FloatingBase, BlocksAreTheTopRowsOfM) {
  const Model m = humanoid(true);
  Data d(m);
  std::mt19937_64 rng(5);
  const VectorX q = random_q(m, rng);
  crba(m, d, q);
  // M_b is the locked-robot inertia: its mass block equals the total mass times identity.
  EXPECT_NEAR((mass_matrix_base(d).topLeftCorner<3, 3>() - m.total_mass() * Matrix3::Identity()).norm(), 0, 1e-10);
  EXPECT_EQ(mass_matrix_base_joints(d).cols(), m.nv - 6);
  EXPECT_LE((mass_matrix_base_joints(d) - d.M.block(0, 6, 6, m.nv - 6)).norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Humanoid, Identities, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? std::string("floating") : std::string("fixed"); });
