// FloatingTsid (thesis §6.3-6.4) on the floating 23-DoF humanoid: its torques against the KKT
// dynamics oracle, the friction-cone QP against the equality law and its constraints, contact
// switching's continuity, and the chapter 6 tests in simulation with the thesis's figures.
#include <gtest/gtest.h>

#include <memory>

#include "robots.hpp"
#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/control/floating_tsid.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
const model::Model& humanoid() {
  static const model::Model m = [] {
    model::UrdfOptions o;
    o.floating_base = true;
    return model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/humanoid23.urdf", o);
  }();
  return m;
}
const sim::Stance& humanoid_stance() {
  static const sim::Stance s = sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");  // humanoid23.stance.yaml
  return s;
}
const std::vector<model::Vector3> kCorners = {{0.1, 0.05, 0}, {0.1, -0.05, 0}, {-0.1, 0.05, 0}, {-0.1, -0.05, 0}};

// [M -J_cᵀ; J_c 0] [q̈; f] = [Sᵀτ - h; -J̇_c q̇] for the non-off contacts of t (f: on the robot).
VectorXd kkt_oracle(const model::Model& m, model::Data& d, FloatingTsid& t, const VectorXd& q, const VectorXd& v, const VectorXd& tau,
                    VectorXd* f = nullptr) {
  model::crba(m, d, q);
  const MatrixXd M = d.M;
  const VectorXd h = model::nonlinear_effects(m, d, q, v);
  int k = 0;
  for (const auto& c : t.contacts()) k += c.mode == Contact::Mode::off ? 0 : c.dim();
  MatrixXd K = MatrixXd::Zero(m.nv + k, m.nv + k);
  VectorXd rhs = VectorXd::Zero(m.nv + k);
  K.topLeftCorner(m.nv, m.nv) = M;
  rhs.head(m.nv) = -h;
  rhs.segment(6, m.nv - 6) += tau;
  int r = m.nv;
  for (const auto& c : t.contacts()) {
    if (c.mode == Contact::Mode::off) continue;
    K.block(0, r, m.nv, c.dim()) = -c.J.transpose();
    K.block(r, 0, c.dim(), m.nv) = c.J;
    rhs.segment(r, c.dim()) = -c.drift;
    r += c.dim();
  }
  const VectorXd x = K.fullPivLu().solve(rhs);
  if (f) *f = x.tail(k);
  return x.head(m.nv);
}

// The robot standing (legs splayed by `splay`), moving: a state away from rest.
struct Stand {
  const model::Model& m = humanoid();
  model::Data d{m};
  VectorXd q, v;
  explicit Stand(double splay = 0) : q(standing_posture(m, humanoid_stance(), splay)), v(VectorXd::Zero(m.nv)) {
    v.tail(m.nv - 6) = 0.2 * VectorXd::Random(m.nv - 6);
  }
  void feet(FloatingTsid& t, double mu = 0.5) {
    for (const char* s : {"l_sole", "r_sole"}) {
      Contact& c = t.add_contact(s, m.frame_id(s), {true, true, true, true, true, true}, Contact::Mode::support);
      c.corners = kCorners;
      c.mu = mu;
    }
  }
  VectorXd kkt(FloatingTsid& t, const VectorXd& tau, VectorXd* f = nullptr) { return kkt_oracle(m, d, t, q, v, tau, f); }
};
}  // namespace

// (6.26) + (6.29): feet supporting, the right hand pushing 15 N on a wall (y), the COM task. The
// KKT dynamics under τ* must give q̈*, the COM's acceleration and the hand's force.
TEST(FloatingTsid, TorquesGiveTheHierarchyAndTheHandForceByTheKktOracle) {
  Stand s;
  FloatingTsid t(s.m);
  s.feet(t);
  Contact& hand = t.add_contact("r_hand", s.m.frame_id("r_hand"), {false, true, false, false, false, false}, Contact::Mode::force);
  hand.f_desired[0] = -15;  // the robot pushes the wall towards -y
  ComTask com("com", s.m, {true, true, false});
  model::forward_kinematics(s.m, s.d, s.q);
  com.p_r = model::center_of_mass(s.m, s.d) + Vector3(0.01, -0.02, 0);
  t.add_task(com, 1);
  t.set_posture(s.q);
  t.damping = 0;  // exact pseudoinverses: the task must be reached exactly
  const VectorXd tau = t.compute(s.q, s.v, 1e-3);
  ASSERT_TRUE(t.sufficiency().sufficient);
  VectorXd f;
  const VectorXd qdd = s.kkt(t, tau, &f);
  EXPECT_LT((qdd - t.qdd()).norm(), 1e-6 * (1 + qdd.norm()));
  EXPECT_NEAR(f[12], 15, 1e-6);  // the wall's force on the hand: +y
  EXPECT_LT((com.J * qdd + com.drift - com.xdd).norm(), 1e-6);
  // The supports' forces as reported are the oracle's, as the robot's on the ground.
  EXPECT_LT((t.contact("l_sole").force + f.head<6>()).norm(), 1e-6 * (1 + f.norm()));
  EXPECT_LT((t.contact("r_sole").force + f.segment<6>(6)).norm(), 1e-6 * (1 + f.norm()));
}

// Sized for robots with hands and eyes: on a 96-DoF robot (15 limbs of 6 links), two soles, the
// COM and the posture, with and without the QP, the KKT dynamics under τ give q̈*. One more limb
// (102 DoFs) is refused with the cap in the message.
TEST(FloatingTsid, A96DofRobotByTheKktOracleAndABiggerOneRefused) {
  model::UrdfOptions o;
  o.floating_base = true;
  const model::Model m = model::model_from_urdf_string(many_limbed_robot(15, 6), o);
  ASSERT_EQ(m.nv, kMaxDofs);
  ASSERT_EQ(kMaxDofs, 96);
  model::Data d(m);
  VectorXd q = m.neutral(), v = VectorXd::Zero(m.nv);
  q.tail(m.nv - 6) = 0.3 * VectorXd::Random(m.nv - 6);
  v.tail(m.nv - 6) = 0.2 * VectorXd::Random(m.nv - 6);
  for (const bool qp : {false, true}) {
    SCOPED_TRACE(qp ? "QP" : "equality law");
    auto t = std::make_unique<FloatingTsid>(m);
    for (const char* s : {"c0_sole", "c7_sole"}) {
      Contact& c = t->add_contact(s, m.frame_id(s), {true, true, true, true, true, true}, Contact::Mode::support);
      c.corners = {{0.03, 0.02, 0}, {0.03, -0.02, 0}, {-0.03, 0.02, 0}, {-0.03, -0.02, 0}};
      c.mu = 10;  // the QP's cones inactive: the same q̈* either way
    }
    t->inequalities.enabled = qp;
    ComTask com("com", m, {true, true, false});
    model::forward_kinematics(m, d, q);
    com.p_r = model::center_of_mass(m, d) + Vector3(0.01, -0.01, 0);
    t->add_task(com, 1);
    t->set_posture(q);
    t->damping = 0;
    const VectorXd tau = t->compute(q, v, 1e-3);
    ASSERT_EQ(tau.size(), 90);
    ASSERT_TRUE(tau.allFinite());
    const VectorXd qdd = kkt_oracle(m, d, *t, q, v, tau);
    EXPECT_LT((qdd - t->qdd()).norm(), 1e-6 * (1 + qdd.norm()));
    EXPECT_LT((com.J * qdd + com.drift - com.xdd).norm(), 1e-6);
  }
  const model::Model big = model::model_from_urdf_string(many_limbed_robot(17, 6), o);
  try {
    FloatingTsid t(big);
    ADD_FAILURE() << "a 108-DoF robot was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("108 DoFs, more than the controllers' 96"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ComTask("com", big), std::invalid_argument);
  EXPECT_THROW(PostureTask{big}, std::invalid_argument);
}

// With every inequality inactive, the QP (min ||τ||² + ε||λ||², ε tiny) is the equality law's
// minimum-norm τ; and the KKT dynamics under the QP's τ still give q̈* exactly.
TEST(FloatingTsid, QpWithNoActiveInequalityIsTheEqualityLaw) {
  Stand s;
  FloatingTsid eq(s.m), qp(s.m);
  ComTask c1("com", s.m), c2("com", s.m);
  for (auto [t, com] : {std::pair{&eq, &c1}, std::pair{&qp, &c2}}) {
    s.feet(*t, 2.0);
    t->add_task(*com, 1);
    t->set_posture(s.q);
  }
  qp.inequalities.enabled = true;
  qp.inequalities.regularization = 1e-9;
  const VectorXd te = eq.compute(s.q, s.v, 1e-3), tq = qp.compute(s.q, s.v, 1e-3);
  ASSERT_EQ(qp.qp_status(), FloatingTsid::QpStatus::optimal);
  EXPECT_LT((te - tq).norm(), 1e-3 * (1 + te.norm()));
  EXPECT_LT((s.kkt(qp, tq) - qp.qdd()).norm(), 1e-6 * (1 + qp.qdd().norm()));
}

// A wide stance on low friction: the equality law's split asks the feet for more than the cone;
// the QP's corner forces are inside each inner pyramid, the torques inside the effort limits,
// and q̈* (the hierarchy) is kept.
TEST(FloatingTsid, QpKeepsEveryCornerInsideItsFrictionCone) {
  Stand s(0.2);
  s.v.setZero();
  const double mu = 0.12;
  FloatingTsid eq(s.m), qp(s.m);
  for (auto* t : {&eq, &qp}) s.feet(*t, mu), t->set_posture(s.q);
  qp.inequalities.enabled = true;
  eq.compute(s.q, s.v, 1e-3);
  const VectorXd tau = qp.compute(s.q, s.v, 1e-3);
  ASSERT_EQ(qp.qp_status(), FloatingTsid::QpStatus::optimal);
  const auto ratio = [](const Contact& c) { return c.force.head<2>().norm() / -c.force[2]; };
  EXPECT_GT(ratio(eq.contact("l_sole")), mu) << "the equality law must violate friction here, or the test shows nothing";
  const VectorXd& lam = qp.corner_forces();
  ASSERT_EQ(lam.size(), 24);
  model::forward_kinematics(s.m, s.d, s.q);
  for (int i = 0; i < 8; ++i) {
    const Vector3 f = lam.segment<3>(3 * i);  // sole frames are world-aligned when flat
    EXPECT_GE(-f.z(), -1e-9);
    EXPECT_LE(std::abs(f.x()), mu / std::sqrt(2.0) * -f.z() + 1e-9);
    EXPECT_LE(std::abs(f.y()), mu / std::sqrt(2.0) * -f.z() + 1e-9);
  }
  for (int j = 1; j <= s.m.nbodies(); ++j) {
    const auto& jt = s.m.joints[static_cast<std::size_t>(j)];
    if (jt.type != model::JointType::free_flyer) EXPECT_LE(std::abs(tau[jt.idx_v - 6]), jt.effort_limit + 1e-9);
  }
  EXPECT_LT((s.kkt(qp, tau) - qp.qdd()).norm(), 1e-6 * (1 + qp.qdd().norm()));
}

// A torque limit that binds: the joint the equality law loads most gets an effort limit below what
// that law asks of it. The QP must keep every joint within its limit (moving load between the
// feet), with q̈* kept, and say it solved, not fall back.
TEST(FloatingTsid, QpKeepsTheTorquesWithinLimitsTheEqualityLawWouldExceed) {
  Stand s(0.15);
  s.v.setZero();
  model::Model m = humanoid();
  FloatingTsid probe(m);
  s.feet(probe, 1.0);
  probe.set_posture(s.q);
  const VectorXd te = probe.compute(s.q, s.v, 1e-3);
  Eigen::Index worst = 0;
  const double most = te.cwiseAbs().maxCoeff(&worst);
  ASSERT_GT(most, 1.0) << "a stance that loads a joint, or the test shows nothing";
  double limit = 0;
  for (int j = 1; j <= m.nbodies(); ++j) {
    auto& jt = m.joints[static_cast<std::size_t>(j)];
    if (jt.type != model::JointType::free_flyer && jt.idx_v - 6 == worst) jt.effort_limit = limit = 0.8 * most;
  }
  ASSERT_GT(limit, 0);
  FloatingTsid eq(m), qp(m);
  for (auto* t : {&eq, &qp}) s.feet(*t, 1.0), t->set_posture(s.q);
  qp.inequalities.enabled = true;
  const VectorXd tau_eq = eq.compute(s.q, s.v, 1e-3), tau = qp.compute(s.q, s.v, 1e-3);
  EXPECT_GT(std::abs(tau_eq[worst]), limit + 0.1) << "the equality law exceeds the limit";
  ASSERT_EQ(qp.qp_status(), FloatingTsid::QpStatus::optimal);
  EXPECT_EQ(qp.qp_fallbacks().total(), 0u);
  EXPECT_LE(std::abs(tau[worst]), limit + 1e-6) << "the QP keeps the joint at its limit";
  for (int j = 1; j <= m.nbodies(); ++j) {
    const auto& jt = m.joints[static_cast<std::size_t>(j)];
    if (jt.type != model::JointType::free_flyer) EXPECT_LE(std::abs(tau[jt.idx_v - 6]), jt.effort_limit + 1e-6) << jt.name;
  }
  Stand oracle;
  oracle.q = s.q, oracle.v = s.v;
  EXPECT_LT((oracle.kkt(qp, tau) - qp.qdd()).norm(), 1e-6 * (1 + qp.qdd().norm())) << "q̈* kept";
}

// A QP that cannot hold its limits (every joint's limit near zero) is counted as a fallback, with
// its reason, and the step uses the equality law.
TEST(FloatingTsid, AnInfeasibleQpIsCountedAsAFallback) {
  Stand s;
  s.v.setZero();
  model::Model m = humanoid();
  for (auto& jt : m.joints)
    if (jt.type != model::JointType::free_flyer) jt.effort_limit = 1e-3;
  FloatingTsid qp(m);
  s.feet(qp);
  qp.set_posture(s.q);
  qp.inequalities.enabled = true;
  qp.compute(s.q, s.v, 1e-3);
  EXPECT_EQ(qp.qp_status(), FloatingTsid::QpStatus::infeasible);
  EXPECT_EQ(qp.qp_fallbacks().infeasible, 1u);
  qp.compute(s.q, s.v, 1e-3);
  EXPECT_EQ(qp.qp_fallbacks().total(), 2u);
}

// Switching (§6.4.5) at one state: releasing a support at its current force, and engaging it
// with no ramp, leave τ* unchanged.
TEST(FloatingTsid, ReleaseAndEngageLeaveTheTorquesUnchanged) {
  for (const bool ineq : {false, true}) {
    Stand s;
    FloatingTsid t(s.m);
    s.feet(t);
    t.inequalities.enabled = ineq;
    ComTask com("com", s.m, {true, true, false});
    t.add_task(com, 1);
    t.set_posture(s.q);
    model::forward_kinematics(s.m, s.d, s.q);
    com.p_r = model::center_of_mass(s.m, s.d);
    const VectorXd before = t.compute(s.q, s.v, 1e-3);
    t.release("r_sole", 1.0);
    const VectorXd released = t.compute(s.q, s.v, 1e-3);
    EXPECT_LT((released - before).cwiseAbs().maxCoeff(), 1e-6) << (ineq ? "QP" : "equality");
    t.engage("r_sole", 0.0);
    const VectorXd engaged = t.compute(s.q, s.v, 1e-3);
    EXPECT_EQ(t.contact("r_sole").mode, Contact::Mode::support);
    EXPECT_LT((engaged - before).cwiseAbs().maxCoeff(), 1e-5) << (ineq ? "QP" : "equality");
  }
}

// Safe mode (stand) during a release: the sole is still down, so the release turns back into an
// engage from the force it had reached; a release that has finished stays released.
TEST(FloatingTsid, CancelledReleasesEngageAgainFromWhereTheyWere) {
  Stand s;
  FloatingTsid t(s.m);
  s.feet(t);
  t.set_posture(s.q);
  t.compute(s.q, s.v, 1e-3);
  const double share = t.contact("r_sole").force[2];
  ASSERT_LT(share, -50);  // about half the robot's weight, robot on the ground
  t.release("r_sole", 1.0);
  for (int k = 0; k < 500; ++k) t.compute(s.q, s.v, 1e-3);
  const double halfway = t.contact("r_sole").f_desired[2];
  EXPECT_NEAR(halfway, 0.5 * share, 0.05 * -share);  // the quintic's midpoint
  t.cancel_releases();
  t.compute(s.q, s.v, 1e-3);
  EXPECT_NEAR(t.contact("r_sole").f_desired[2], halfway, 0.01 * -share);  // no jump
  EXPECT_EQ(t.contact("r_sole").mode, Contact::Mode::force);
  for (int k = 0; k < 600; ++k) t.compute(s.q, s.v, 1e-3);  // engaged over the 0.5 s the release ran
  EXPECT_EQ(t.contact("r_sole").mode, Contact::Mode::support);
  EXPECT_NEAR(t.contact("r_sole").force[2], share, 0.01 * -share);
  t.release("r_sole", 0.2);
  for (int k = 0; k < 300; ++k) t.compute(s.q, s.v, 1e-3);
  t.cancel_releases();
  for (int k = 0; k < 300; ++k) t.compute(s.q, s.v, 1e-3);
  EXPECT_EQ(t.contact("r_sole").mode, Contact::Mode::force);  // released: it may be in the air
  EXPECT_NEAR(t.contact("r_sole").f_desired.norm(), 0, 1e-12);
}

TEST(FloatingTsid, BadInputIsAClearError) {
  Stand s;
  FloatingTsid t(s.m);
  s.feet(t);
  EXPECT_THROW(t.contact("nose"), std::invalid_argument);
  EXPECT_THROW(t.engage("l_sole", 1), std::invalid_argument);  // a support already
  EXPECT_THROW(t.add_contact("l_sole", 0, {true}, Contact::Mode::support), std::invalid_argument);
  EXPECT_THROW(t.compute(s.q.head(10), s.v, 1e-3), std::invalid_argument);
  EXPECT_THROW(t.set_posture(s.v), std::invalid_argument);
  // One point is not enough: the sufficiency report says so.
  FloatingTsid p(s.m);
  p.add_contact("point", s.m.frame_id("l_sole"), {true, true, true, false, false, false}, Contact::Mode::support);
  p.set_posture(s.q);
  p.compute(s.q, s.v, 1e-3);
  EXPECT_FALSE(p.sufficiency().sufficient);
}

// --- the chapter 6 tests in simulation (spring-damper ground, 1 kHz control) ---------------------
// Bounds: 3x our own figures (skinwbc-floating-tests, and host/sim/scenarios/baselines/), the
// thesis's beside them in the comments: far below the thesis, a bound at 2x its figure could not
// catch a step backwards.

TEST(ChapterSix, Test1StaticBalance) {  // thesis: COM RMSE ≈ 0.03 mm; ours 0.043 (y), 0.030 (x)
  for (const char axis : {'y', 'x'}) {
    FloatingOptions o;
    o.stance = humanoid_stance();
    o.swing_axis = axis;
    const FloatingResult r = run_balance(humanoid(), o);
    ASSERT_FALSE(r.fell);
    EXPECT_LT(r.metrics.at("com_rmse_mm"), axis == 'y' ? 0.128 : 0.091) << axis;
    EXPECT_LT(r.max_foot_travel_m, 1e-4);
  }
}

TEST(ChapterSix, Test2Squat) {  // thesis: COM xy 0.03 mm, z 0.34 mm; ours 0.034, 0.117
  const FloatingResult r = run_squat(humanoid(), [] {
    FloatingOptions o;
    o.stance = humanoid_stance();
    return o;
  }());
  ASSERT_FALSE(r.fell);
  EXPECT_LT(r.metrics.at("com_xy_rmse_mm"), 0.102);
  EXPECT_LT(r.metrics.at("com_z_rmse_mm"), 0.349);
  // The squat happened: the COM went down by about 12 cm.
  double zmin = 1e9, zmax = -1e9;
  for (const auto& row : r.trace) zmin = std::min(zmin, row[3]), zmax = std::max(zmax, row[3]);
  EXPECT_NEAR(zmax - zmin, 0.12, 0.01);
}

TEST(ChapterSix, Test3PartialForceControl) {  // thesis: force RMSE 0.01 N, COM 0.6 mm; ours 0.0026 N, 0.020 mm
  for (const bool ineq : {false, true}) {
    FloatingOptions o;
    o.stance = humanoid_stance();
    o.inequalities = ineq;
    const FloatingResult r = run_wall_push(humanoid(), o);
    ASSERT_FALSE(r.fell);
    EXPECT_LT(r.metrics.at("force_rmse_N"), 0.0078) << ineq;
    EXPECT_LT(r.metrics.at("com_rmse_mm"), 0.058) << ineq;
    // The push reached 20 N on the wall.
    EXPECT_NEAR(r.trace.back()[7], -20, 0.05);
  }
}

TEST(ChapterSix, Test4SwitchingSupportingLegIsContinuous) {  // thesis: force 0.01 N, COM 3 mm; ours 0.020 N, 0.034 mm
  FloatingOptions o;
  o.stance = humanoid_stance();
  o.inequalities = true;
  const FloatingResult r = run_switch_support(humanoid(), o);
  ASSERT_FALSE(r.fell);
  EXPECT_LT(r.metrics.at("force_rmse_N"), 0.058);
  EXPECT_LT(r.metrics.at("com_rmse_mm"), 0.101);
  EXPECT_NEAR(r.metrics.at("released_from_N"), -100, 15);  // the foot carried about 100 N (Fig. 6.7)
  EXPECT_NEAR(r.metrics.at("engaged_to_N"), r.metrics.at("released_from_N"), 5);
  // No discontinuity: no step's torque change exceeds 0.59 Nm, 3x ours (the effort limits are 30-100 Nm).
  EXPECT_LT(r.metrics.at("max_torque_jump_Nm"), 0.59);
  // The foot went to zero force in between.
  double fmin = 1e9;
  for (const auto& row : r.trace) fmin = std::min(fmin, std::abs(row[7]));
  EXPECT_LT(fmin, 0.05);
}

// Beyond the thesis: legs splayed on ground of mu = 0.15. The equality split pushes the feet
// outwards beyond the cone and they slide (the robot falls); with the QP they stay put.
TEST(ChapterSix, TheQpKeepsTheFeetFromSlipping) {
  FloatingOptions o;
  o.stance = humanoid_stance();
  o.leg_splay = 0.2;
  o.mu = 0.15;
  const FloatingResult eq = run_balance(humanoid(), o);
  EXPECT_TRUE(eq.fell || eq.max_foot_travel_m > 0.01) << "the equality law must slip here, or the test shows nothing";
  o.inequalities = true;
  const FloatingResult qp = run_balance(humanoid(), o);
  ASSERT_FALSE(qp.fell);
  EXPECT_LT(qp.max_foot_travel_m, 1e-4);
  EXPECT_LE(qp.max_foot_ratio, o.mu + 1e-6);
  EXPECT_LT(qp.metrics.at("com_rmse_mm"), 0.128);
}

// A contact's generator (closed form): G λ is Σ f_i and Σ (R r_i) × f_i on the selected axes; a
// point contact's is I. Each corner's pyramid holds a force inside the cone and refuses one outside.
TEST(FloatingTsidContact, ForceGeneratorIsTheCornersWrench) {
  Stand s;
  model::forward_kinematics(s.m, s.d, s.q, s.v, s.d.zero);
  Contact c;
  c.frame = s.m.frame_id("l_sole"), c.axes = {true, false, true, true, true, false}, c.corners = kCorners, c.mu = 0.6;
  c.update(s.m, s.d);
  EXPECT_TRUE(c.R.isApprox(model::frame_placement(s.m, s.d, c.frame).R));
  const ForceGenerator G = c.force_generator();
  ASSERT_EQ(G.rows(), 4);
  ASSERT_EQ(G.cols(), 12);
  const VectorXd lambda = VectorXd::Random(12);
  Vector6 w = Vector6::Zero();
  for (int i = 0; i < 4; ++i) {
    const model::Vector3 f = lambda.segment<3>(3 * i);
    w.head<3>() += f, w.tail<3>() += (c.R * kCorners[static_cast<std::size_t>(i)]).cross(f);
  }
  const VectorXd Gl = G * lambda;
  EXPECT_NEAR(Gl[0], w[0], 1e-12);
  EXPECT_NEAR(Gl[1], w[2], 1e-12);
  EXPECT_NEAR(Gl[2], w[3], 1e-12);
  EXPECT_NEAR(Gl[3], w[4], 1e-12);
  Contact point;
  point.frame = c.frame, point.axes = {false, true, false, false, false, false};
  point.update(s.m, s.d);
  EXPECT_TRUE(point.force_generator().isApprox(MatrixXd::Identity(1, 1)));
  Eigen::Matrix<double, 5, 3> A;
  Eigen::Matrix<double, 5, 1> b;
  c.friction_pyramid(A, b);
  const model::Vector3 n = c.R.col(2), t = c.R.col(0);
  const model::Vector3 inside = -10 * n + 3 * t, outside = -10 * n + 6 * t;  // robot on the ground: -n; μ/√2 = 0.42
  EXPECT_TRUE(((A * inside).array() >= b.array() - 1e-12).all());            // A λ >= b: QpSolver's sense
  EXPECT_FALSE(((A * outside).array() >= b.array() - 1e-12).all());
}

// The posture on a floating base (closed form): the free flyer's error in the base frame, a
// rotation's as its rotation vector, and the joints' as q_r - q; a rigid force task is refused.
TEST(FloatingTsidPosture, FreeFlyerErrorInTheBaseFrame) {
  const model::Model& m = humanoid();
  PostureTask p(m);
  p.kp = 2, p.kd = 0;
  VectorXd q = m.neutral(), v = VectorXd::Zero(m.nv);
  const double th = 0.3;  // the base turned about z by th, moved 0.1 m along world x
  q.segment<4>(3) << 0, 0, std::sin(th / 2), std::cos(th / 2);
  q[0] = 0.1;
  q[m.nq - 1] = 0.2;
  const DofVector& a = p.desired(RobotState{q, v});
  EXPECT_NEAR(a[0], 2 * -0.1 * std::cos(th), 1e-12);
  EXPECT_NEAR(a[1], 2 * 0.1 * std::sin(th), 1e-12);
  EXPECT_NEAR(a[5], 2 * -th, 1e-12);
  EXPECT_NEAR(a[m.nv - 1], 2 * -0.2, 1e-12);
  FloatingTsid t(m);
  ForceTask rigid("wall", m, m.frame_id("r_hand"), ForceTask::Kind::rigid);
  EXPECT_THROW(t.add_task(rigid, 3), std::invalid_argument);
}
