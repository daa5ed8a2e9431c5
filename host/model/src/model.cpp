#include "skinwbc/model/model.hpp"

#include <cmath>

namespace skinwbc::model {

int Model::frame_id(const std::string& n) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == n) return static_cast<int>(i);
  throw ModelError("model '" + name + "' has no frame '" + n + "'");
}

int Model::body_id(const std::string& n) const {
  for (std::size_t i = 1; i < body_names.size(); ++i)
    if (body_names[i] == n) return static_cast<int>(i);
  throw ModelError("model '" + name + "' has no body '" + n + "'");
}

const Joint& Model::joint(const std::string& n) const {
  for (std::size_t i = 1; i < joints.size(); ++i)
    if (joints[i].name == n) return joints[i];
  throw ModelError("model '" + name + "' has no joint '" + n + "'");
}

const Sensor& Model::sensor(const std::string& n) const {
  for (const auto& s : sensors)
    if (s.name == n) return s;
  throw ModelError("model '" + name + "' has no sensor '" + n + "'");
}

const Sensor& Model::ft_sensor(const std::string& n) const {
  for (const auto& s : sensors)
    if (s.type == SensorType::force_torque && (s.name == n || s.joint == n)) return s;
  throw ModelError("model '" + name + "' has no force_torque sensor named '" + n + "' (by its name or its joint's)");
}

double Model::total_mass() const {
  double m = 0;
  for (const auto& in : inertias) m += in.mass;  // [0]: what is welded to the world
  return m;
}

VectorX Model::neutral() const {
  VectorX q = VectorX::Zero(nq);
  if (floating()) q[6] = 1.0;
  return q;
}

int Model::add_body(const Joint& j, const Inertia& inertia, const std::string& body_name) {
  if (joints.empty()) {
    joints.emplace_back();
    inertias.emplace_back();
    body_names.emplace_back("world");
  }
  if (j.parent < 0 || j.parent >= static_cast<int>(joints.size())) throw ModelError("body '" + body_name + "': parent must be added first");
  if (j.type == JointType::free_flyer && j.parent != 0) throw ModelError("body '" + body_name + "': a free flyer must be the root");
  Joint jj = j;
  if (jj.axis.norm() > 0) jj.axis.normalize();
  const Matrix3 K = skew(jj.axis);
  jj.R_axis = j.placement.R * K;
  jj.R_axis2 = jj.R_axis * K;
  jj.principal_axis = -1;
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(j.axis[k]) - 1.0) < 1e-15 && j.axis.norm() < 1.0 + 1e-15) {
      jj.principal_axis = k;
      jj.axis_sign = j.axis[k] > 0 ? 1.0 : -1.0;
    }
  jj.nq = j.type == JointType::free_flyer ? 7 : 1;
  jj.nv = j.type == JointType::free_flyer ? 6 : 1;
  jj.idx_q = nq;
  jj.idx_v = nv;
  nq += jj.nq;
  nv += jj.nv;
  joints.push_back(jj);
  inertias.push_back(inertia);
  body_names.push_back(body_name);
  return nbodies();
}

void Model::finalize() {
  const int nb = nbodies();
  parents.assign(static_cast<std::size_t>(nb + 1), 0);
  idx_vs.assign(static_cast<std::size_t>(nb + 1), 0);
  nvs.assign(static_cast<std::size_t>(nb + 1), 0);
  for (int i = 1; i <= nb; ++i) {
    parents[static_cast<std::size_t>(i)] = joints[static_cast<std::size_t>(i)].parent;
    idx_vs[static_cast<std::size_t>(i)] = joints[static_cast<std::size_t>(i)].idx_v;
    nvs[static_cast<std::size_t>(i)] = joints[static_cast<std::size_t>(i)].nv;
  }
  sc_q.clear();
  sc_sign.clear();
  for (int i = 1; i <= nb; ++i) {
    Joint& j = joints[static_cast<std::size_t>(i)];
    j.idx_sc = -1;
    if (j.type != JointType::revolute) continue;
    j.idx_sc = static_cast<int>(sc_q.size());
    sc_q.push_back(j.idx_q);
    sc_sign.push_back(j.principal_axis >= 0 ? j.axis_sign : 1.0);
  }
  subtree_end.assign(static_cast<std::size_t>(nb + 1), 0);
  for (int i = nb; i >= 0; --i) subtree_end[static_cast<std::size_t>(i)] = i + 1;
  for (int i = nb; i >= 1; --i) {
    const int p = joints[static_cast<std::size_t>(i)].parent;
    auto& e = subtree_end[static_cast<std::size_t>(p)];
    e = std::max(e, subtree_end[static_cast<std::size_t>(i)]);
  }
  // Depth-first order: every subtree is a contiguous range.
  for (int i = 1; i <= nb; ++i) {
    const int p = joints[static_cast<std::size_t>(i)].parent;
    if (p >= i) throw ModelError("bodies are not in parent-first order");
  }
}

Data::Data(const Model& m) {
  const auto n = static_cast<std::size_t>(m.nbodies() + 1);
  liMi.resize(n);
  oMi.resize(n);
  angle.assign(m.sc_q.size(), 0.0);
  sin_q.assign(m.sc_q.size(), 0.0);
  cos_q.assign(m.sc_q.size(), 1.0);
  v.assign(n, Vector6::Zero());
  a.assign(n, Vector6::Zero());
  f.assign(n, Vector6::Zero());
  Ycrb.resize(n);
  S.assign(n, Matrix6::Zero());
  for (std::size_t i = 1; i < n; ++i) {
    const Joint& j = m.joints[i];
    switch (j.type) {
      case JointType::revolute: S[i].col(0).tail<3>() = j.axis; break;
      case JointType::prismatic: S[i].col(0).head<3>() = j.axis; break;
      case JointType::free_flyer: S[i].setIdentity(); break;
    }
  }
  subtree_mass.assign(n, 0.0);
  subtree_moment.assign(n, Vector3::Zero());
  tau = VectorX::Zero(m.nv);
  nle = VectorX::Zero(m.nv);
  g = VectorX::Zero(m.nv);
  zero = VectorX::Zero(m.nv);
  M = MatrixX::Zero(m.nv, m.nv);
  J = Matrix6X::Zero(6, m.nv);
  Jcom = Matrix3X::Zero(3, m.nv);
}

}  // namespace skinwbc::model
