// Chapter 4 (§4.3.1) on the PUMA 560: e_p = [0.1, 0, 0] m, f_d = [0, 10, 0] N, μ_d = [0, 0, 1] N m.
// Pose (rad): q = [0, -0.6, 0.9, 0.3, 0.7, 0.2]. The simulator's stiff spring-damper contact at the
// flange stands for the rigid contact; the analytical predictions come from (4.2) and (4.6)-(4.7).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <sstream>

#include "robots.hpp"
#include "skinwbc/control/contact_force_law.hpp"
#include "skinwbc/control/force_control.hpp"
#include "skinwbc/sim/simulator.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests

namespace {
// The Robotics Toolbox's PUMA, which the thesis simulated, includes the motors' reflected inertia
// Jm G² (Corke: Jm = 200e-6 x 3, 33e-6 x 3 kg m², G = -62.61, 107.8, -53.71, 76.04, 71.92, 76.69);
// our URDF has the links only, so it is added to each link about its joint axis (a massless rotor).
model::Model puma_with_motors() {
  model::Model m = model::model_from_urdf_file(robot_path("puma560"));
  const double Jm[6] = {200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6}, G[6] = {-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686};
  for (int i = 1; i <= 6; ++i) {
    const Vector3 a = m.joints[static_cast<std::size_t>(i)].axis.normalized();
    m.inertias[static_cast<std::size_t>(i)].I += Jm[i - 1] * G[i - 1] * G[i - 1] * a * a.transpose();
  }
  return m;
}
struct Puma {
  model::Model m = puma_with_motors();
  model::Data d{m};
  int flange = m.frame_id("flange");
  model::VectorX q0 = (model::VectorX(6) << 0, -0.6, 0.9, 0.3, 0.7, 0.2).finished();
  Vector3 e_p{0.1, 0, 0};
  Vector6 w_d = (Vector6() << 0, 10, 0, 0, 0, 1).finished();
};

// Runs `seconds` of control at 10 kHz; returns the measured wrench (env on robot) at the end and
// the last commanded torque.
struct ArmRun {
  Vector6 w = Vector6::Zero();
  model::VectorX tau, q, v, qdd;
};
ArmRun run(Puma& p, bool rank6, int rows, double k_p, double seconds, const Vector3& e_p) {
  Simulator sim(p.m, 1e-5);
  sim.reset(p.q0, model::VectorX::Zero(6));
  auto& c = sim.add_contact_here(p.flange);
  // k of §5.6.1, damped near critically for the arm's effective mass (~8 kg with the motors), so
  // that the contact settles within ~50 ms and then behaves as the rigid contact §4.3.1 assumes.
  c.k = 2e5, c.d = 2500;
  if (rank6) c.rot_axes = {true, true, true}, c.k_rot = 2e3, c.d_rot = 30;
  ArmRun r;
  WrenchControlGains g{k_p, 1.0};
  for (int k = 0; k < static_cast<int>(seconds * 1e4); ++k) {  // 10 kHz control
    model::forward_kinematics(p.m, p.d, sim.q());
    const auto J = point_jacobian(p.m, p.d, p.flange, e_p);  // the estimated contact point's
    r.w << -c.force, -c.moment;                              // at the real contact point
    // What the F/T sensor gives, expressed at the estimated point: w̄ = w - [0; e_p x f] (§4.2.2).
    Vector6 w_bar = r.w;
    w_bar.tail<3>() -= e_p.cross(r.w.head<3>());
    r.tau = wrench_control(p.m, p.d, sim.q(), sim.v(), J, rows, p.w_d, w_bar, g);
    sim.advance(r.tau, 1e-4);
  }
  r.w << -c.force, -c.moment;
  r.q = sim.q(), r.v = sim.v(), r.qdd = sim.qdd();
  return r;
}

// (4.2) and the accelerations of (4.1) for a rigid contact of `rows` rows at the flange.
struct Prediction {
  Vector6 w = Vector6::Zero();
  model::VectorX qdd;
};
Prediction rigid_contact(Puma& p, const ArmRun& r, int rows) {
  model::Data d(p.m);
  const model::MatrixX M = model::crba(p.m, d, r.q);
  const model::VectorX h = model::nonlinear_effects(p.m, d, r.q, r.v);
  model::forward_kinematics(p.m, d, r.q, r.v, d.zero);
  const Eigen::MatrixXd Jc = Eigen::MatrixXd(model::frame_jacobian(p.m, d, p.flange, model::ReferenceFrame::local_world_aligned)).topRows(rows);
  const Eigen::VectorXd dJv = model::frame_classical_acceleration(p.m, d, p.flange, model::ReferenceFrame::local_world_aligned).head(rows);
  const Eigen::MatrixXd Minv = M.inverse();
  const Eigen::MatrixXd Lc = (Jc * Minv * Jc.transpose()).inverse();
  Prediction out;
  out.w.head(rows) = Lc * (Jc * Minv * (h - r.tau) - dJv);
  out.qdd = Minv * (r.tau - h + Jc.transpose() * out.w.head(rows));
  return out;
}
}  // namespace

TEST(Chapter4, ExactModelsGiveTheDesiredWrench) {
  Puma p;
  const ArmRun r = run(p, true, 6, 0, 1.0, Vector3::Zero());
  EXPECT_LT((r.w - p.w_d).norm(), 1e-4 * p.w_d.norm());
}

TEST(Chapter4, RankSixFeedforwardPutsTheErrorInTheMomentOnly) {
  // §4.3.1.1: f = [0, 10, 0], μ = [0, 0, 2], no joint acceleration.
  Puma p;
  const ArmRun r = run(p, true, 6, 0, 1.0, p.e_p);
  EXPECT_LT((r.w.head<3>() - Vector3(0, 10, 0)).norm(), 0.02);
  EXPECT_LT((r.w.tail<3>() - Vector3(0, 0, 2)).norm(), 0.01);
  EXPECT_LT(r.qdd.norm(), 0.05);
  // Feedback does not help (4.9): the same wrench for any k_p.
  const ArmRun fb = run(p, true, 6, 1, 1.0, p.e_p);
  EXPECT_LT((fb.w.tail<3>() - Vector3(0, 0, 2)).norm(), 0.02);
}

TEST(Chapter4, RankThreeFeedforwardMatchesTheRigidContactPrediction) {
  // §4.3.1.2: force control only; a part of the error reaches the force, the rest accelerates the
  // arm, as (4.6)-(4.7) predict for the state the arm is in.
  Puma p;
  const ArmRun r = run(p, false, 3, 0, 0.2, p.e_p);
  const Prediction pr = rigid_contact(p, r, 3);
  EXPECT_LT((r.w.head<3>() - pr.w.head<3>()).norm(), 0.02 * pr.w.head<3>().norm());
  EXPECT_GT((r.w.head<3>() - Vector3(0, 10, 0)).norm(), 0.2);  // a real force error
  EXPECT_GT(r.qdd.norm(), 0.1);                                // and joint accelerations
  EXPECT_LT((r.qdd - pr.qdd).norm(), 0.05 * pr.qdd.norm());
  std::printf("  rank 3 feedforward: f = [%.2f %.2f %.2f] N, |q̈| = %.2f rad/s² (thesis, its pose: f_y = 11.66, 3.67)\n", r.w[0], r.w[1], r.w[2],
              r.qdd.norm());
}

TEST(Chapter4, Fig43ForceErrorShrinksAsTheGainGrows) {
  // §4.3.1.4: the force feedback is not corrupted by e_p, so it helps; the simulation follows the
  // rigid-contact wrench (4.2) for the torques (4.8) commands. For reference, the steady state at
  // q̇ = 0: f = (I + k_p B)^-1 (1 + k_p) B f_d, B = J_c^T+ J̄_l^T.
  Puma p;
  double previous = 1e9;
  for (double kp : {0.0, 1.0, 4.0, 16.0}) {
    const ArmRun r = run(p, false, 3, kp, 0.2, p.e_p);
    const Prediction pr = rigid_contact(p, r, 3);
    model::Data d(p.m);
    const model::MatrixX M = model::crba(p.m, d, r.q);
    model::forward_kinematics(p.m, d, r.q);
    const Eigen::MatrixXd J = Eigen::MatrixXd(model::frame_jacobian(p.m, d, p.flange, model::ReferenceFrame::local_world_aligned));
    const Eigen::MatrixXd Jc = J.topRows(3), Jbar = Eigen::MatrixXd(point_jacobian(p.m, d, p.flange, p.e_p)).topRows(3);
    const Eigen::MatrixXd Minv = M.inverse();
    const Eigen::MatrixXd B = (Jc * Minv * Jc.transpose()).inverse() * Jc * Minv * Jbar.transpose();
    const Eigen::Vector3d f_ss = (Eigen::Matrix3d::Identity() + kp * B).inverse() * (1 + kp) * B * Vector3(0, 10, 0);
    const double err = (r.w.head<3>() - Vector3(0, 10, 0)).norm();
    std::printf("  k_p = %4.1f: |f - f_d| = %.3f N (rigid contact %.3f; at rest %.3f), |q̈| = %.2f rad/s²\n", kp, err,
                (pr.w.head<3>() - Vector3(0, 10, 0)).norm(), (f_ss - Vector3(0, 10, 0)).norm(), r.qdd.norm());
    EXPECT_LT((r.w.head<3>() - pr.w.head<3>()).norm(), 0.02 * pr.w.head<3>().norm());
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(Chapter4, ParallelControlTracksTheForceNormAlongTheMeasuredDirection) {
  // (4.10) with the adaptive direction: the flange pressed on a stiff surface (x only) while it
  // holds its position along y and z.
  Puma p;
  Simulator sim(p.m, 1e-5);
  sim.reset(p.q0, model::VectorX::Zero(6));
  auto& c = sim.add_contact_here(p.flange, {true, false, false});
  ParallelForcePositionControl pc;
  pc.k_p = 200, pc.k_v = 20, pc.k_d = 1, pc.k_f = 0.5, pc.k_i = 5, pc.f_N = 3;
  pc.approach = Vector3(-1, 0, 0);  // env on robot: the surface pushes back along -x
  model::forward_kinematics(p.m, p.d, p.q0);
  const Vector3 x0 = model::frame_placement(p.m, p.d, p.flange).p;
  Vector3 f = Vector3::Zero();
  for (int k = 0; k < 20000; ++k) {  // 2 s at 10 kHz
    model::forward_kinematics(p.m, p.d, sim.q());
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs> J = point_jacobian(p.m, p.d, p.flange, Vector3::Zero()).topRows<3>();
    const Vector3 x = model::frame_placement(p.m, p.d, p.flange).p, xd = J * sim.v();
    f = -c.force;
    // Position held along y, z; along x the force loop decides (x_d on the surface).
    const model::VectorX tau = pc.update(p.m, p.d, sim.q(), sim.v(), J, J, x, xd, x0, Vector3::Zero(), f, 1e-4);
    sim.advance(tau, 1e-4);
  }
  EXPECT_NEAR(f.norm(), 3.0, 0.1);
  EXPECT_GT(f.normalized().dot(Vector3(-1, 0, 0)), 0.99);
}

// ContactForceLaw, feedforward: the controlled joints get (4.4) at the skin's contact point
// (τ = h - J_cᵀ f_d - k_d q̇, f_d = 5 N against the patch side), the held joints
// h + M K_p (q_h - q) - M K_d q̇ over the held joints only; without the skin the point is the
// end-effector.
TEST(ContactForceLaw, FeedforwardIsFourFourAtTheContactAndHoldsTheRest) {
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  model::Data d(m), d2(m);
  ContactForceLawOptions o;
  EXPECT_THROW(ContactForceLaw(m, o), std::invalid_argument);  // no robot's names by default
  o.joints = {"r_shoulder_pitch", "r_shoulder_roll", "r_elbow"}, o.contact_frame = "r_forearm", o.end_effector = "r_hand";
  ContactForceLaw law(m, o);
  model::VectorX q = m.neutral();
  q[m.joint("r_shoulder_pitch").idx_v] = -0.6, q[m.joint("r_elbow").idx_v] = -1.0;
  law.start(d, q);
  q[m.joint("l_elbow").idx_v] += 0.05;  // a held joint away from its posture
  const model::VectorX v = model::VectorX::Constant(m.nv, 0.2);
  const Vector3 cop(0.032, 0.0, -0.10);
  law.set_skin_contact(cop);
  const model::VectorX tau = law.update(d, q, v, Vector3::Zero(), 1e-3);
  model::forward_kinematics(m, d2, q);
  const model::SE3 X = model::frame_placement(m, d2, m.frame_id("r_forearm"));
  const Vector3 f_d = -5 * X.R.col(0);
  EXPECT_NEAR((law.contact_point() - (X.p + X.R * cop)).norm(), 0, 1e-12);
  EXPECT_NEAR((law.f_d() - f_d).norm(), 0, 1e-12);
  const auto J = point_jacobian(m, d2, m.frame_id("r_forearm"), X.R * cop);
  const model::VectorX h = model::nonlinear_effects(m, d2, q, v);
  const model::VectorX ff = h - J.topRows<3>().transpose() * f_d - 0.5 * v;
  model::VectorX a = 100 * (m.neutral() - q) - 20 * v;
  a[m.joint("r_shoulder_pitch").idx_v] = -0.6 * 100 - 20 * 0.2;  // q_h there is the start's
  a[m.joint("r_elbow").idx_v] = -1.0 * 100 - 20 * 0.2;
  for (const char* j : {"r_shoulder_pitch", "r_shoulder_roll", "r_elbow"}) a[m.joint(j).idx_v] = 0;
  const model::VectorX held = h + model::crba(m, d2, q) * a;
  for (int i = 0; i < m.nv; ++i) {
    const std::string name = m.joints[static_cast<std::size_t>(i + 1)].name;
    const bool controlled = name == "r_shoulder_pitch" || name == "r_shoulder_roll" || name == "r_elbow";
    EXPECT_NEAR(tau[i], controlled ? ff[i] : held[i], 1e-9) << name;
  }
  ContactForceLawOptions no_skin = o;
  no_skin.use_skin = false;
  ContactForceLaw ee(m, no_skin);
  ee.start(d, q);
  ee.set_skin_contact(cop);  // ignored
  ee.update(d, q, v, Vector3::Zero(), 1e-3);
  EXPECT_NEAR((ee.contact_point() - model::frame_placement(m, d2, m.frame_id("r_hand")).p).norm(), 0, 1e-12);
  no_skin.joints = {"no_such_joint"};
  EXPECT_ANY_THROW(ContactForceLaw(m, no_skin));
}
