#include "skinwbc/model/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>

namespace skinwbc::model {
namespace {

// Collects urdfdom's console messages so that they end up in our error text.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

bool finite(double x) { return std::isfinite(x); }

SE3 to_se3(const urdf::Pose& p) {
  SE3 M;
  const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  M.R = q.normalized().toRotationMatrix();
  M.p = Vector3(p.position.x, p.position.y, p.position.z);
  return M;
}

bool finite(const urdf::Pose& p) {
  return finite(p.position.x) && finite(p.position.y) && finite(p.position.z) && finite(p.rotation.x) && finite(p.rotation.y) &&
         finite(p.rotation.z) && finite(p.rotation.w);
}

Inertia to_inertia(const urdf::Inertial& in, const std::string& where) {
  const double v[] = {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
  for (double x : v)
    if (!finite(x)) throw ModelError(where + ": inertial has a non-finite value");
  if (!finite(in.origin)) throw ModelError(where + ": inertial origin has a non-finite value");
  if (in.mass < 0) throw ModelError(where + ": negative mass");
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  // A physical rigid body: principal moments a, b, c >= 0 with a + b >= c (a body's mass lies
  // within its extent), whether the link moves, is welded to another or floats. MuJoCo refuses
  // the same.
  const Vector3 e = Eigen::SelfAdjointEigenSolver<Matrix3>(I).eigenvalues();  // ascending
  const double tol = 1e-9 * std::max(1.0, e[2]);
  if (e[0] < -tol) throw ModelError(where + ": inertia not positive semi-definite (principal moment " + std::to_string(e[0]) + ")");
  if (e[0] + e[1] < e[2] - tol)
    throw ModelError(where + ": inertia breaks the triangle inequality (principal moments " + std::to_string(e[0]) + " + " + std::to_string(e[1]) +
                     " < " + std::to_string(e[2]) + "): no rigid body has it");
  if (in.mass == 0 && e[2] > 0) throw ModelError(where + ": rotational inertia without mass");
  const SE3 o = to_se3(in.origin);
  return {in.mass, o.p, o.R * I * o.R.transpose()};
}

// The offset of the first byte that is not well-formed UTF-8 (or is NUL), or npos.
std::size_t first_bad_utf8(const std::string& t) {
  const auto* b = reinterpret_cast<const unsigned char*>(t.data());
  for (std::size_t i = 0, n = t.size(); i < n;) {
    const unsigned c = b[i];
    const int len = c == 0 ? 0 : c < 0x80 ? 1 : (c >> 5) == 0x6 && c >= 0xC2 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E && c <= 0xF4 ? 4 : 0;
    if (len == 0 || i + static_cast<std::size_t>(len) > n) return i;
    for (int k = 1; k < len; ++k)
      if ((b[i + static_cast<std::size_t>(k)] >> 6) != 0x2) return i;
    i += static_cast<std::size_t>(len);
  }
  return std::string::npos;
}

// "a b c" as three finite numbers, or a ModelError.
Vector3 three_numbers(const char* text, const std::string& where) {
  Vector3 v = Vector3::Zero();
  if (!text) return v;
  std::istringstream in(text);
  in >> v[0] >> v[1] >> v[2];
  std::string rest;
  if (in.fail() || (in >> rest) || !v.allFinite()) throw ModelError(where + ": '" + text + "' is not three finite numbers");
  return v;
}

// The top-level <sensor> elements (iDynTree's): force_torque on a fixed joint, accelerometer and
// gyroscope on a link. Other types (cameras, ...) are left out; Gazebo's copies inside <gazebo>
// are not read.
void read_sensors(const std::string& xml, Model& m, const std::string& where0) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return;  // urdfdom accepted it: nothing more to read
  for (const TiXmlElement* e = robot->FirstChildElement("sensor"); e; e = e->NextSiblingElement("sensor")) {
    const char* name = e->Attribute("name");
    const char* type = e->Attribute("type");
    if (!name || !*name) throw ModelError(where0 + "a <sensor> without a name");
    const std::string w = where0 + "sensor '" + std::string(name) + "'";
    if (!type) throw ModelError(w + ": no type");
    Sensor s;
    s.name = name;
    const std::string t = type;
    if (t == "force_torque") s.type = SensorType::force_torque;
    else if (t == "accelerometer") s.type = SensorType::accelerometer;
    else if (t == "gyroscope") s.type = SensorType::gyroscope;
    else continue;
    for (const auto& o : m.sensors)
      if (o.name == s.name) throw ModelError(w + ": declared twice");
    const TiXmlElement* parent = e->FirstChildElement("parent");
    const char* joint = parent ? parent->Attribute("joint") : nullptr;
    const char* link = parent ? parent->Attribute("link") : nullptr;
    if (s.type == SensorType::force_torque) {
      if (!joint) throw ModelError(w + ": a force_torque sensor needs <parent joint=\"...\"/> (the fixed joint that splits its link)");
      s.joint = joint;
      for (std::size_t f = 0; f < m.frames.size() && s.frame < 0; ++f)
        if (m.frames[f].joint == s.joint) s.frame = static_cast<int>(f);
      if (s.frame < 0) {
        for (int j = 1; j <= m.nbodies(); ++j)
          if (m.joints[static_cast<std::size_t>(j)].name == s.joint)
            throw ModelError(w + ": joint '" + s.joint + "' moves; a force_torque sensor's is fixed");
        throw ModelError(w + ": no joint '" + s.joint + "'");
      }
    } else {
      if (!link) throw ModelError(w + ": needs <parent link=\"...\"/>");
      for (std::size_t f = 0; f < m.frames.size() && s.frame < 0; ++f)
        if (m.frames[f].name == link) s.frame = static_cast<int>(f);
      if (s.frame < 0) throw ModelError(w + ": no link '" + std::string(link) + "'");
    }
    if (const TiXmlElement* o = e->FirstChildElement("origin")) {
      s.placement.p = three_numbers(o->Attribute("xyz"), w + ": origin xyz");
      const Vector3 rpy = three_numbers(o->Attribute("rpy"), w + ": origin rpy");
      s.placement.R =
          (Eigen::AngleAxisd(rpy[2], Vector3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vector3::UnitY()) * Eigen::AngleAxisd(rpy[0], Vector3::UnitX()))
              .toRotationMatrix();
    }
    m.sensors.push_back(std::move(s));
  }
}
}  // namespace

Model model_from_urdf_string(const std::string& xml, const UrdfOptions& opt, const std::string& origin) {
  // TinyXML (under urdfdom) reads past the end of a text that ends inside a UTF-8 sequence: only
  // well-formed UTF-8 without NUL bytes goes on to it.
  if (const std::size_t at = first_bad_utf8(xml); at != std::string::npos)
    throw ModelError(origin + ": not UTF-8 text (byte " + std::to_string(at) + ")");
  static std::mutex mu;  // console_bridge's handler is global
  urdf::ModelInterfaceSharedPtr urdf;
  std::string messages;
  {
    std::lock_guard<std::mutex> lock(mu);
    Capture capture;
    console_bridge::useOutputHandler(&capture);
    urdf = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
    messages = capture.errors;
  }
  // urdfdom may log an error and go on with defaults (e.g. a zeroed inertial): refuse that too.
  if (!urdf || !messages.empty()) throw ModelError(origin + ": not a valid URDF" + (messages.empty() ? "" : ": " + messages));
  const auto root = urdf->getRoot();
  if (!root) throw ModelError(origin + ": no root link");

  Model m;
  m.name = urdf->getName();
  const std::string where0 = origin + ": ";

  // link placement in its moving body
  struct Place {
    int body;
    SE3 M;
  };
  std::set<std::string> visited;
  // Fixed links hanging from the world (a fixed base and what is welded to it) count in the
  // robot's mass and COM, though no joint moves them.
  Inertia world_inertia;
  auto world_or_body_inertia = [&](int body) -> Inertia& { return body == 0 ? world_inertia : m.inertias[static_cast<std::size_t>(body)]; };

  // Visits the links below `link`; returns the inertia merged into at.body below it (body frame).
  std::function<Inertia(const urdf::LinkConstSharedPtr&, Place)> visit = [&](const urdf::LinkConstSharedPtr& link, Place at) {
    Inertia merged;
    if (!visited.insert(link->name).second) throw ModelError(where0 + "kinematic loop through link '" + link->name + "'");
    for (const auto& child : link->child_links) {
      const auto& joint = child->parent_joint;
      const std::string jw = where0 + "joint '" + joint->name + "'";
      if (!finite(joint->parent_to_joint_origin_transform)) throw ModelError(jw + ": origin has a non-finite value");
      const SE3 origin_M = at.M * to_se3(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        Inertia distal;
        if (child->inertial) {
          distal = to_inertia(*child->inertial, where0 + "link '" + child->name + "'").transformed(origin_M);
          world_or_body_inertia(at.body) = world_or_body_inertia(at.body) + distal;
        }
        const std::size_t frame = m.frames.size();
        m.add_frame({child->name, at.body, origin_M, FrameKind::fixed, {}, {}, joint->name});
        const int first_new_body = m.nbodies() + 1;
        distal = distal + visit(child, {at.body, origin_M});
        m.frames[frame].distal = distal;
        for (int b = first_new_body; b <= m.nbodies(); ++b)
          if (m.joints[static_cast<std::size_t>(b)].parent == at.body) m.frames[frame].distal_bodies.push_back(b);
        merged = merged + distal;
        continue;
      }
      Joint j;
      j.name = joint->name;
      j.parent = at.body;
      j.placement = origin_M;
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: j.type = JointType::revolute; break;
        case urdf::Joint::PRISMATIC: j.type = JointType::prismatic; break;
        case urdf::Joint::FLOATING:
          if (link->name == "world" && at.body == 0 && !link->parent_joint) {
            j.type = JointType::free_flyer;
            break;
          }
          throw ModelError(jw + ": a floating joint is allowed only from the root link 'world'");
        default: throw ModelError(jw + ": unsupported joint type (planar or unknown)");
      }
      if (j.type != JointType::free_flyer) {
        const Vector3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-9) throw ModelError(jw + ": axis is zero or non-finite");
        j.axis = axis.normalized();
        if (joint->limits && joint->type != urdf::Joint::CONTINUOUS) {
          j.lower = joint->limits->lower, j.upper = joint->limits->upper;
          j.velocity_limit = joint->limits->velocity, j.effort_limit = joint->limits->effort;
          if (!finite(j.lower) || !finite(j.upper) || j.lower > j.upper) throw ModelError(jw + ": bad limits");
        }
      }
      if (!child->inertial) throw ModelError(where0 + "link '" + child->name + "' moves but has no <inertial>");
      const Inertia in = to_inertia(*child->inertial, where0 + "link '" + child->name + "'");
      if (!(in.mass > 0) || Eigen::SelfAdjointEigenSolver<Matrix3>(in.I).eigenvalues().minCoeff() < -1e-12)
        throw ModelError(where0 + "link '" + child->name + "' moves but its mass is not positive or its inertia not positive semi-definite");
      const int b = m.add_body(j, in, child->name);
      m.add_frame({child->name, b, SE3::identity(), FrameKind::body, {}, {}, {}});
      visit(child, {b, SE3::identity()});
    }
    return merged;
  };

  if (opt.floating_base && root->name != "world") {
    if (!root->inertial) throw ModelError(where0 + "root link '" + root->name + "' has no <inertial>");
    Joint ff;
    ff.name = "root_joint";
    ff.type = JointType::free_flyer;
    const int b = m.add_body(ff, to_inertia(*root->inertial, where0 + "link '" + root->name + "'"), root->name);
    m.add_frame({root->name, b, SE3::identity(), FrameKind::body, {}, {}, {}});
    visit(root, {b, SE3::identity()});
  } else {
    m.add_frame({root->name, 0, SE3::identity(), FrameKind::fixed, {}, {}, {}});
    if (root->inertial) world_inertia = to_inertia(*root->inertial, where0 + "link '" + root->name + "'");
    visit(root, {0, SE3::identity()});
  }
  if (m.nbodies() <= 0) throw ModelError(where0 + "the robot has no moving joint");  // -1: no body added at all
  m.inertias[0] = world_inertia;
  m.finalize();
  // Frame::cut: a moving link and a cut with something beyond it report their own joint's wrench.
  // A massless leaf reports a cut's when it is welded to the cut's child link (iCub's l_leg_ft on
  // l_hip_3) or stands exactly at the cut on its parent's side (l_arm_ft beside l_upper_arm);
  // a frame welded to the world, or any other leaf, none.
  const auto is_cut = [](const Frame& f) { return f.kind == FrameKind::body || (f.body != 0 && (f.distal.mass > 0 || !f.distal_bodies.empty())); };
  for (std::size_t f = 0; f < m.frames.size(); ++f)
    if (is_cut(m.frames[f])) m.frames[f].cut = static_cast<int>(f);
  for (Frame& fr : m.frames) {  // parents come before their children
    if (fr.cut >= 0 || fr.body == 0) continue;
    const Frame& parent = m.frames[static_cast<std::size_t>(m.frame_id(urdf->getJoint(fr.joint)->parent_link_name))];
    if (parent.kind == FrameKind::fixed && parent.cut >= 0) {
      fr.cut = parent.cut;
      continue;
    }
    for (std::size_t c = 0; c < m.frames.size(); ++c) {
      const Frame& cut = m.frames[c];
      if (cut.kind == FrameKind::fixed && cut.cut == static_cast<int>(c) && cut.body == fr.body &&
          (cut.placement.p - fr.placement.p).norm() < 1e-12 && (cut.placement.R - fr.placement.R).norm() < 1e-12)
        fr.cut = static_cast<int>(c);
    }
  }
  read_sensors(xml, m, where0);
  return m;
}

Model model_from_urdf_file(const std::string& path, const UrdfOptions& opt) {
  std::ifstream f(path);
  if (!f) throw ModelError(path + ": cannot open");
  std::stringstream s;
  s << f.rdbuf();
  return model_from_urdf_string(s.str(), opt, path);
}

}  // namespace skinwbc::model
