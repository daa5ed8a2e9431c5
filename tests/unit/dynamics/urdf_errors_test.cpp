// Bad URDF gives a clear error, never a crash or a silently wrong model.
#include <gtest/gtest.h>

#include "robots.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

namespace {
const char* kArm = R"(<robot name="arm"><link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="l1">INERTIAL</link></robot>)";
std::string arm(const std::string& inertial, const std::string& type = "revolute") {
  std::string s = kArm;
  s.replace(s.find("INERTIAL"), 8, inertial);
  s.replace(s.find("revolute"), 8, type);
  return s;
}
const char* kGood = R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)";
}  // namespace

TEST(UrdfErrors, GoodArmLoads) {
  const Model m = model_from_urdf_string(arm(kGood));
  EXPECT_EQ(m.nv, 1);
  EXPECT_EQ(m.frames.size(), 2u);
}

TEST(UrdfErrors, MissingInertia) { EXPECT_NE(error_of(arm("")).find("link 'l1' moves but has no <inertial>"), std::string::npos); }

TEST(UrdfErrors, NaN) {
  std::string bad = kGood;
  bad.replace(bad.find("ixx=\"1\""), 7, "ixx=\"nan\"");
  const std::string e = error_of(arm(bad));
  EXPECT_NE(e.find("test.urdf"), std::string::npos) << e;
  EXPECT_TRUE(e.find("non-finite") != std::string::npos || e.find("not a valid URDF") != std::string::npos) << e;
}

TEST(UrdfErrors, UnknownAndUnsupportedJointTypes) {
  EXPECT_NE(error_of(arm(kGood, "screw")).find("not a valid URDF"), std::string::npos);
  EXPECT_NE(error_of(arm(kGood, "planar")).find("unsupported joint type"), std::string::npos);
  EXPECT_NE(error_of(arm(kGood, "floating")).find("floating joint is allowed only"), std::string::npos);
}

TEST(UrdfErrors, Loops) {
  // l1 has two parents: urdfdom refuses the tree.
  const std::string loop = R"(<robot name="loop"><link name="base"/>
    <joint name="a" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
    <joint name="b" type="revolute"><parent link="l2"/><child link="l1"/><axis xyz="0 0 1"/></joint>
    <joint name="c" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/></joint>
    <link name="l1">)" + std::string(kGood) +
                           R"(</link><link name="l2">)" + kGood + "</link></robot>";
  EXPECT_NE(error_of(loop).find("not a valid URDF"), std::string::npos) << error_of(loop);
}

TEST(UrdfErrors, ZeroAxisAndMissingFile) {
  std::string s = arm(kGood);
  s.replace(s.find("0 0 1"), 5, "0 0 0");
  EXPECT_NE(error_of(s).find("axis is zero"), std::string::npos);
  try {
    model_from_urdf_file("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}
