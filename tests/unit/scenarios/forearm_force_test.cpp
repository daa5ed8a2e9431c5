// The MuJoCo plant and the forearm-force scenario (§4.3.2) in direct mode. The plant against our
// dynamics (gravity-compensating torques hold the robot still) and the motor model's closed
// form; the scenario against the thesis's figures, and the skin's value: locating the contact
// with the skin beats assuming the end-effector.
#include <gtest/gtest.h>

#include <cmath>

#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"
#include "skinwbc/sim/scenario_file.hpp"
#include "skinwbc/sim/svg_plot.hpp"

#include <fstream>
#include <sstream>

using namespace skinwbc;
using namespace skinwbc::sim;

namespace {
const model::Model& humanoid() {
  static const model::Model m = model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");
  return m;
}
std::string twin() { return read_text(SKINWBC_ROBOTS_DIR "/humanoid23.xml"); }
}  // namespace

// Our g(q) holds MuJoCo's robot still: the joints map by name and the two dynamics agree.
TEST(MujocoPlant, OurGravityTorquesHoldItsRobotStill) {
  const model::Model& m = humanoid();
  model::Data d(m);
  PlantOptions o;
  o.motor_cutoff_hz = 0;
  MujocoPlant plant(twin(), m, o);
  model::VectorX q = m.neutral();
  for (int j = 1; j <= m.nbodies(); ++j) {  // inside the joint limits (MuJoCo enforces them)
    const auto& jt = m.joints[static_cast<std::size_t>(j)];
    const double lo = std::max(jt.lower, -1.0), hi = std::min(jt.upper, 1.0);
    q[jt.idx_q] = lo + (hi - lo) * (0.5 + 0.3 * std::sin(1.7 * j));
  }
  plant.reset(q, model::VectorX::Zero(m.nv));
  const model::VectorX g = model::gravity_torques(m, d, q);
  for (int k = 0; k < 200; ++k) plant.step(g);
  EXPECT_LT((plant.q() - q).cwiseAbs().maxCoeff(), 1e-6);
  // Without them it falls.
  plant.reset(q, model::VectorX::Zero(m.nv));
  for (int k = 0; k < 200; ++k) plant.step(model::VectorX::Zero(m.nv));
  EXPECT_GT((plant.q() - q).cwiseAbs().maxCoeff(), 1e-2);
}

// §4.3.1's motors: a first-order low-pass at 40 Hz, exact for a held command.
TEST(MujocoPlant, MotorsAreAFortyHertzLowPass) {
  const model::Model& m = humanoid();
  MujocoPlant plant(twin(), m);
  plant.reset(m.neutral(), model::VectorX::Zero(m.nv));
  plant.step(model::VectorX::Zero(m.nv));  // primes the filter at zero
  const model::VectorX cmd = model::VectorX::Constant(m.nv, 1.0);
  const int k = 10;
  for (int i = 0; i < k; ++i) plant.step(cmd);
  const double expected = 1 - std::exp(-2 * M_PI * 40 * plant.timestep() * k);
  EXPECT_NEAR(plant.tau_applied()[0], expected, 1e-12);
}

TEST(MujocoPlant, BadScenesAreClearErrors) {
  EXPECT_THROW(edit_mjcf(twin(), {{"no_such_body", "<geom/>"}}, "", ""), std::invalid_argument);
  EXPECT_THROW(MujocoPlant("<mujoco><worldbody></worldbody></mujoco>", humanoid()), std::invalid_argument);  // no joints
  EXPECT_THROW(MujocoPlant("not xml", humanoid()), std::runtime_error);
  EXPECT_THROW(read_text("/no/such/file.xml"), std::runtime_error);
}

namespace {
ForearmForceResult run(ForearmForceOptions::Mode mode, bool skin) {
  ForearmForceOptions o;
  o.mode = mode;
  o.use_skin = skin;
  o.twin = SKINWBC_ROBOTS_DIR "/humanoid23.xml";
  o.arm = stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf").forearm;  // the generated patch on its right forearm
  return run_forearm_force(humanoid(), o);
}
}  // namespace

// §4.3.2.1: 5 N on a rope 9 cm from the end-effector, feedforward (4.4). Thesis: 1.7 N with the
// skin, 4 N without.
TEST(ForearmForce, FeedforwardTheSkinLowersTheForceError) {
  const ForearmForceResult skin = run(ForearmForceOptions::Mode::feedforward, true);
  const ForearmForceResult ee = run(ForearmForceOptions::Mode::feedforward, false);
  ASSERT_TRUE(skin.finite && ee.finite);
  EXPECT_NEAR(skin.mean_force_N, 5, 0.3);  // the contact carries the commanded force
  EXPECT_LT(skin.force_error_N, 2 * 1.7);
  EXPECT_LT(skin.localisation_error_mm, 10);      // the skin finds the rope
  EXPECT_NEAR(ee.localisation_error_mm, 90, 15);  // the end-effector is about 9 cm away
  EXPECT_GT(ee.force_error_N, 2 * skin.force_error_N + 1);
  // The hil runs are scored from the truth every 10 ms: on this run's truth, that score is the
  // run's own (every 1 ms) within 5 %.
  for (const auto* r : {&skin, &ee}) {
    const ForearmScore s = score_forearm_force(r->truth, false);
    EXPECT_GT(s.rows, 400);
    EXPECT_NEAR(s.force_error_N, r->force_error_N, 0.05 * r->force_error_N + 0.01);
  }
}

// §4.3.2.2: parallel control (4.10), 3 N on a bar while the end-effector moves 5 cm back and
// forth. Thesis: 1.1 N and 1.5 cm with the skin, 1.4 N and 2.3 cm without.
TEST(ForearmForce, ParallelTheSkinLowersBothErrors) {
  const ForearmForceResult skin = run(ForearmForceOptions::Mode::parallel, true);
  const ForearmForceResult ee = run(ForearmForceOptions::Mode::parallel, false);
  ASSERT_TRUE(skin.finite && ee.finite);
  EXPECT_LT(skin.force_error_N, 2 * 1.1);
  EXPECT_LT(skin.position_error_cm, 2 * 1.5);
  EXPECT_LT(skin.force_error_N, ee.force_error_N);
  EXPECT_LT(skin.position_error_cm, ee.position_error_cm);
  EXPECT_GT(skin.mean_force_N, 2);  // it kept the contact
  for (const auto* r : {&skin, &ee}) {
    const ForearmScore s = score_forearm_force(r->truth, true);
    EXPECT_NEAR(s.force_error_N, r->force_error_N, 0.05 * r->force_error_N + 0.01);
    EXPECT_NEAR(s.position_error_cm, r->position_error_cm, 0.05 * r->position_error_cm + 0.01);
  }
}

// Test 3 (§6.4.4) with MuJoCo as the plant: an independent dynamics engine with soft contacts
// (the ground a plane, a box under each sole, the wall frictionless). Thesis: 0.01 N, 0.6 mm.
TEST(WallPushOnMujoco, ForceAndComTrackWithAndWithoutTheQp) {
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(SKINWBC_ROBOTS_DIR "/humanoid23.urdf", uo);
  for (const bool qp : {false, true}) {
    sim::FloatingOptions o;
    o.stance = sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");
    o.inequalities = qp;
    const sim::FloatingResult r = run_wall_push_mujoco(m, SKINWBC_ROBOTS_DIR "/humanoid23_floating.xml", o);
    ASSERT_TRUE(r.finite && !r.fell) << qp;
    EXPECT_LT(r.metrics.at("force_rmse_N"), 0.02) << qp;
    EXPECT_LT(r.metrics.at("com_rmse_mm"), 1.2) << qp;
    EXPECT_NEAR(r.trace.back()[7], -20, 0.1);  // MuJoCo's contact carries the 20 N
  }
}

// An F/T site in MuJoCo (force and torque sensors on the fixed link beyond the cut) reads what our
// RNEA says the sensor transmits (ch. 3's w_0): same frame, same sign, in a held static pose, and
// so does its resting reading once primed with the holding torques (MujocoPlant::prime_ft).
TEST(MujocoPlant, AnFtSiteReadsOurTransmittedWrench) {
  const model::Model& m = humanoid();
  model::Data d(m);
  const std::string scene = edit_mjcf(twin(), {{"r_upper_arm_ft", "<site name=\"r_arm_ft\"/>"}}, "",
                                      "<force name=\"r_arm_ft_force\" site=\"r_arm_ft\"/><torque name=\"r_arm_ft_torque\" site=\"r_arm_ft\"/>");
  PlantOptions o;
  o.motor_cutoff_hz = 0, o.ft_cutoff_hz = 0;
  MujocoPlant plant(scene, m, o);
  model::VectorX q = m.neutral();
  for (const char* j : {"r_shoulder_pitch", "r_shoulder_roll", "r_elbow"})
    for (int i = 1; i <= m.nbodies(); ++i)
      if (m.joints[static_cast<std::size_t>(i)].name == j) q[m.joints[static_cast<std::size_t>(i)].idx_q] = std::string(j) == "r_elbow" ? -0.9 : -0.4;
  plant.reset(q, model::VectorX::Zero(m.nv));
  const model::VectorX g = model::gravity_torques(m, d, q);
  plant.update_ft("r_arm_ft");
  model::rnea(m, d, q, model::VectorX::Zero(m.nv), model::VectorX::Zero(m.nv));
  const Vector6 ours = model::frame_transmitted_wrench(m, d, m.frame_id("r_upper_arm_ft"));
  // Straight after reset MuJoCo's state has no torques: the arm falls, and the site reads that.
  EXPECT_GT((plant.ft("r_arm_ft") - ours).head<3>().norm(), 1);
  // Held by g(q), before any step: the resting reading the boards take their first samples from.
  plant.prime_ft(g);
  EXPECT_LT((plant.ft("r_arm_ft") - ours).cwiseAbs().maxCoeff(), 1e-3) << plant.ft("r_arm_ft").transpose() << "\nours " << ours.transpose();
  for (int k = 0; k < 5; ++k) plant.step(g);
  const Vector6 mj = plant.ft("r_arm_ft");
  EXPECT_GT(ours.head<3>().norm(), 5);  // the forearm's weight, not nothing
  EXPECT_LT((mj - ours).cwiseAbs().maxCoeff(), 1e-3) << "MuJoCo " << mj.transpose() << "\nours   " << ours.transpose();
}

// The results' SVG plots: every point is drawn, the data's corners land on the plot box's
// corners (x: 70 to 550 px; y: 350 to 40 px with 5 % padding), and no data is a clear error.
TEST(SvgPlot, EveryPointLandsInsideTheAxes) {
  const std::string path = ::testing::TempDir() + "/plot.svg";
  write_svg_plot(path, "t", "x", "y", {{"a", "#000", {0, 1, 2}, {0, 10, 5}}});
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string svg = ss.str();
  const auto p = svg.find("points=\"");
  ASSERT_NE(p, std::string::npos);
  std::istringstream pts(svg.substr(p + 8, svg.find('"', p + 8) - p - 8));
  std::vector<std::pair<double, double>> xy;
  std::string tok;
  while (pts >> tok) xy.push_back({std::stod(tok.substr(0, tok.find(','))), std::stod(tok.substr(tok.find(',') + 1))});
  ASSERT_EQ(xy.size(), 3u);
  const double pad = 0.05 * 10, span = 10 + 2 * pad;
  EXPECT_NEAR(xy[0].first, 70, 0.1);
  EXPECT_NEAR(xy[2].first, 550, 0.1);
  EXPECT_NEAR(xy[0].second, 350 - pad / span * 310, 0.1);
  EXPECT_NEAR(xy[1].second, 350 - (10 + pad) / span * 310, 0.1);
  EXPECT_THROW(write_svg_plot(path, "t", "x", "y", {{"a", "#000", {}, {}}}), std::invalid_argument);
}

// The cover fitted to a patch (fit_skin_cover) against the cylinder its taxels were put on: a 40 mm
// radius, 200 degrees of arc, 8 cm long, about an axis tilted in the patch frame (closed form).
TEST(SkinCover, FitsTheCylinderTheTaxelsLieOn) {
  const model::Vector3 axis = model::Vector3(0.2, 1, -0.3).normalized(), centre(0.01, -0.02, 0.03);
  const model::Vector3 u = axis.unitOrthogonal(), w = axis.cross(u);
  const double radius = 0.04;
  estimation::SkinPatch patch;
  patch.name = "test";
  for (int k = 0; k < 20; ++k)
    for (int a = 0; a < 12; ++a) {
      const double th = (-100 + 200.0 * a / 11) * M_PI / 180, s = -0.04 + 0.08 * k / 19;
      const model::Vector3 n = std::cos(th) * u + std::sin(th) * w;
      patch.taxels.push_back({centre + s * axis + radius * n, n});
    }
  patch.taxels.push_back({model::Vector3::Zero(), model::Vector3::Zero()});  // an empty slot, skipped
  const SkinCover c = fit_skin_cover(patch, model::Vector3::UnitZ());
  EXPECT_NEAR(std::abs(c.axis.dot(axis)), 1, 1e-12);
  EXPECT_NEAR(c.radius, radius, 1e-9);
  // The capsule's segment runs along the axis over the patch and 2 cm beyond each end, `radius`
  // under the touch taxel.
  EXPECT_NEAR((c.to - c.from).norm(), 0.12, 1e-9);
  const auto& t = patch.taxels[static_cast<std::size_t>(c.touch)];
  const model::Vector3 foot = c.from + (t.p - c.from).dot(c.axis) * c.axis;
  EXPECT_NEAR((t.p - foot).norm(), radius, 1e-9);
  // The touch taxel faces the side asked (+z, its cosine within 0.15 of the best) and is near the middle.
  double top = -2;
  for (const auto& x : patch.taxels) top = std::max(top, x.n.z());
  EXPECT_GE(t.n.z(), top - 0.15);
  EXPECT_LE(std::abs((t.p - centre).dot(axis)), 0.08 / 19 / 2 + 1e-12);
  // Shifted 2 cm along -axis: the touch moves there (to the nearest row, 4.2 mm apart).
  const SkinCover s = fit_skin_cover(patch, model::Vector3::UnitZ(), -axis, 0.02);
  EXPECT_NEAR((patch.taxels[static_cast<std::size_t>(s.touch)].p - centre).dot(axis), -0.02, 0.08 / 19 / 2 + 1e-12);
}

TEST(SkinCover, AFlatPatchOrTooFewTaxelsIsAClearError) {
  estimation::SkinPatch flat;
  flat.name = "palm";
  for (int k = 0; k < 30; ++k) flat.taxels.push_back({model::Vector3(0.005 * (k % 6), 0.005 * (k / 6), 0), model::Vector3::UnitZ()});
  try {
    fit_skin_cover(flat, model::Vector3::UnitZ());
    FAIL() << "a flat patch was fitted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'palm'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("flat"), std::string::npos) << e.what();
  }
  flat.taxels.resize(2);
  EXPECT_THROW(fit_skin_cover(flat, model::Vector3::UnitZ()), std::invalid_argument);
}

// A posture for another robot's arm is checked against the URDF's limits before anything runs.
TEST(ForearmForce, AnArmPostureOutsideItsLimitsIsAClearError) {
  const model::Model& m = humanoid();
  ForearmForceOptions o;
  o.twin = SKINWBC_ROBOTS_DIR "/humanoid23.xml";
  EXPECT_THROW(run_forearm_force(m, o), std::invalid_argument);  // no arm named: no robot's by default
  o.patch = estimation::make_forearm_patch("r_forearm");
  o.arm.joints = {"r_elbow"}, o.arm.hand = "r_hand";
  o.arm.posture = {{"r_elbow", m.joint("r_elbow").upper + 0.1}};
  try {
    run_forearm_force(m, o);
    FAIL() << "the posture was taken";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("r_elbow"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("limits"), std::string::npos) << e.what();
  }
  o.arm.posture = {{"no_such_joint", 0}};
  EXPECT_THROW(run_forearm_force(m, o), ScenarioError);
}
