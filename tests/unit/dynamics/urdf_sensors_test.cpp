// The URDF's sensors (the top-level <sensor> elements iDynTree reads) on the real iCub v2.7: the
// counts, names, joints and poses written in the file (golden values, counted from the file by
// Python's xml.etree); an F/T sensor by its name or its joint's; the raw file (meshes, Gazebo's
// elements) loading as the stripped one does. Bad sensors give a clear error.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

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
