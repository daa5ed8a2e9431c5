#include "skinwbc/sim/mujoco_plant.hpp"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace skinwbc::sim {

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot read");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string edit_mjcf(const std::string& twin, const std::vector<std::pair<std::string, std::string>>& body_geoms, const std::string& world,
                      const std::string& sensors) {
  std::string x = twin;
  for (const auto& [body, geom] : body_geoms) {
    const std::string key = "<body name=\"" + body + "\"";
    const auto at = x.find(key);
    if (at == std::string::npos) throw std::invalid_argument("edit_mjcf: no body '" + body + "'");
    const auto end = x.find('>', at);
    if (x[end - 1] == '/') {  // <body .../>: open it
      x.replace(end - 1, 2, ">" + geom + "</body>");
    } else {
      x.insert(end + 1, geom);
    }
  }
  const auto wb = x.find("<worldbody>");
  if (wb == std::string::npos) throw std::invalid_argument("edit_mjcf: no <worldbody>");
  x.insert(wb + 11, world);
  if (!sensors.empty()) {
    const auto close = x.rfind("</mujoco>");
    if (close == std::string::npos) throw std::invalid_argument("edit_mjcf: no </mujoco>");
    x.insert(close, "<sensor>" + sensors + "</sensor>\n");
  }
  return x;
}

MujocoPlant::MujocoPlant(const std::string& mjcf, const model::Model& m, PlantOptions o) : o_(o) {
  // MuJoCo 2.2 loads from files: a private temporary one.
  char path[] = "/tmp/skinwbc-plant-XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0) throw std::runtime_error("MujocoPlant: cannot create a temporary file");
  const bool written = write(fd, mjcf.data(), mjcf.size()) == static_cast<ssize_t>(mjcf.size());
  close(fd);
  char err[1000] = "";
  m_ = written ? mj_loadXML(path, nullptr, err, sizeof err) : nullptr;
  unlink(path);
  if (!m_) throw std::runtime_error(std::string("MujocoPlant: the scene does not load: ") + err);
  d_ = mj_makeData(m_);
  for (int i = 1; i <= m.nbodies(); ++i) {
    const auto& j = m.joints[static_cast<std::size_t>(i)];
    if (j.type == model::JointType::free_flyer) {  // the scene's free joint
      for (int k = 0; k < m_->njnt; ++k)
        if (m_->jnt_type[k] == mjJNT_FREE) free_qadr_ = m_->jnt_qposadr[k], free_vadr_ = m_->jnt_dofadr[k];
      if (free_qadr_ < 0) throw std::invalid_argument("MujocoPlant: the model floats but the scene has no free joint");
      continue;
    }
    const int id = mj_name2id(m_, mjOBJ_JOINT, j.name.c_str());
    if (id < 0) throw std::invalid_argument("MujocoPlant: the scene has no joint '" + j.name + "'");
    qadr_.push_back(m_->jnt_qposadr[id]);
    vadr_.push_back(m_->jnt_dofadr[id]);
  }
  base_ = m.floating() ? 1 : 0;
  q_ = VectorX::Zero(m.nq), v_ = VectorX::Zero(m.nv), tau_ = VectorX::Zero(static_cast<long>(vadr_.size()));
  mj_forward(m_, d_);
  read_state();
}

MujocoPlant::~MujocoPlant() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

double MujocoPlant::timestep() const { return m_->opt.timestep; }
double MujocoPlant::time() const { return d_->time; }
void MujocoPlant::hold(double dt) { d_->time += dt; }

void MujocoPlant::reset(const VectorX& q, const VectorX& v) {
  if (q.size() != q_.size() || v.size() != v_.size()) throw std::invalid_argument("MujocoPlant::reset: wrong sizes");
  mj_resetData(m_, d_);
  const long oq = base_ ? 7 : 0, ov = base_ ? 6 : 0;
  if (base_) {
    // Ours: [p; x y z w], v = [v; ω] in the base frame. MuJoCo's: [p; w x y z], [v in the world; ω in the body].
    const Eigen::Quaterniond o(q[6], q[3], q[4], q[5]);
    const Vector3 vw = o.normalized().toRotationMatrix() * v.head<3>();
    for (int k = 0; k < 3; ++k) d_->qpos[free_qadr_ + k] = q[k], d_->qvel[free_vadr_ + k] = vw[k], d_->qvel[free_vadr_ + 3 + k] = v[3 + k];
    d_->qpos[free_qadr_ + 3] = q[6], d_->qpos[free_qadr_ + 4] = q[3], d_->qpos[free_qadr_ + 5] = q[4], d_->qpos[free_qadr_ + 6] = q[5];
  }
  for (std::size_t i = 0; i < qadr_.size(); ++i) d_->qpos[qadr_[i]] = q[oq + static_cast<long>(i)], d_->qvel[vadr_[i]] = v[ov + static_cast<long>(i)];
  mj_forward(m_, d_);
  tau_.setZero();
  tau_primed_ = false;
  for (auto& f : fts_) f.primed = false;
  read_state();
}

void MujocoPlant::read_state() {
  const long oq = base_ ? 7 : 0, ov = base_ ? 6 : 0;
  if (base_) {
    const mjtNum* p = d_->qpos + free_qadr_;
    const mjtNum* w = d_->qvel + free_vadr_;
    const Eigen::Quaterniond o(p[3], p[4], p[5], p[6]);
    const Vector3 vb = o.normalized().toRotationMatrix().transpose() * Vector3(w[0], w[1], w[2]);
    q_.head<3>() = Vector3(p[0], p[1], p[2]);
    q_.segment<4>(3) << p[4], p[5], p[6], p[3];
    v_.head<3>() = vb;
    v_.segment<3>(3) = Vector3(w[3], w[4], w[5]);
  }
  for (std::size_t i = 0; i < qadr_.size(); ++i)
    q_[oq + static_cast<long>(i)] = d_->qpos[qadr_[i]], v_[ov + static_cast<long>(i)] = d_->qvel[vadr_[i]];
}

void MujocoPlant::step(const VectorX& tau_cmd) {
  if (tau_cmd.size() != tau_.size()) throw std::invalid_argument("MujocoPlant::step: wrong torque size (the actuated joints')");
  // The motors: τ̇ = ω (τ_cmd - τ), exact for a step held over dt.
  const double a = o_.motor_cutoff_hz > 0 ? 1 - std::exp(-2 * M_PI * o_.motor_cutoff_hz * timestep()) : 1.0;
  if (!tau_primed_) tau_ = tau_cmd, tau_primed_ = true;
  else tau_ += a * (tau_cmd - tau_);
  mju_zero(d_->qfrc_applied, m_->nv);
  for (std::size_t i = 0; i < vadr_.size(); ++i) d_->qfrc_applied[vadr_[i]] = tau_[static_cast<long>(i)];
  mj_step(m_, d_);
  read_state();
  for (auto& f : fts_) update_ft(f.name);
}

std::vector<PlantContact> MujocoPlant::contacts(const std::string& geom) const {
  const int g = mj_name2id(m_, mjOBJ_GEOM, geom.c_str());
  if (g < 0) throw std::invalid_argument("MujocoPlant: no geom '" + geom + "'");
  std::vector<PlantContact> out;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    if (c.geom1 != g && c.geom2 != g) continue;
    mjtNum f6[6];
    mj_contactForce(m_, d_, i, f6);  // in the contact frame: normal first, on geom2 from geom1... (sign below)
    // The contact frame's rows are its axes in world; the force acts on geom2 along +normal
    // (the normal points from geom1 to geom2).
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> F(c.frame);
    Vector3 f = F.transpose() * Vector3(f6[0], f6[1], f6[2]);  // on geom2, world
    if (c.geom1 == g) f = -f;
    PlantContact pc;
    pc.position = Vector3(c.pos[0], c.pos[1], c.pos[2]);
    pc.force = f;
    pc.normal_force = std::abs(f6[0]);
    out.push_back(pc);
  }
  return out;
}

void MujocoPlant::update_ft(const std::string& name) {
  Ft* ft = nullptr;
  for (auto& f : fts_)
    if (f.name == name) ft = &f;
  if (!ft) {
    Ft f;
    f.name = name;
    const int fs = mj_name2id(m_, mjOBJ_SENSOR, (name + "_force").c_str()), ts = mj_name2id(m_, mjOBJ_SENSOR, (name + "_torque").c_str());
    if (fs < 0 || ts < 0) throw std::invalid_argument("MujocoPlant: no sensors " + name + "_force/_torque");
    f.force_adr = m_->sensor_adr[fs], f.torque_adr = m_->sensor_adr[ts];
    fts_.push_back(f);
    ft = &fts_.back();
  }
  Vector6 w;
  for (int k = 0; k < 3; ++k) w[k] = d_->sensordata[ft->force_adr + k], w[3 + k] = d_->sensordata[ft->torque_adr + k];
  const double a = o_.ft_cutoff_hz > 0 ? 1 - std::exp(-2 * M_PI * o_.ft_cutoff_hz * timestep()) : 1.0;
  if (!ft->primed) ft->filtered = w, ft->primed = true;
  else ft->filtered += a * (w - ft->filtered);
}

void MujocoPlant::prime_ft(const VectorX& tau_hold) {
  if (tau_hold.size() != tau_.size()) throw std::invalid_argument("MujocoPlant::prime_ft: wrong torque size (the actuated joints')");
  mju_zero(d_->qfrc_applied, m_->nv);
  for (std::size_t i = 0; i < vadr_.size(); ++i) d_->qfrc_applied[vadr_[i]] = tau_hold[static_cast<long>(i)];
  mj_forward(m_, d_);
  for (auto& f : fts_) f.primed = false, update_ft(f.name);
}

void MujocoPlant::set_collides(const std::string& geom, bool on) {
  const int g = mj_name2id(m_, mjOBJ_GEOM, geom.c_str());
  if (g < 0) throw std::invalid_argument("MujocoPlant: no geom '" + geom + "'");
  m_->geom_contype[g] = on ? 1 : 0;
  m_->geom_conaffinity[g] = on ? 1 : 0;
}

void MujocoPlant::place_geom(const std::string& geom, const Vector3& pos, const Vector3& axis) {
  const int g = mj_name2id(m_, mjOBJ_GEOM, geom.c_str());
  if (g < 0) throw std::invalid_argument("MujocoPlant: no geom '" + geom + "'");
  const Eigen::Quaterniond o = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), axis.normalized());
  for (int k = 0; k < 3; ++k) m_->geom_pos[3 * g + k] = pos[k];
  m_->geom_quat[4 * g] = o.w(), m_->geom_quat[4 * g + 1] = o.x(), m_->geom_quat[4 * g + 2] = o.y(), m_->geom_quat[4 * g + 3] = o.z();
}

Vector6 MujocoPlant::ft(const std::string& name) const {
  for (const auto& f : fts_)
    if (f.name == name) return f.filtered;
  throw std::invalid_argument("MujocoPlant: F/T '" + name + "' not updated yet (call update_ft once)");
}

}  // namespace skinwbc::sim
