// skinwbc-mjcf-twin: writes the MJCF twin of a URDF robot, as MuJoCo compiles it. With --floating
// the robot gets a free joint at its root (MuJoCo's "world" link + floating joint convention).
// With --bare a real robot's URDF loads without its meshes: its visual, collision, Gazebo and
// sensor elements are dropped, and a URDF without a <mujoco> block gets ours (static bodies kept).
#include "skinwbc/cli.hpp"
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {
// Drops every <tag ...>...</tag> and <tag .../>; false when one is not closed.
bool drop_elements(std::string& urdf, const std::string& tag) {
  for (std::size_t at; (at = urdf.find("<" + tag)) != std::string::npos;) {
    const std::size_t self = urdf.find('>', at), end = urdf.find("</" + tag + ">", at);
    if (self == std::string::npos) return false;
    if (urdf[self - 1] == '/' && (end == std::string::npos || self < end)) urdf.erase(at, self + 1 - at);
    else if (end != std::string::npos) urdf.erase(at, end + tag.size() + 3 - at);
    else return false;
  }
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the MJCF twin of a URDF robot (MuJoCo compiles the URDF, then saves MJCF)."};
  std::string in, out, root;
  bool floating = false, bare = false;
  app.add_option("urdf", in, "input URDF")->required()->check(CLI::ExistingFile);
  app.add_option("mjcf", out, "output MJCF")->required();
  app.add_flag("--floating", floating, "put the robot on a free joint");
  app.add_flag("--bare", bare, "drop visual, collision, gazebo and sensor elements; add a <mujoco> block if none");
  app.add_option("--root", root, "root link for --floating (default: the URDF's first link)");
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;

  std::ifstream f(in);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string urdf = ss.str();
  if (bare) {
    for (const char* tag : {"visual", "collision", "gazebo", "sensor"})
      if (!drop_elements(urdf, tag)) {
        std::cerr << "skinwbc-mjcf-twin: " << in << ": a <" << tag << "> element is not closed\n";
        return 1;
      }
    if (urdf.find("<mujoco>") == std::string::npos) {
      const std::size_t robot = urdf.find("<robot");
      if (robot == std::string::npos) {
        std::cerr << "skinwbc-mjcf-twin: " << in << ": no <robot> element\n";
        return 1;
      }
      urdf.insert(urdf.find('>', robot) + 1,
                  "\n  <mujoco><compiler angle=\"radian\" fusestatic=\"false\" discardvisual=\"true\" balanceinertia=\"false\"/></mujoco>");
    }
  }
  if (floating) {
    if (root.empty()) {
      const auto at = urdf.find("<link name=\"");
      if (at == std::string::npos) {
        std::cerr << "skinwbc-mjcf-twin: " << in << ": no <link>\n";
        return 1;
      }
      root = urdf.substr(at + 12, urdf.find('"', at + 12) - at - 12);
    }
    const std::string tag = "</mujoco>";
    const auto at = urdf.find(tag);
    if (at == std::string::npos) {
      std::cerr << "skinwbc-mjcf-twin: " << in << ": needs a <mujoco> compiler block\n";
      return 1;
    }
    urdf.insert(at + tag.size(), "\n  <link name=\"world\"/>\n  <joint name=\"root_joint\" type=\"floating\"><parent link=\"world\"/><child link=\"" +
                                     root + "\"/></joint>");
  }
  char tmpl[] = "/tmp/skinwbc_twinXXXXXX.urdf";
  const int fd = mkstemps(tmpl, 5);
  if (fd < 0 || write(fd, urdf.data(), urdf.size()) != static_cast<ssize_t>(urdf.size())) {
    std::perror("skinwbc-mjcf-twin: temporary file");
    return 1;
  }
  close(fd);
  char err[1000] = "";
  // MuJoCo may warn and go on with a default (a zeroed origin, say): a twin built on a warning is
  // not the robot, so a warning refuses it as an error does.
  static std::string warned;
  mju_user_warning = [](const char* msg) { warned += (warned.empty() ? "" : "; ") + std::string(msg); };
  mjModel* m = mj_loadXML(tmpl, nullptr, err, sizeof err);
  std::remove(tmpl);
  if (!m) {
    std::cerr << "skinwbc-mjcf-twin: MuJoCo refused " << in << ": " << err << "\n";
    return 1;
  }
  if (err[0] || !warned.empty()) {
    std::cerr << "skinwbc-mjcf-twin: MuJoCo warned about " << in << ": " << (err[0] ? err : warned.c_str()) << "; no twin written\n";
    mj_deleteModel(m);
    return 1;
  }
  const int ok = mj_saveLastXML(out.c_str(), m, err, sizeof err);
  std::printf("%s: nq %d, nv %d, %d bodies%s\n", out.c_str(), m->nq, m->nv, m->nbody, floating ? ", floating" : "");
  mj_deleteModel(m);
  if (!ok) {
    std::cerr << "skinwbc-mjcf-twin: cannot save " << out << ": " << err << "\n";
    return 1;
  }
  return 0;
}
