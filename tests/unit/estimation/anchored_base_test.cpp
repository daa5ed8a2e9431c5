// AnchoredBase (leg odometry): from the joints alone, the base that puts the anchor sole at its
// known placement, at rest. Oracle: a random floating state whose velocity is projected onto the
// null space of the sole's Jacobian by a general pseudoinverse; the estimate must be that state.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <random>

#include "../count_allocations.hpp"
#include "robots.hpp"
#include "skinwbc/estimation/anchored_base.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;

TEST(AnchoredBase, RecoversTheBaseOfARandomStateWhoseSoleIsAtRest) {
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"), uo);
  model::Data d(m);
  const int sole = m.frame_id("l_sole");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    model::VectorX q = m.neutral();
    q.head<3>() << U(rng), U(rng), 0.5 + U(rng);
    const Eigen::Quaterniond o = Eigen::Quaterniond(Eigen::Vector4d(U(rng), U(rng), U(rng), U(rng))).normalized();
    q.segment<4>(3) << o.x(), o.y(), o.z(), o.w();
    for (int i = 7; i < m.nq; ++i) q[i] = 0.8 * U(rng);
    model::forward_kinematics(m, d, q);
    const model::SE3 oMa = model::frame_placement(m, d, sole);
    const Eigen::MatrixXd J = model::frame_jacobian(m, d, sole, model::ReferenceFrame::local_world_aligned);
    const Eigen::VectorXd v_rand = Eigen::VectorXd::NullaryExpr(m.nv, [&] { return U(rng); });
    const Eigen::MatrixXd Jp = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(J).pseudoInverse();
    const Eigen::VectorXd v = v_rand - Jp * (J * v_rand);  // the sole at rest
    ASSERT_LT((J * v).norm(), 1e-9);

    estimation::AnchoredBase base(m, sole, oMa);
    model::VectorX qe = model::VectorX::Zero(m.nq), ve = model::VectorX::Zero(m.nv);
    base.estimate(q.tail(m.nv - 6), v.tail(m.nv - 6), qe, ve);
    EXPECT_LT((qe.head<3>() - q.head<3>()).norm(), 1e-9) << trial;
    const Eigen::Quaterniond oe(qe[6], qe[3], qe[4], qe[5]);
    EXPECT_LT(oe.angularDistance(o), 1e-9) << trial;
    EXPECT_EQ(qe.tail(m.nv - 6), q.tail(m.nv - 6));
    EXPECT_LT((ve - v).norm(), 1e-8) << trial;
    model::forward_kinematics(m, d, qe);  // and the sole is where it was said to be
    EXPECT_LT((model::frame_placement(m, d, sole).p - oMa.p).norm(), 1e-9);
  }
}

TEST(AnchoredBase, EstimatesWithoutAllocating) {
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"), uo);
  estimation::AnchoredBase base(m, m.frame_id("r_sole"), model::SE3::identity());
  const model::VectorX qj = model::VectorX::Constant(m.nv - 6, 0.1), vj = model::VectorX::Constant(m.nv - 6, 0.2);
  model::VectorX q = model::VectorX::Zero(m.nq), v = model::VectorX::Zero(m.nv);
  base.estimate(qj, vj, q, v);
  const long before = g_allocs.load();
  for (int k = 0; k < 1000; ++k) base.estimate(qj, vj, q, v);
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_TRUE(q.allFinite() && v.allFinite());
}
