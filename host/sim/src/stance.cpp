#include "skinwbc/sim/stance.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/rt/yaml_reader.hpp"
#include "skinwbc/sim/scenario_file.hpp"

namespace skinwbc::sim {

namespace {
using Reader = rt::YamlReader<ScenarioError>;

std::map<std::string, double> joint_map(const Reader& rd, const YAML::Node& n, const std::string& key, double lo, double hi) {
  if (!n.IsMap()) rd.fail(n, key, "expected a map of JOINT: value");
  std::map<std::string, double> out;
  for (const auto& kv : n) {
    const std::string j = rd.nonempty_text(kv.first, key);
    if (!out.emplace(j, rd.number(kv.second, key + "." + j, lo, hi)).second) rd.fail(kv.first, key, "joint '" + j + "' twice");
  }
  return out;
}
}  // namespace

std::string stance_path(const std::string& urdf_path) {
  const auto dot = urdf_path.rfind(".urdf");
  return (dot == std::string::npos ? urdf_path : urdf_path.substr(0, dot)) + ".stance.yaml";
}

Stance read_stance(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ScenarioError(path + ": cannot open the robot's stance file (its standing posture and soles)");
  std::stringstream text;
  text << f.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Reader rd(path);
  if (!root || !root.IsMap()) throw ScenarioError(path + ": not a stance (expected a map of keys)");
  rd.keys(root, "stance", {"soles", "corners", "posture", "splay", "wall_push", "arms_forward", "forearm"}, {"soles", "corners", "posture", "splay"});
  Stance s;
  const YAML::Node soles = root["soles"];
  if (!soles.IsSequence() || soles.size() != 2) rd.fail(soles, "soles", "expected [LEFT, RIGHT]: two frames");
  for (std::size_t k = 0; k < 2; ++k) s.soles[k] = rd.nonempty_text(soles[k], "soles");
  const YAML::Node corners = root["corners"];
  if (!corners.IsSequence() || corners.size() < 3 || corners.size() > 8) rd.fail(corners, "corners", "expected 3 to 8 corners [x, y]");
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const YAML::Node c = corners[k];
    const std::string key = "corners[" + std::to_string(k) + "]";
    if (!c.IsSequence() || c.size() != 2) rd.fail(c, key, "expected [x, y] (m, in the sole's frame)");
    s.corners.emplace_back(rd.number(c[0], key, -1, 1), rd.number(c[1], key, -1, 1), 0.0);
  }
  s.posture = joint_map(rd, root["posture"], "posture", -2 * M_PI, 2 * M_PI);
  s.splay = joint_map(rd, root["splay"], "splay", -1, 1);
  for (const auto& [j, sign] : s.splay)
    if (sign != 1 && sign != -1) rd.fail(root["splay"], "splay." + j, "1 or -1");
  if (const YAML::Node w = root["wall_push"]) {
    rd.keys(w, "wall_push", {"hand", "posture"}, {"hand", "posture"});
    s.hand = rd.nonempty_text(w["hand"], "wall_push.hand");
    s.wall_push = joint_map(rd, w["posture"], "wall_push.posture", -2 * M_PI, 2 * M_PI);
  }
  if (const YAML::Node a = root["arms_forward"]) {
    rd.keys(a, "arms_forward", {"wall", "circle", "head", "posture"}, {"wall", "circle", "head", "posture"});
    ArmsForward& af = s.arms_forward;
    af.wall = rd.nonempty_text(a["wall"], "arms_forward.wall");
    af.circle = rd.nonempty_text(a["circle"], "arms_forward.circle");
    af.head = rd.nonempty_text(a["head"], "arms_forward.head");
    for (const auto& ja : joint_map(rd, a["posture"], "arms_forward.posture", -2 * M_PI, 2 * M_PI)) af.posture.push_back(ja);
  }
  if (const YAML::Node a = root["forearm"]) {
    rd.keys(a, "forearm", {"frame", "hand", "ft", "joints", "posture", "poke_joints", "poke_signs"},
            {"frame", "hand", "ft", "joints", "posture", "poke_joints", "poke_signs"});
    SkinArm& sa = s.forearm;
    sa.frame = rd.nonempty_text(a["frame"], "forearm.frame");
    sa.hand = rd.nonempty_text(a["hand"], "forearm.hand");
    sa.ft = rd.nonempty_text(a["ft"], "forearm.ft");
    const YAML::Node j = a["joints"];
    if (!j.IsSequence() || j.size() == 0) rd.fail(j, "forearm.joints", "expected a list of the force-controlled joints");
    for (std::size_t i = 0; i < j.size(); ++i) sa.joints.push_back(rd.nonempty_text(j[i], "forearm.joints"));
    for (const auto& [joint, angle] : joint_map(rd, a["posture"], "forearm.posture", -2 * M_PI, 2 * M_PI)) sa.posture.emplace_back(joint, angle);
    const YAML::Node pj = a["poke_joints"], ps = a["poke_signs"];
    if (!pj.IsSequence() || pj.size() != 4) rd.fail(pj, "forearm.poke_joints", "expected Table 2.1's four joints [j0, j1, j2, j3]");
    if (!ps.IsSequence() || ps.size() != 4) rd.fail(ps, "forearm.poke_signs", "expected four signs, 1 or -1");
    for (std::size_t k = 0; k < 4; ++k) {
      sa.poke_joints[k] = rd.nonempty_text(pj[k], "forearm.poke_joints");
      sa.poke_signs[k] = rd.number(ps[k], "forearm.poke_signs", -1, 1);
      if (sa.poke_signs[k] != 1 && sa.poke_signs[k] != -1) rd.fail(ps[k], "forearm.poke_signs", "1 or -1");
    }
  }
  return s;
}

model::VectorX standing_posture(const model::Model& m, const Stance& s, double splay, bool wall_push) {
  const auto joint = [&](const std::string& name) -> const model::Joint& {
    try {
      return m.joint(name);
    } catch (const model::ModelError&) {
      throw ScenarioError(m.name + ": the stance names joint '" + name + "', which the model lacks");
    }
  };
  if (s.soles[0].empty()) throw ScenarioError(m.name + ": no stance given (sim::stance_for(its URDF): ROBOT.stance.yaml)");
  if (wall_push && s.hand.empty()) throw ScenarioError(m.name + ": its stance has no wall_push (the hand and its posture)");
  model::VectorX q = m.neutral();
  for (int i = 1; i <= m.nbodies(); ++i) {  // zero, or the nearest limit
    const model::Joint& j = m.joints[static_cast<std::size_t>(i)];
    if (j.type != model::JointType::free_flyer && j.lower < j.upper) q[j.idx_q] = std::min(std::max(0.0, j.lower), j.upper);
  }
  for (const auto& [name, angle] : s.posture) q[joint(name).idx_q] = angle;
  if (wall_push)
    for (const auto& [name, angle] : s.wall_push) q[joint(name).idx_q] = angle;
  for (const auto& [name, sign] : s.splay) q[joint(name).idx_q] += sign * splay;
  for (int i = 1; i <= m.nbodies(); ++i) {
    const model::Joint& j = m.joints[static_cast<std::size_t>(i)];
    if (j.type != model::JointType::free_flyer && j.lower < j.upper && (q[j.idx_q] < j.lower - 1e-12 || q[j.idx_q] > j.upper + 1e-12))
      throw ScenarioError(m.name + ": the stance puts joint '" + j.name + "' at " + std::to_string(q[j.idx_q]) + " rad, outside its limits [" +
                          std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
  }
  std::array<int, 2> soles{};
  for (std::size_t k = 0; k < 2; ++k) {
    try {
      soles[k] = m.frame_id(s.soles[k]);
    } catch (const model::ModelError&) {
      throw ScenarioError(m.name + ": the stance's sole '" + s.soles[k] + "' is not a frame of the model");
    }
  }
  if (m.floating()) {
    model::Data d(m);
    model::forward_kinematics(m, d, q);
    const model::Vector3 mid = 0.5 * (model::frame_placement(m, d, soles[0]).p + model::frame_placement(m, d, soles[1]).p);
    q.head<3>() -= mid;  // the world origin between the soles, on the ground
  }
  return q;
}

model::VectorX posture_on_neutral(const model::Model& m, const JointAngles& angles, const std::string& what) {
  model::VectorX q = m.neutral();
  for (const auto& [name, angle] : angles) {
    const model::Joint* j = nullptr;
    for (const auto& k : m.joints)
      if (k.name == name) j = &k;
    if (!j) throw ScenarioError(m.name + ": " + what + " names joint '" + name + "', which the model lacks");
    if (j->lower < j->upper && !(angle >= j->lower && angle <= j->upper))
      throw ScenarioError(m.name + ": " + what + " puts joint '" + name + "' at " + std::to_string(angle) + " rad, outside its limits [" +
                          std::to_string(j->lower) + ", " + std::to_string(j->upper) + "]");
    q[j->idx_q] = angle;
  }
  return q;
}

SkinArm skin_arm_for(const std::string& urdf_path, const std::string& what) {
  const SkinArm a = stance_for(urdf_path).forearm;
  if (a.frame.empty()) throw ScenarioError(stance_path(urdf_path) + ": no forearm: (the arm with the skin; " + what + ")");
  return a;
}

model::VectorX skin_arm_posture(const model::Model& m, const SkinArm& a) {
  if (a.frame.empty()) throw ScenarioError(m.name + ": its stance has no forearm (the arm with the skin patch)");
  return posture_on_neutral(m, a.posture, "forearm.posture");
}

}  // namespace skinwbc::sim
