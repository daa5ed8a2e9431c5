// Chapter 5's controllers: soundness, optimality (Fig. 5.1), TSID against a direct lexicographic
// least-squares solve, the reference filter against its closed form, Table 5.3 and Fig. 5.4 in
// short runs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "robots.hpp"
#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/control/trajectory.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests

namespace {
const model::Model& humanoid() {
  static const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  return m;
}
// The accelerations τ produces: q̈ = M^-1 (τ - h).
model::VectorX forward_dynamics(const model::Model& m, const model::VectorX& q, const model::VectorX& v, const model::VectorX& tau) {
  model::Data d(m);
  const model::MatrixX M = model::crba(m, d, q);
  const model::VectorX h = model::nonlinear_effects(m, d, q, v);
  return M.ldlt().solve(tau - h);
}
// Three tasks at priorities 3, 2, 1, and the posture.
void stack(TaskSet& tasks, Task& a, Task& b, Task& c, PostureTask& p) {
  tasks.add(a, 3), tasks.add(b, 2), tasks.add(c, 1);
  tasks.set_posture(p);
}
// A random state (q within ±0.8 rad) and posture reference.
template <class Rng, class Dist>
void random_state(const model::Model& m, Rng& rng, Dist& U, model::VectorX& q, model::VectorX& v, PostureTask& p) {
  q = m.neutral(), v.resize(m.nv);
  for (int i = 0; i < m.nv; ++i) q[i] = 0.8 * U(rng), v[i] = U(rng), p.q_r[i] = U(rng);
}
// A task's achieved acceleration J q̈ + J̇ q̇ (after tasks.update).
TaskVector achieved(const Task& t, const model::VectorX& qdd) { return t.J * qdd + t.drift; }
}  // namespace

TEST(Fig51, CompatibleLowerTaskIsExactUnderTsidAndWbcfNotUnderUf) {
  // The 2-DoF arm: task 2 (higher) the tip's x acceleration, task 1 its z acceleration; compatible.
  const model::Model m = model::model_from_urdf_file(robot_path("planar2"));
  model::Data d(m);
  const int tip = m.frame_id("tip");
  model::VectorX q(2), v = model::VectorX::Zero(2);
  q << 0.4, 0.9;
  FrameTask t2("x", m, tip, {true, false, false, false, false, false}), t1("z", m, tip, {false, false, true, false, false, false});
  for (auto* t : {&t2, &t1}) t->kp = t->kd = 0;
  t2.a_r = Vector3(1.0, 0, 0);
  t1.a_r = Vector3(0, 0, -2.0);
  TaskSet tasks;
  tasks.add(t2, 2);
  tasks.add(t1, 1);
  const RobotState s{q, v};
  Tsid tsid;
  Wbcf wbcf;
  tsid.damping = wbcf.damping = 0;
  for (TaskSolver* solver : std::initializer_list<TaskSolver*>{&tsid, &wbcf}) {
    const model::VectorX qdd = forward_dynamics(m, q, v, solver->solve(m, d, s, tasks));
    EXPECT_NEAR(achieved(t2, qdd)[0], 1.0, 1e-9) << solver->name();
    EXPECT_NEAR(achieved(t1, qdd)[0], -2.0, 1e-9) << solver->name();
  }
  // With the thesis's damping the error stays tiny.
  Tsid damped;
  EXPECT_NEAR(achieved(t1, forward_dynamics(m, q, v, damped.solve(m, d, s, tasks)))[0], -2.0, 1e-3);
  for (double w : {0.1, 0.5, 1.0, 1.5, 10.0}) {
    UnifiedFramework uf;
    uf.damping = 0;
    uf.weight = DofVector::Ones(2);
    uf.weight[0] = w;
    const model::VectorX qdd = forward_dynamics(m, q, v, uf.solve(m, d, s, tasks));
    EXPECT_NEAR(achieved(t2, qdd)[0], 1.0, 1e-9) << "w " << w;           // sound
    EXPECT_GT(std::abs(achieved(t1, qdd)[0] + 2.0), 0.05) << "w " << w;  // not optimal
  }
}

TEST(Soundness, LowerTasksNeverChangeHigherTaskAccelerations) {
  const auto& m = humanoid();
  model::Data d(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  FrameTask a("r_hand", m, m.frame_id("r_hand"), {true, true, true, true, false, false});
  FrameTask b("l_hand", m, m.frame_id("l_hand"));
  ComTask c("com", m, {true, true, false});
  PostureTask p(m);
  TaskSet tasks;
  stack(tasks, a, b, c, p);
  Tsid tsid;
  UnifiedFramework uf;
  Wbcf wbcf;
  for (int trial = 0; trial < 10; ++trial) {
    model::VectorX q = m.neutral(), v(m.nv);
    for (int i = 0; i < m.nv; ++i) q[i] = 0.8 * U(rng), v[i] = U(rng);
    const RobotState s{q, v};
    a.set_reference(Vector3(U(rng), U(rng), U(rng)));
    for (TaskSolver* solver : std::initializer_list<TaskSolver*>{&tsid, &uf, &wbcf}) {
      b.set_reference(Vector3(U(rng), U(rng), U(rng)));
      c.p_r = Vector3(U(rng), U(rng), U(rng));
      const model::VectorX q1 = forward_dynamics(m, q, v, solver->solve(m, d, s, tasks));
      const TaskVector a1 = achieved(a, q1), b1 = achieved(b, q1);
      // Other lower references and another posture.
      c.p_r = Vector3(U(rng), U(rng), U(rng));
      for (int i = 0; i < m.nv; ++i) p.q_r[i] = U(rng);
      const model::VectorX q2 = forward_dynamics(m, q, v, solver->solve(m, d, s, tasks));
      EXPECT_LT((achieved(a, q2) - a1).norm(), 1e-7 * (1 + a1.norm())) << solver->name();
      EXPECT_LT((achieved(b, q2) - b1).norm(), 1e-7 * (1 + b1.norm())) << solver->name();
      p.q_r = m.neutral();
    }
  }
}

TEST(Tsid, EqualsTheDirectLexicographicLeastSquaresSolve) {
  const auto& m = humanoid();
  model::Data d(m);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(-1, 1);
  FrameTask a("r_hand", m, m.frame_id("r_hand")), b("l_hand", m, m.frame_id("l_hand"), {true, true, true, false, true, true});
  FrameTask c("neck", m, m.frame_id("neck_base"), {true, true, true, true, true, true});  // conflicts: least squares
  PostureTask p(m);
  TaskSet tasks;
  stack(tasks, a, b, c, p);
  Tsid tsid;
  tsid.damping = 0;
  for (int trial = 0; trial < 10; ++trial) {
    model::VectorX q, v;
    random_state(m, rng, U, q, v, p);
    a.set_reference(Vector3(U(rng), U(rng), U(rng)));
    b.set_reference(Vector3(U(rng), U(rng), U(rng)));
    c.set_reference(Vector3(U(rng), U(rng), U(rng)));
    const RobotState s{q, v};
    tsid.solve(m, d, s, tasks);
    // Direct: at each level the least-squares solution within the higher levels' solution set,
    // by an explicit null-space basis; the posture last.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m.nv);
    Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(m.nv, m.nv);
    for (auto& L : tasks.levels()) {
      const Eigen::MatrixXd A = L.J * Z;
      const Eigen::VectorXd r = L.xdd - L.drift - L.J * x;
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
      svd.setThreshold(1e-6);  // as Pinv: eigenvalues of A A^T below 1e-12 of the largest
      x += Z * svd.solve(r);
      const int rank = static_cast<int>(svd.rank());
      Z = Eigen::MatrixXd(Z * svd.matrixV().rightCols(A.cols() - rank));
    }
    const Eigen::VectorXd q0 = p.desired(s);
    x += Z * (Z.transpose() * Z).ldlt().solve(Z.transpose() * (q0 - x));
    EXPECT_LT((tsid.qdd() - x).norm(), 1e-8 * (1 + x.norm()));
  }
}

TEST(UnifiedFramework, EqualsEachTaskSolvedAloneThenProjectedDirectly) {
  // (5.16) by explicit least squares: q̈_i = argmin-norm |J_i q̈ - r_i| (SVD), projected onto the
  // null space of the stacked higher tasks (an explicit orthonormal basis), summed; posture last.
  const auto& m = humanoid();
  model::Data d(m);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(-1, 1);
  FrameTask a("r_hand", m, m.frame_id("r_hand")), b("l_hand", m, m.frame_id("l_hand"));
  ComTask c("com", m, {true, true, false});
  PostureTask p(m);
  TaskSet tasks;
  stack(tasks, a, b, c, p);
  UnifiedFramework uf;
  uf.damping = 0;
  for (int trial = 0; trial < 10; ++trial) {
    model::VectorX q, v;
    random_state(m, rng, U, q, v, p);
    a.set_reference(Vector3(U(rng), U(rng), U(rng)));
    b.set_reference(Vector3(U(rng), U(rng), U(rng)));
    const RobotState s{q, v};
    uf.solve(m, d, s, tasks);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m.nv);
    Eigen::MatrixXd stacked(0, m.nv);
    auto null_basis = [&](const Eigen::MatrixXd& A) {
      if (A.rows() == 0) return Eigen::MatrixXd(Eigen::MatrixXd::Identity(m.nv, m.nv));
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
      svd.setThreshold(1e-6);
      return Eigen::MatrixXd(svd.matrixV().rightCols(m.nv - svd.rank()));
    };
    for (auto& L : tasks.levels()) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(L.J), Eigen::ComputeFullU | Eigen::ComputeFullV);
      svd.setThreshold(1e-6);
      const Eigen::VectorXd alone = svd.solve(Eigen::VectorXd(L.xdd - L.drift));
      const Eigen::MatrixXd Z = null_basis(stacked);
      x += Z * Z.transpose() * alone;
      Eigen::MatrixXd grown(stacked.rows() + L.J.rows(), m.nv);
      grown << stacked, Eigen::MatrixXd(L.J);
      stacked = grown;
    }
    const Eigen::MatrixXd Z = null_basis(stacked);
    x += Z * Z.transpose() * Eigen::VectorXd(p.desired(s));
    EXPECT_LT((Eigen::VectorXd(uf.qdd()) - x).norm(), 1e-8 * (1 + x.norm()));
  }
}

TEST(MinJerkFilter, MatchesTheTriplePoleClosedForm) {
  const double T = 1.0, dt = 1e-3, p = 5.35 / T;
  MinJerkFilter<1> f(T, dt);
  f.reset(Eigen::Matrix<double, 1, 1>(0.0));
  double half_time = -1;
  for (int k = 1; k <= 4000; ++k) {
    f.step(Eigen::Matrix<double, 1, 1>(1.0));
    const double t = k * dt, pt = p * t;
    const double x = 1 - std::exp(-pt) * (1 + pt + pt * pt / 2);
    ASSERT_NEAR(f.x()[0], x, 1e-9);
    ASSERT_NEAR(f.v()[0], p * std::exp(-pt) * pt * pt / 2, 1e-8);
    if (half_time < 0 && f.x()[0] >= 0.5) half_time = t;
  }
  EXPECT_NEAR(half_time, T / 2, 0.01);  // the minimum-jerk profile's half-way point
  EXPECT_NEAR(f.x()[0], 1.0, 1e-6);
}

TEST(Table53, TsidAndWbcfTrackEveryTaskUfDoesNot) {
  Table53Options o;
  o.arms = stance_for(robot_path("humanoid23")).arms_forward;
  o.duration = 3;
  Tsid tsid;
  UnifiedFramework uf;
  Wbcf wbcf;
  const auto rt = run_table_5_3(humanoid(), tsid, o), ru = run_table_5_3(humanoid(), uf, o), rw = run_table_5_3(humanoid(), wbcf, o);
  for (const auto* r : {&rt, &ru, &rw}) {
    EXPECT_TRUE(r->finite);
    EXPECT_LT(r->err_F_N, 0.1);  // F is the top priority everywhere: sound
  }
  EXPECT_LT(rt.err_T2_mm, 1.0);
  EXPECT_LT(rt.err_T1_mm, 1.0);
  EXPECT_LT(rw.err_T2_mm, 1.0);
  EXPECT_LT(rw.err_T1_mm, 1.0);
  EXPECT_NEAR(rt.err_T2_mm, rw.err_T2_mm, 0.2);  // TSID ≈ WBCF
  EXPECT_GT(ru.err_T1_mm, 10 * rt.err_T1_mm);    // UF: not optimal
  EXPECT_GT(ru.err_T2_mm, 3 * rt.err_T2_mm);
}

TEST(Fig54, SoftForceErrorIsSmallestWithTheTrueStiffness) {
  std::vector<double> err;
  for (double ks : {1e2, 3.16e2, 1e3, 3.16e3, 1e4})
    err.push_back(run_soft_force(humanoid(), stance_for(robot_path("humanoid23")).arms_forward, ks, 2.0).mean_error_N);
  EXPECT_LT(err[2], 0.1);
  EXPECT_GT(err[1], err[2]);
  EXPECT_GT(err[0], err[1]);
  EXPECT_GT(err[3], err[2]);
  EXPECT_GT(err[4], err[3]);
}

TEST(TaskSet, RejectsBadPriorities) {
  const auto& m = humanoid();
  ForceTask f("F", m, m.frame_id("r_hand"), ForceTask::Kind::rigid);
  FrameTask a("a", m, m.frame_id("l_hand"), {true, true, true, true, true, true}), b("b", m, m.frame_id("neck_base"));
  TaskSet t;
  t.add(f, 5);
  EXPECT_THROW(t.add(a, 6), std::invalid_argument);  // above the rigid contact
  EXPECT_THROW(t.add(a, 5), std::invalid_argument);  // beside it
  t.add(a, 4);
  EXPECT_THROW(t.add(b, 4), std::invalid_argument);  // 9 rows in one level
  EXPECT_THROW(FrameTask("none", m, 0, {false, false, false, false, false, false}), std::invalid_argument);
}

// The one reference interface, against the closed forms: a frame's rotation vector is its angle
// about its axis; unmasked axes keep their values; a COM task and a force task take the same call;
// hold_here is where the frame (or the COM) is.
TEST(TaskReference, OneInterfaceForEveryTask) {
  const auto& m = humanoid();
  FrameTask hand("hand", m, m.frame_id("r_hand"), {true, true, true, true, true, true});
  model::Vector6 v;
  v << 0.1, 0.2, 0.3, 0, 0, 0.5;  // 0.5 rad about z
  hand.set_reference(ReferenceField::position, v, {true, false, true, false, false, true});
  EXPECT_EQ(hand.p_r, model::Vector3(0.1, 0, 0.3));  // y unmasked: still 0
  const model::Matrix3 Rz = Eigen::AngleAxisd(0.5, model::Vector3::UnitZ()).toRotationMatrix();
  EXPECT_LT((hand.R_r - Rz).norm(), 1e-15);
  EXPECT_LT((hand.reference(ReferenceField::position) - (model::Vector6() << 0.1, 0, 0.3, 0, 0, 0.5).finished()).norm(), 1e-15);
  hand.set_reference(ReferenceField::velocity, v, {false, true, false, false, false, true});
  EXPECT_EQ(hand.v_r, model::Vector3(0, 0.2, 0));
  EXPECT_EQ(hand.w_r, model::Vector3(0, 0, 0.5));
  hand.set_reference(ReferenceField::position, v, {true, true, true, false, false, false});  // linear only: R_r kept
  EXPECT_LT((hand.R_r - Rz).norm(), 1e-15);

  ComTask com("com", m);
  com.set_reference(ReferenceField::acceleration, v, {true, true, true, true, true, true});
  EXPECT_EQ(com.a_r, model::Vector3(0.1, 0.2, 0.3));
  ForceTask push("push", m, m.frame_id("r_hand"), ForceTask::Kind::soft);
  push.set_reference(ReferenceField::position, v, {false, false, true, false, false, false});
  EXPECT_EQ(push.f_d, model::Vector3(0, 0, 0.3));
  EXPECT_FALSE(push.rigid_contact());
  EXPECT_TRUE(ForceTask("rigid", m, m.frame_id("r_hand"), ForceTask::Kind::rigid).rigid_contact());

  model::Data d(m);
  model::VectorX q = m.neutral();
  q.setConstant(0.2);
  model::forward_kinematics(m, d, q);
  const model::SE3 X = model::frame_placement(m, d, m.frame_id("r_hand"));
  const model::Vector3 c = model::center_of_mass(m, d);
  for (Task* t : std::initializer_list<Task*>{&hand, &com}) t->hold_here(m, d);
  EXPECT_EQ(hand.p_r, X.p);
  EXPECT_EQ(hand.R_r, X.R);
  EXPECT_EQ(hand.v_r, model::Vector3::Zero());
  EXPECT_EQ(com.p_r, c);
}
