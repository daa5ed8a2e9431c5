// The URDF's sensors (the top-level <sensor> elements iDynTree reads) on the real iCub v2.7: the
// counts, names, joints and poses written in the file (golden values, counted from the file by
// Python's xml.etree); an F/T sensor by its name or its joint's; the raw file (meshes, Gazebo's
// elements) loading as the stripped one does. Bad sensors give a clear error. A frame welded at a
// sensor's cut gives the sensor's wrench: at rest, the weight of what lies beyond it (its mass
// summed from the file by tinyxml, not by our loader).
#include <gtest/gtest.h>

#include <tinyxml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>

#include "robots.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

namespace {
const std::string kIcub = "icub/iCubGazeboV2_7";

Model icub(bool floating = false) {
  UrdfOptions o;
  o.floating_base = floating;
  return model_from_urdf_file(robot_path(kIcub), o);
}

// An arm whose link l1 is split by the fixed joint l1_ft_sensor into l1 and l1b.
std::string arm(const std::string& sensors) {
  const char* in = R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)";
  return std::string(R"(<robot name="arm"><link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="l1">)") +
         in + R"(</link>
  <joint name="l1_ft_sensor" type="fixed"><parent link="l1"/><child link="l1b"/><origin xyz="0 0 0.1"/></joint>
  <link name="l1b">)" +
         in + "</link>" + sensors + "</robot>";
}
// The mass of `link` and of every link below it, read from the URDF's XML.
double subtree_mass(const std::string& urdf, const std::string& link) {
  TiXmlDocument doc;
  doc.Parse(urdf.c_str());
  std::map<std::string, double> mass;
  std::multimap<std::string, std::string> children;
  for (auto* l = doc.RootElement()->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const TiXmlElement* in = l->FirstChildElement("inertial");
    mass[l->Attribute("name")] = in ? std::stod(in->FirstChildElement("mass")->Attribute("value")) : 0.0;
  }
  for (auto* j = doc.RootElement()->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    children.emplace(j->FirstChildElement("parent")->Attribute("link"), j->FirstChildElement("child")->Attribute("link"));
  double total = mass.at(link);
  for (auto [c, end] = children.equal_range(link); c != end; ++c) total += subtree_mass(urdf, c->second);
  return total;
}
}  // namespace

TEST(IcubUrdf, TheRawFileLoadsAsTheStrippedOne) {
  for (const bool floating : {false, true}) {
    const Model raw = icub(floating);
    UrdfOptions o;
    o.floating_base = floating;
    const Model bare = model_from_urdf_string(mujoco_ready(read_text(robot_path(kIcub))), o);
    EXPECT_EQ(raw.nv, floating ? 38 : 32);
    EXPECT_EQ(raw.nv, bare.nv);
    EXPECT_EQ(raw.frames.size(), bare.frames.size());
    for (const char* f : {"r_forearm_dh_frame", "l_sole", "r_sole", "r_upper_arm", "r_foot"}) EXPECT_NO_THROW(raw.frame_id(f)) << f;
    Data d1(raw), d2(bare);
    const VectorX q = raw.neutral(), v = VectorX::Constant(raw.nv, 0.3), a = VectorX::Constant(raw.nv, -0.2);
    EXPECT_EQ(rnea(raw, d1, q, v, a), rnea(bare, d2, q, v, a));
    EXPECT_TRUE(raw.sensors.size() == 83 && bare.sensors.empty());  // mujoco_ready drops the sensors
  }
}

TEST(IcubUrdf, SensorsAsTheFileDeclaresThem) {
  const Model m = icub();
  ASSERT_EQ(m.sensors.size(), 83u);  // 6 force_torque, 62 accelerometers, 15 gyroscopes
  const auto count = [&](SensorType t) { return std::count_if(m.sensors.begin(), m.sensors.end(), [&](const Sensor& s) { return s.type == t; }); };
  EXPECT_EQ(count(SensorType::force_torque), 6);
  EXPECT_EQ(count(SensorType::accelerometer), 62);
  EXPECT_EQ(count(SensorType::gyroscope), 15);
  // Each F/T sensor on its fixed joint, at the joint's child link (the cut).
  const struct {
    const char *name, *joint, *child;
  } ft[] = {{"l_leg_ft", "l_leg_ft_sensor", "l_hip_3"},     {"r_leg_ft", "r_leg_ft_sensor", "r_hip_3"},
            {"l_foot_ft", "l_foot_ft_sensor", "l_foot"},    {"r_foot_ft", "r_foot_ft_sensor", "r_foot"},
            {"l_arm_ft", "l_arm_ft_sensor", "l_upper_arm"}, {"r_arm_ft", "r_arm_ft_sensor", "r_upper_arm"}};
  for (const auto& f : ft) {
    SCOPED_TRACE(f.name);
    const Sensor& s = m.ft_sensor(f.name);
    EXPECT_EQ(&m.ft_sensor(f.joint), &s);  // by its joint's name too
    EXPECT_EQ(s.joint, f.joint);
    EXPECT_EQ(m.frames[static_cast<std::size_t>(s.frame)].name, f.child);
    EXPECT_EQ(m.frames[static_cast<std::size_t>(s.frame)].joint, f.joint);
  }
  // r_arm_ft's origin, as written: xyz -0.0509 0 0.0292, rpy (0, -1.309, 0) to 1e-15.
  const Sensor& r = m.ft_sensor("r_arm_ft");
  EXPECT_NEAR((r.placement.p - Vector3(-0.05089730176650909, 0, 0.029167029620599215)).norm(), 0, 1e-15);
  EXPECT_NEAR((r.placement.R - Eigen::AngleAxisd(-1.3089970069677404, Vector3::UnitY()).toRotationMatrix()).norm(), 0, 1e-14);
  // A gyroscope on a link: root_link_ems_gyro_eb5 on root_link, rpy (-pi, 1.2915, pi).
  const Sensor& g = m.sensor("root_link_ems_gyro_eb5");
  EXPECT_EQ(g.type, SensorType::gyroscope);
  EXPECT_EQ(m.frames[static_cast<std::size_t>(g.frame)].name, "root_link");
  const Matrix3 R = (Eigen::AngleAxisd(M_PI, Vector3::UnitZ()) * Eigen::AngleAxisd(1.2915440450258353, Vector3::UnitY()) *
                     Eigen::AngleAxisd(-M_PI, Vector3::UnitX()))
                        .toRotationMatrix();
  EXPECT_NEAR((g.placement.R - R).norm(), 0, 1e-14);
  EXPECT_NEAR((g.placement.p - Vector3(0.0493308, -0.012577100000000023, -0.11569100000000002)).norm(), 0, 1e-15);
  EXPECT_EQ(m.sensor("head_imu_0").type, SensorType::accelerometer);
  EXPECT_EQ(m.frames[static_cast<std::size_t>(m.sensor("head_imu_0").frame)].name, "head");
  EXPECT_THROW(m.ft_sensor("head_imu_0"), ModelError);    // not an F/T sensor
  EXPECT_THROW(m.sensor("r_arm_ft_sensor"), ModelError);  // a joint's name, not a sensor's
}

// iCub's massless links named after the sensors give the cut's wrench: welded to the cut's child
// link (l_leg_ft on l_hip_3) or beside it at the same place (l_arm_ft, a sibling of l_upper_arm on
// l_shoulder_3). At rest: the weight of the links beyond the cut, straight up in the world.
TEST(IcubUrdf, FramesWeldedAtACutGiveTheSensorsWrench) {
  const Model m = icub();
  const std::string urdf = read_text(robot_path(kIcub));
  Data d(m);
  const VectorX q = m.neutral(), zero = VectorX::Zero(m.nv);
  rnea(m, d, q, zero, zero);
  forward_kinematics(m, d, q);  // the world placements (rnea leaves them)
  const struct {
    const char *leaf, *cut;
  } pairs[] = {{"l_leg_ft", "l_hip_3"}, {"r_leg_ft", "r_hip_3"},     {"l_foot_ft", "l_foot"},
               {"r_foot_ft", "r_foot"}, {"l_arm_ft", "l_upper_arm"}, {"r_arm_ft", "r_upper_arm"}};
  for (const auto& p : pairs) {
    SCOPED_TRACE(p.leaf);
    const int leaf = m.frame_id(p.leaf), cut = m.frame_id(p.cut);
    EXPECT_EQ(m.frames[static_cast<std::size_t>(leaf)].cut, cut);
    const Vector6 w = frame_transmitted_wrench(m, d, leaf);
    EXPECT_LT((w - frame_transmitted_wrench(m, d, cut)).norm(), 1e-12);  // both at the same place in iCub's file
    const Matrix3 R =
        (d.oMi[static_cast<std::size_t>(m.frames[static_cast<std::size_t>(leaf)].body)] * m.frames[static_cast<std::size_t>(leaf)].placement).R;
    const double weight = subtree_mass(urdf, p.cut) * 9.81;
    EXPECT_GT(weight, 3);  // a foot weighs 0.38 kg
    EXPECT_NEAR(((R * w.head<3>()) - Vector3(0, 0, weight)).norm() / weight, 0, 1e-12);
  }
}

// A frame no wrench crosses is refused with its reason: a leaf on a moving link, a link welded to
// the (fixed) world.
TEST(IcubUrdf, AFrameNoWrenchCrossesIsRefused) {
  const Model m = icub();
  Data d(m);
  rnea(m, d, m.neutral(), VectorX::Zero(m.nv), VectorX::Zero(m.nv));
  const auto reason = [&](const char* f) {
    try {
      frame_transmitted_wrench(m, d, m.frame_id(f));
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(reason("r_hand_dh_frame").find("frame 'r_hand_dh_frame': no wrench crosses it (a massless leaf on the moving link 'r_hand')"),
            std::string::npos);
  EXPECT_NE(reason("root_link").find("welded to the world"), std::string::npos);
  EXPECT_EQ(m.frames[static_cast<std::size_t>(m.frame_id("l_sole"))].cut, m.frame_id("l_foot"));  // welded to the foot sensor's child
  EXPECT_NO_THROW(require_transmitted_wrench(m, m.frame_id("r_forearm")));                        // a moving link
}

// A leaf 5 cm beyond a cut gives the cut's wrench moved there: f the same, tau - p x f.
TEST(UrdfSensors, ALeafBeyondACutGivesItsWrenchMoved) {
  const Model m = model_from_urdf_string(arm(
      R"(<link name="l1b_ft"/><joint name="l1b_ft_fixed" type="fixed"><parent link="l1b"/><child link="l1b_ft"/><origin xyz="0 0.05 0"/></joint>)"));
  Data d(m);
  VectorX q(1), v(1), a(1);
  q << 0.4, v << 0.7, a << -1.1;
  rnea(m, d, q, v, a);
  const Vector6 at_cut = frame_transmitted_wrench(m, d, m.frame_id("l1b")), at_leaf = frame_transmitted_wrench(m, d, m.frame_id("l1b_ft"));
  EXPECT_GT(at_cut.norm(), 1);
  EXPECT_LT((at_leaf.head<3>() - at_cut.head<3>()).norm(), 1e-12);
  EXPECT_LT((at_leaf.tail<3>() - (at_cut.tail<3>() - Vector3(0, 0.05, 0).cross(at_cut.head<3>()))).norm(), 1e-12);
}

TEST(UrdfSensors, AGeneratedRobotHasNone) { EXPECT_TRUE(model_from_urdf_file(robot_path("humanoid23")).sensors.empty()); }

TEST(UrdfSensors, BadSensorsAreRefused) {
  const auto ft = [](const std::string& parent, const std::string& extra = "") {
    return "<sensor name=\"s\" type=\"force_torque\">" + parent + extra + "</sensor>";
  };
  EXPECT_EQ(model_from_urdf_string(arm(ft("<parent joint=\"l1_ft_sensor\"/>"))).ft_sensor("l1_ft_sensor").name, "s");
  EXPECT_NE(error_of(arm(ft("<parent joint=\"j9\"/>"))).find("sensor 's': no joint 'j9'"), std::string::npos);
  EXPECT_NE(error_of(arm(ft("<parent joint=\"j1\"/>"))).find("joint 'j1' moves; a force_torque sensor's is fixed"), std::string::npos);
  EXPECT_NE(error_of(arm(ft("<parent link=\"l1\"/>"))).find("needs <parent joint="), std::string::npos);
  EXPECT_NE(error_of(arm(ft("<parent joint=\"l1_ft_sensor\"/>") + ft("<parent joint=\"l1_ft_sensor\"/>"))).find("declared twice"), std::string::npos);
  EXPECT_NE(
      error_of(arm(ft("<parent joint=\"l1_ft_sensor\"/>", "<origin xyz=\"0 nan 0\"/>"))).find("origin xyz: '0 nan 0' is not three finite numbers"),
      std::string::npos);
  EXPECT_NE(error_of(arm(ft("<parent joint=\"l1_ft_sensor\"/>", "<origin rpy=\"0 0\"/>"))).find("origin rpy"), std::string::npos);
  EXPECT_NE(error_of(arm("<sensor name=\"a\" type=\"accelerometer\"><parent link=\"l7\"/></sensor>")).find("sensor 'a': no link 'l7'"),
            std::string::npos);
  EXPECT_NE(error_of(arm("<sensor type=\"gyroscope\"/>")).find("a <sensor> without a name"), std::string::npos);
  // A type we do not model (a camera) is left out, not refused.
  EXPECT_TRUE(model_from_urdf_string(arm("<sensor name=\"cam\" type=\"camera\"><parent link=\"l1\"/></sensor>")).sensors.empty());
}
