// A robot's stance (sim/stance.hpp) from its file: iCub's and the humanoid's stand with both soles
// flat on z = 0, the world origin between them and the COM above the support (closed form: the
// soles' placements by forward kinematics); a stance outside the URDF's limits, naming a joint the
// model lacks, or a bad file is refused with file, line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/sim/scenario_file.hpp"
#include "skinwbc/sim/stance.hpp"

using namespace skinwbc;

namespace {
const std::string kRobots = SKINWBC_ROBOTS_DIR;

model::Model floating(const std::string& urdf) {
  model::UrdfOptions o;
  o.floating_base = true;
  return model::model_from_urdf_file(urdf, o);
}
std::string error_of(const std::string& yaml) {
  const std::string path = testing::TempDir() + "/bad.stance.yaml";
  std::ofstream(path) << yaml;
  try {
    sim::read_stance(path);
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Stance, IcubAndTheHumanoidStandOnFlatSoles) {
  for (const char* robot : {"icub/iCubGazeboV2_7.urdf", "humanoid23.urdf"}) {
    SCOPED_TRACE(robot);
    const model::Model m = floating(kRobots + "/" + robot);
    const sim::Stance s = sim::stance_for(kRobots + "/" + robot);
    ASSERT_EQ(s.corners.size(), 4u);
    for (const double splay : {0.0, 0.1}) {
      const model::VectorX q = sim::standing_posture(m, s, splay);
      model::Data d(m);
      model::forward_kinematics(m, d, q);
      const model::SE3 l = model::frame_placement(m, d, m.frame_id(s.soles[0])), r = model::frame_placement(m, d, m.frame_id(s.soles[1]));
      EXPECT_NEAR(l.p.z(), 0, 5e-5);  // iCub's two legs differ by 16 um in its file
      EXPECT_NEAR(r.p.z(), 0, 5e-5);
      EXPECT_LT((l.p + r.p).norm(), 1e-12);  // the origin between them
      EXPECT_GT(l.R(2, 2), 0.9999);          // flat, z up
      EXPECT_GT(r.R(2, 2), 0.9999);
      const model::Vector3 c = model::center_of_mass(m, d);
      EXPECT_LT(std::abs(c.x()), 0.05);  // above the soles (their corners reach 5 cm back, 10 cm forward)
      EXPECT_GT(c.z(), 0.3);
      if (splay > 0) EXPECT_GT(std::abs(l.p.y() - r.p.y()), 0.14);  // wider
    }
  }
}

TEST(Stance, OutsideTheLimitsOrOffTheModelIsRefused) {
  const model::Model m = floating(kRobots + "/icub/iCubGazeboV2_7.urdf");
  sim::Stance s = sim::stance_for(kRobots + "/icub/iCubGazeboV2_7.urdf");
  s.posture["r_knee"] = 0.6;  // the humanoid's sign: iCub's knee flexes negative
  try {
    sim::standing_posture(m, s);
    ADD_FAILURE() << "accepted";
  } catch (const sim::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'r_knee' at 0.600000 rad, outside its limits"), std::string::npos) << e.what();
  }
  s = sim::stance_for(kRobots + "/icub/iCubGazeboV2_7.urdf");
  s.posture["pelvis_roll"] = 0.1;
  EXPECT_THROW(sim::standing_posture(m, s), sim::ScenarioError);
  EXPECT_THROW(sim::standing_posture(m, s, 0, true), sim::ScenarioError);  // no wall_push in iCub's file
  EXPECT_THROW(sim::standing_posture(m, sim::Stance{}), sim::ScenarioError);
  EXPECT_THROW(sim::stance_for(kRobots + "/planar2.urdf"), sim::ScenarioError);  // no stance file
}

TEST(Stance, BadFilesNameLineAndKey) {
  const std::string good = "soles: [a, b]\ncorners: [[0.1, 0.05], [0.1, -0.05], [-0.1, 0]]\nposture: {j: 0.1}\nsplay: {j: 1}\n";
  EXPECT_EQ(error_of(good), "no error");
  EXPECT_NE(error_of("soles: [a]\n" + good.substr(good.find("corners"))).find("bad.stance.yaml:1: soles: expected [LEFT, RIGHT]"), std::string::npos);
  EXPECT_NE(error_of(good + "splay: {k: 1}\n").find("bad.stance.yaml"), std::string::npos);  // a key twice
  EXPECT_NE(error_of("soles: [a, b]\ncorners: [[0.1, 0.05], [0.1]]\nposture: {}\nsplay: {}\n").find("expected 3 to 8 corners"), std::string::npos);
  EXPECT_NE(error_of(good.substr(0, good.find("splay"))).find("splay"), std::string::npos);  // required
  EXPECT_NE(error_of("soles: [a, b]\ncorners: [[0.1, 0.05], [0.1, -0.05], [-0.1, 0]]\nposture: {j: 0.1}\nsplay: {j: 2}\n").find("splay.j"),
            std::string::npos);
  EXPECT_NE(error_of(good + "wall_push: {posture: {j: 1}}\n").find("wall_push"), std::string::npos);  // no hand
}

// Table 5.3's set-up from the stance file (no robot's frames in sim::run_table_5_3): the
// humanoid's arms forward, its joints as the file gives them; iCub's file has none, a clear error.
TEST(Stance, ArmsForwardComesFromTheFile) {
  const model::Model m = model::model_from_urdf_file(kRobots + "/humanoid23.urdf");
  const sim::ArmsForward a = sim::stance_for(kRobots + "/humanoid23.urdf").arms_forward;
  EXPECT_EQ(a.wall, "r_hand");
  EXPECT_EQ(a.circle, "l_hand");
  EXPECT_EQ(a.head, "neck_base");
  const model::VectorX q = sim::table53_posture(m, a);
  EXPECT_EQ(q[m.joint("r_elbow").idx_q], -1.2);
  EXPECT_EQ(q[m.joint("l_shoulder_roll").idx_q], 0.3);
  EXPECT_EQ(q[m.joint("r_knee").idx_q], 0);  // not named: neutral
  const model::Model icub = model::model_from_urdf_file(kRobots + "/icub/iCubGazeboV2_7.urdf");
  EXPECT_THROW(sim::table53_posture(icub, sim::stance_for(kRobots + "/icub/iCubGazeboV2_7.urdf").arms_forward), sim::ScenarioError);
  sim::ArmsForward bad = a;
  bad.posture.emplace_back("r_elbow", 9);
  EXPECT_THROW(sim::table53_posture(m, bad), sim::ScenarioError);  // outside its limits
  bad = a, bad.posture.emplace_back("no_such_joint", 0);
  EXPECT_THROW(sim::table53_posture(m, bad), sim::ScenarioError);
  const std::string good = "soles: [a, b]\ncorners: [[0.1, 0.05], [0.1, -0.05], [-0.1, 0]]\nposture: {j: 0.1}\nsplay: {j: 1}\n";
  EXPECT_NE(error_of(good + "arms_forward: {wall: a, circle: b, posture: {j: 1}}\n").find("arms_forward.head: missing"), std::string::npos);
}

// The arm with the skin from the stance file (sim::SkinArm: no robot's frames in the forearm
// scenes); a bad `forearm:` section is refused with its key.
TEST(Stance, ForearmComesFromTheFileAndABadOneIsRefused) {
  const model::Model m = model::model_from_urdf_file(kRobots + "/humanoid23.urdf");
  const sim::SkinArm a = sim::stance_for(kRobots + "/humanoid23.urdf").forearm;
  EXPECT_EQ(a.frame, "r_forearm");
  EXPECT_EQ(a.ft, "r_upper_arm_ft");
  EXPECT_EQ(a.joints.size(), 3u);
  EXPECT_EQ(a.poke_signs[3], -1);
  EXPECT_EQ(sim::skin_arm_posture(m, a)[m.joint("r_elbow").idx_q], -1.0);
  // iCub's: its real patch's DH frame (right_forearm_V2.txt's taxels are in it), its posture within the URDF's limits.
  const model::Model icub = model::model_from_urdf_file(kRobots + "/icub/iCubGazeboV2_7.urdf");
  const sim::SkinArm ia = sim::skin_arm_for(kRobots + "/icub/iCubGazeboV2_7.urdf", "a test");
  EXPECT_EQ(ia.frame, "r_forearm_dh_frame");
  EXPECT_EQ(ia.ft, "r_arm_ft");
  EXPECT_EQ(sim::skin_arm_posture(icub, ia)[icub.joint("r_elbow").idx_q], 1.2);
  const std::string good = "soles: [a, b]\ncorners: [[0.1, 0.05], [0.1, -0.05], [-0.1, 0]]\nposture: {j: 0.1}\nsplay: {j: 1}\n";
  const std::string arm = "forearm: {frame: f, hand: h, ft: s, joints: [a, b], posture: {a: 1}, poke_joints: [a, b, c, d], ";
  EXPECT_EQ(error_of(good + arm + "poke_signs: [1, 1, 1, -1]}\n"), "no error");
  EXPECT_NE(error_of(good + arm + "poke_signs: [1, 1, 1]}\n").find("forearm.poke_signs: expected four signs"), std::string::npos);
  EXPECT_NE(error_of(good + arm + "poke_signs: [1, 1, 1, 0.5]}\n").find("forearm.poke_signs"), std::string::npos);
  EXPECT_NE(error_of(good + "forearm: {frame: f, hand: h, ft: s, joints: [], posture: {a: 1}, poke_joints: [a, b, c, d], poke_signs: [1, 1, 1, 1]}\n")
                .find("forearm.joints: expected a list"),
            std::string::npos);
  EXPECT_NE(error_of(good + "forearm: {frame: f, hand: h, joints: [a], posture: {a: 1}, poke_joints: [a, b, c, d], poke_signs: [1, 1, 1, 1]}\n")
                .find("forearm.ft: missing"),
            std::string::npos);
}
