#pragma once
#include <fstream>
#include <sstream>
#include <string>

inline std::string robot_path(const std::string& name) { return std::string(SKINWBC_ROBOTS_DIR) + "/" + name + ".urdf"; }

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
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
