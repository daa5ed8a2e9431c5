// Contact wrench estimation (ch. 3) against RNEA with the true external wrenches, and the cone
// prior against brute force and the pseudoinverse.
#include <gtest/gtest.h>

#include <random>

#include "robots.hpp"
#include "skinwbc/estimation/contact_wrench.hpp"
#include "skinwbc/estimation/ft_compensation.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::estimation;

namespace {
struct Arm {
  model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  model::Data d{m};
  int sensor = m.frame_id("r_upper_arm_ft"), forearm = m.frame_id("r_forearm");
  int body = m.frames[static_cast<std::size_t>(forearm)].body;
  std::vector<Vector6> fext = std::vector<Vector6>(static_cast<std::size_t>(m.nbodies() + 1), Vector6::Zero());
  // The sensor in the forearm body frame, and a random moving state.
  model::SE3 sensor_in_body(const Eigen::VectorXd& q) {
    model::forward_kinematics(m, d, q);
    return model::frame_placement(m, d, forearm).inverse() * model::frame_placement(m, d, sensor);
  }
};

Vector3 rand_dir(std::mt19937& rng) {
  std::normal_distribution<double> N(0, 1);
  return Vector3(N(rng), N(rng), N(rng)).normalized();
}

// The F/T measurement with contacts (body-frame points, sensor-frame wrenches) by RNEA, and the
// external wrench the compensator recovers from it.
Vector6 measured_external(Arm& a, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& acc,
                          const std::vector<ContactPoint>& pts, const std::vector<ContactWrench>& w) {
  const model::SE3 sb = a.sensor_in_body(q);
  joint_torques_with_contacts(a.m, a.d, q, v, acc, a.body, sb, pts, w, a.fext);
  const Vector6 raw = model::frame_transmitted_wrench(a.m, a.d, a.sensor);
  FtCompensator ft(a.m, a.sensor);
  return ft.external(raw, ft.model_wrench(a.d, q, v, acc));
}
}  // namespace

TEST(ContactWrench, OneContactIsExactForEveryContactType) {
  Arm a;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = a.m.neutral(), v(a.m.nv), acc(a.m.nv);
    for (int i = 0; i < a.m.nv; ++i) q[i] = U(rng), v[i] = 2 * U(rng), acc[i] = 5 * U(rng);  // moving: inertia matters
    const model::SE3 sb = a.sensor_in_body(q);
    for (ContactType type : {ContactType::wrench, ContactType::force, ContactType::force_module}) {
      ContactPoint c;
      c.p = sb.inverse().act(Vector3(0.03 * U(rng), 0.03 * U(rng), -0.19 * (U(rng) + 1) / 2));  // on the forearm, sensor frame
      c.type = type;
      ContactWrench truth{10 * rand_dir(rng), type == ContactType::wrench ? Vector3(0.3 * rand_dir(rng)) : Vector3::Zero()};
      c.inward = truth.force.normalized();
      const Vector6 w = measured_external(a, q, v, acc, {c}, {truth});
      ContactWrenchEstimator est;
      ContactWrench out[1];
      ASSERT_TRUE(est.estimate(w, std::span(&c, 1), out));
      EXPECT_LT((out[0].force - truth.force).norm(), 1e-6);
      EXPECT_LT((out[0].moment - truth.moment).norm(), 1e-6);
      EXPECT_EQ(est.rank(), type == ContactType::wrench ? 6 : type == ContactType::force ? 3 : 1);
    }
  }
}

TEST(ContactWrench, TorquesAndInternalWrenchesMatchRneaWithTheTrueContact) {
  Arm a;
  Eigen::VectorXd q = a.m.neutral(), v = Eigen::VectorXd::Constant(a.m.nv, 0.3), acc = Eigen::VectorXd::Constant(a.m.nv, -0.5);
  const model::SE3 sb = a.sensor_in_body(q);
  ContactPoint c;
  c.p = sb.inverse().act(Vector3(0.032, 0, -0.1));
  c.type = ContactType::wrench;
  const ContactWrench truth{{-4, 1, 0.5}, {0.01, 0, 0.02}};
  const Vector6 w = measured_external(a, q, v, acc, {c}, {truth});
  joint_torques_with_contacts(a.m, a.d, q, v, acc, a.body, sb, std::span(&c, 1), std::span(&truth, 1), a.fext);
  const Eigen::VectorXd tau_true = a.d.tau;
  const std::vector<Vector6> f_true = a.d.f;
  ContactWrenchEstimator est;
  ContactWrench out[1];
  ASSERT_TRUE(est.estimate(w, std::span(&c, 1), out));
  joint_torques_with_contacts(a.m, a.d, q, v, acc, a.body, sb, std::span(&c, 1), out, a.fext);
  EXPECT_LT((a.d.tau - tau_true).norm(), 1e-9);
  for (std::size_t i = 0; i < f_true.size(); ++i) EXPECT_LT((a.d.f[i] - f_true[i]).norm(), 1e-9) << i;
}

TEST(ContactWrench, TwoPureForcesAreMinNormWithTheThesisErrorSpread) {
  // §3.3: two pure forces give rank 5 for 6 unknowns; for forces of norm uniform in [0, K] the
  // error norm has a standard deviation of about K/4.
  Arm a;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(0, 1);
  const double K = 10;
  Eigen::VectorXd q = a.m.neutral(), zero = Eigen::VectorXd::Zero(a.m.nv);
  const model::SE3 sb = a.sensor_in_body(q);
  double sq = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    std::vector<ContactPoint> c(2);
    std::vector<ContactWrench> truth(2);
    for (int k = 0; k < 2; ++k) {
      const double th = 2 * M_PI * U(rng);
      c[static_cast<std::size_t>(k)].p = sb.inverse().act(Vector3(0.032 * std::cos(th), 0.032 * std::sin(th), -0.19 * U(rng)));
      truth[static_cast<std::size_t>(k)].force = K * U(rng) * rand_dir(rng);
    }
    const Vector6 w = measured_external(a, q, zero, zero, c, truth);
    ContactWrenchEstimator est;
    ContactWrench out[2];
    ASSERT_TRUE(est.estimate(w, c, out));
    EXPECT_EQ(est.rank(), 5);
    EXPECT_LT(est.residual(), 1e-9);  // it explains the measurement exactly
    for (int k = 0; k < 2; ++k) sq += (out[k].force - truth[static_cast<std::size_t>(k)].force).squaredNorm() / 2;
  }
  const double sigma = std::sqrt(sq / trials);
  std::printf("  two pure forces, |f| uniform in [0, %.0f] N: error std %.2f N (thesis: about K/4 = %.2f N)\n", K, sigma, K / 4);
  EXPECT_GT(sigma, K / 8);
  EXPECT_LT(sigma, K / 2);
}

TEST(ContactWrench, ConePriorBeatsThePseudoinverseForTwoToFourPushingContacts) {
  Arm a;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(0, 1);
  Eigen::VectorXd q = a.m.neutral(), zero = Eigen::VectorXd::Zero(a.m.nv);
  const model::SE3 sb = a.sensor_in_body(q);
  WrenchEstimatorOptions o;
  for (int n = 2; n <= 4; ++n) {
    double e_pinv = 0, e_cone = 0;
    const int trials = 300;
    for (int t = 0; t < trials; ++t) {
      std::vector<ContactPoint> c(static_cast<std::size_t>(n));
      std::vector<ContactWrench> truth(static_cast<std::size_t>(n));
      for (std::size_t k = 0; k < c.size(); ++k) {
        const double th = -1.2 + 2.4 * U(rng);  // the skin side of the forearm
        const Vector3 nb(std::cos(th), std::sin(th), 0);
        c[k].p = sb.inverse().act(Vector3(0.032 * nb.x(), 0.032 * nb.y(), -0.03 - 0.15 * U(rng)));
        c[k].inward = -(sb.R.transpose() * nb);
        // A pushing force within 0.8 x the cone's half angle of the inward normal.
        const Vector3 t1 = c[k].inward.unitOrthogonal(), t2 = c[k].inward.cross(t1);
        const double tilt = 0.8 * o.cone_half_angle * U(rng), az = 2 * M_PI * U(rng);
        truth[k].force = (1 + 9 * U(rng)) * (std::cos(tilt) * c[k].inward + std::sin(tilt) * (std::cos(az) * t1 + std::sin(az) * t2));
      }
      const Vector6 w = measured_external(a, q, zero, zero, c, truth);
      ContactWrenchEstimator est(o);
      std::vector<ContactWrench> p(c.size()), k(c.size());
      ASSERT_TRUE(est.estimate(w, c, p, WrenchSolver::pseudoinverse));
      ASSERT_TRUE(est.estimate(w, c, k, WrenchSolver::cone));
      for (std::size_t i = 0; i < c.size(); ++i) {
        e_pinv += (p[i].force - truth[i].force).norm() / (n * trials);
        e_cone += (k[i].force - truth[i].force).norm() / (n * trials);
        EXPECT_GE(k[i].force.dot(c[i].inward), -1e-9);  // pushing only
      }
    }
    std::printf("  %d contacts: mean force error pseudoinverse %.2f N, cone %.2f N\n", n, e_pinv, e_cone);
    EXPECT_LT(e_cone, 0.8 * e_pinv);
  }
}

TEST(ContactWrench, ConeSolutionIsTheBruteForceOptimum) {
  // One contact, 8 edges: every passive set solved exactly, the best feasible one kept.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  WrenchEstimatorOptions o;
  o.cone_regularisation = 0;
  for (int t = 0; t < 100; ++t) {
    ContactPoint c;
    c.p = Vector3(0.1 * U(rng), 0.1 * U(rng), 0.1 * U(rng));
    c.inward = rand_dir(rng);
    Vector6 b;
    for (int i = 0; i < 6; ++i) b[i] = 5 * U(rng);
    ContactWrenchEstimator est(o);
    ContactWrench out[1];
    ASSERT_TRUE(est.estimate(b, std::span(&c, 1), out, WrenchSolver::cone));
    const double got = est.residual();
    // Brute force over the same edges.
    Eigen::Matrix<double, 6, 8> A;
    const Vector3 t1 = c.inward.unitOrthogonal(), t2 = c.inward.cross(t1);
    for (int k = 0; k < 8; ++k) {
      const double ph = 2 * M_PI * k / 8;
      const Vector3 d = std::cos(o.cone_half_angle) * c.inward + std::sin(o.cone_half_angle) * (std::cos(ph) * t1 + std::sin(ph) * t2);
      A.col(k) << d, c.p.cross(d);
    }
    double best = b.norm();
    for (int mask = 1; mask < 256; ++mask) {
      Eigen::MatrixXd As(6, __builtin_popcount(mask));
      for (int k = 0, j = 0; k < 8; ++k)
        if (mask & (1 << k)) As.col(j++) = A.col(k);
      const Eigen::VectorXd x = As.colPivHouseholderQr().solve(b);
      if ((x.array() >= -1e-12).all()) best = std::min(best, (As * x - b).norm());
    }
    EXPECT_NEAR(got, best, 1e-7 * (1 + best));
  }
}

TEST(ContactWrench, BadInputIsRejected) {
  ContactWrenchEstimator est;
  ContactWrench out[ContactWrenchEstimator::kMaxContacts + 1];
  std::vector<ContactPoint> none, many(ContactWrenchEstimator::kMaxContacts + 1);
  EXPECT_FALSE(est.estimate(Vector6::Zero(), none, out));
  EXPECT_FALSE(est.estimate(Vector6::Zero(), many, out));
  ContactPoint c;
  Vector6 nan = Vector6::Zero();
  nan[2] = std::nan("");
  EXPECT_FALSE(est.estimate(nan, std::span(&c, 1), out));
  c.p.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(est.estimate(Vector6::Zero(), std::span(&c, 1), out));
}

TEST(ContactWrench, PickContactTypesAsIcubDoes) {
  std::vector<ContactPoint> one(1), three(3);
  pick_contact_types(one);
  pick_contact_types(three);
  EXPECT_EQ(one[0].type, ContactType::wrench);
  for (const auto& c : three) EXPECT_EQ(c.type, ContactType::force);
}
