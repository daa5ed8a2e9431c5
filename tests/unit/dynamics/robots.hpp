#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "skinwbc/model/urdf.hpp"

inline std::string robot_path(const std::string& name) { return std::string(SKINWBC_ROBOTS_DIR) + "/" + name + ".urdf"; }

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// A URDF as MuJoCo should read it beside ours: no visual, collision, gazebo or sensor elements
// (a real robot's meshes are not shipped), and our compiler settings when it has none (static
// bodies kept, so that every frame is a body to compare).
inline std::string mujoco_ready(std::string urdf) {
  for (const std::string tag : {"visual", "collision", "gazebo", "sensor"})
    for (std::size_t at; (at = urdf.find("<" + tag)) != std::string::npos;) {
      const std::size_t self = urdf.find('>', at), end = urdf.find("</" + tag + ">", at);
      if (self != std::string::npos && urdf[self - 1] == '/' && (end == std::string::npos || self < end)) urdf.erase(at, self + 1 - at);
      else if (end != std::string::npos) urdf.erase(at, end + tag.size() + 3 - at);
      else break;
    }
  if (urdf.find("<mujoco>") == std::string::npos) {
    const std::size_t robot = urdf.find('>', urdf.find("<robot"));
    urdf.insert(robot + 1, "\n  <mujoco><compiler angle=\"radian\" fusestatic=\"false\" discardvisual=\"true\" balanceinertia=\"false\"/></mujoco>");
  }
  return urdf;
}

// Each <inertial> with off-diagonal terms rewritten on its principal axes (Eigen, double): the same
// body, which MuJoCo's compiler then takes as it is. Left to diagonalise a full tensor itself,
// MuJoCo's compiler put the iCub's RNEA 9.0e-9 and M 6.9e-9 off (relative; the kinematics 2e-15),
// short of the oracle's 1e-9.
inline std::string principal_inertias(std::string urdf) {
  auto attr = [](const std::string& el, const std::string& name, double fallback) {
    const std::size_t at = el.find(" " + name + "=\"");
    return at == std::string::npos ? fallback : std::stod(el.substr(at + name.size() + 3));
  };
  auto triple = [](const std::string& el, const std::string& name) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    const std::size_t at = el.find(" " + name + "=\"");
    if (at != std::string::npos) std::sscanf(el.c_str() + at + name.size() + 3, "%lf %lf %lf", &v[0], &v[1], &v[2]);
    return v;
  };
  for (std::size_t at = 0; (at = urdf.find("<inertial>", at)) != std::string::npos;) {
    const std::size_t end = urdf.find("</inertial>", at) + 11;
    const std::string block = urdf.substr(at, end - at);
    const std::size_t o = block.find("<origin"), i = block.find("<inertia "), mm = block.find("<mass");
    if (i == std::string::npos || mm == std::string::npos) {
      at = end;
      continue;
    }
    const std::string origin = o == std::string::npos ? "" : block.substr(o, block.find('>', o) - o);
    const std::string in = block.substr(i, block.find('>', i) - i), mass = block.substr(mm, block.find('>', mm) - mm + 1);
    const Eigen::Vector3d xyz = triple(origin, "xyz"), rpy = triple(origin, "rpy");
    const Eigen::Matrix3d R0 = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
    Eigen::Matrix3d I;
    I << attr(in, "ixx", 0), attr(in, "ixy", 0), attr(in, "ixz", 0), attr(in, "ixy", 0), attr(in, "iyy", 0), attr(in, "iyz", 0), attr(in, "ixz", 0),
        attr(in, "iyz", 0), attr(in, "izz", 0);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(R0 * I * R0.transpose());
    Eigen::Matrix3d R = es.eigenvectors();
    if (R.determinant() < 0) R.col(2) = -R.col(2);
    const double r = std::atan2(R(2, 1), R(2, 2)), p = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2))), y = std::atan2(R(1, 0), R(0, 0));
    char text[600];
    std::snprintf(text, sizeof text,
                  "<inertial><origin xyz=\"%.17g %.17g %.17g\" rpy=\"%.17g %.17g %.17g\"/>%s<inertia ixx=\"%.17g\" iyy=\"%.17g\" "
                  "izz=\"%.17g\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
                  xyz[0], xyz[1], xyz[2], r, p, y, mass.c_str(), es.eigenvalues()[0], es.eigenvalues()[1], es.eigenvalues()[2]);
    urdf.replace(at, end - at, text);
    at += std::char_traits<char>::length(text);
  }
  return urdf;
}

// The same robot on a free flyer, MuJoCo's way: a "world" link and a floating joint to the root.
// A massless root link gets a 2 kg box so that it can float.
inline std::string floating_variant(std::string urdf, const std::string& root) {
  const std::string bare = "<link name=\"" + root + "\"/>";
  if (const auto at = urdf.find(bare); at != std::string::npos)
    urdf.replace(at, bare.size(),
                 "<link name=\"" + root +
                     "\"><inertial><origin xyz=\"0.01 -0.02 0.03\"/><mass value=\"2\"/>"
                     "<inertia ixx=\"0.02\" iyy=\"0.03\" izz=\"0.04\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>");
  const std::string tag = "</mujoco>";
  const auto at = urdf.find(tag) + tag.size();
  urdf.insert(at, "\n  <link name=\"world\"/>\n  <joint name=\"root_joint\" type=\"floating\"><parent link=\"world\"/><child link=\"" + root +
                      "\"/></joint>");
  return urdf;
}

// The loader's error for a URDF text ("test.urdf" in it), or "" when it loads.
inline std::string error_of(const std::string& xml) {
  try {
    skinwbc::model::model_from_urdf_string(xml, {}, "test.urdf");
  } catch (const skinwbc::model::ModelError& e) {
    return e.what();
  }
  return "";
}

// A generated many-limbed robot, for sizes: a 10 kg base with `chains` chains of `links` revolute
// links (0.5 kg, 0.1 m, axes x, y, z in turn) hanging from it, each ending in a welded frame
// "c<i>_sole". Floating, it has 6 + chains x links DoFs.
inline std::string many_limbed_robot(int chains, int links) {
  const auto inertial = [](double mass, double I) {
    return "<inertial><origin xyz=\"0 0 -0.05\"/><mass value=\"" + std::to_string(mass) + "\"/><inertia ixx=\"" + std::to_string(I) + "\" iyy=\"" +
           std::to_string(I) + "\" izz=\"" + std::to_string(I / 2) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  };
  std::string u =
      "<robot name=\"limbs" + std::to_string(chains) + "x" + std::to_string(links) + "\"><link name=\"base\">" + inertial(10, 0.2) + "</link>";
  const char* axes[] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int c = 0; c < chains; ++c) {
    std::string parent = "base";
    const double angle = 2 * M_PI * c / chains;
    for (int k = 0; k < links; ++k) {
      const std::string link = "c" + std::to_string(c) + "_l" + std::to_string(k);
      const std::string at = k == 0 ? std::to_string(0.15 * std::cos(angle)) + " " + std::to_string(0.15 * std::sin(angle)) + " 0" : "0 0 -0.1";
      u += "<joint name=\"" + link + "_j\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + link + "\"/><origin xyz=\"" + at +
           "\"/><axis xyz=\"" + axes[k % 3] + "\"/><limit lower=\"-2\" upper=\"2\" effort=\"100\" velocity=\"10\"/></joint><link name=\"" + link +
           "\">" + inertial(0.5, 0.002) + "</link>";
      parent = link;
    }
    const std::string sole = "c" + std::to_string(c) + "_sole";
    u += "<joint name=\"" + sole + "_fixed\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + sole +
         "\"/><origin xyz=\"0 0 -0.1\"/></joint><link name=\"" + sole + "\"/>";
  }
  return u + "</robot>";
}
