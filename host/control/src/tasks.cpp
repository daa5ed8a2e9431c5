#include "skinwbc/control/tasks.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

namespace skinwbc::control {

namespace {
// The selected axes' indices; throws when none is.
template <std::size_t N>
int select_axes(const std::array<bool, N>& axes, std::array<int, N>& rows, const std::string& name) {
  int n = 0;
  for (std::size_t k = 0; k < N; ++k)
    if (axes[k]) rows[static_cast<std::size_t>(n++)] = static_cast<int>(k);
  if (n == 0) throw std::invalid_argument(name + ": no axis selected");
  return n;
}
// The masked axes [lo, lo + 3) of values into v.
void set_masked(Vector3& v, const Vector6& values, const AxisMask& mask, int lo) {
  for (int a = 0; a < 3; ++a)
    if (mask[static_cast<std::size_t>(lo + a)]) v[a] = values[lo + a];
}
Vector6 stack(const Vector3& lin, const Vector3& ang) {
  Vector6 r;
  r << lin, ang;
  return r;
}
}  // namespace
using model::log3;

FrameTask::FrameTask(std::string name, const model::Model& m, int frame, std::array<bool, 6> axes) : Task(std::move(name)), frame_(frame) {
  n_ = select_axes(axes, rows_, this->name());
  require_dofs(m, this->name().c_str());
  size_rows(n_, m.nv);
}

void FrameTask::update(const model::Model& m, model::Data& d, const RobotState& s) {
  const model::SE3 X = model::frame_placement(m, d, frame_);
  const auto& Jf = model::frame_jacobian(m, d, frame_, model::ReferenceFrame::local_world_aligned);
  const Vector6 acc = model::frame_classical_acceleration(m, d, frame_, model::ReferenceFrame::local_world_aligned);
  Vector6 vel;
  vel.noalias() = Jf * s.v;
  position = X.p;
  Vector6 e, de, a;
  e.head<3>() = p_r - X.p;
  e.tail<3>() = log3(R_r * X.R.transpose());
  de.head<3>() = v_r - vel.head<3>();
  de.tail<3>() = w_r - vel.tail<3>();
  a.head<3>() = a_r;
  a.tail<3>() = dw_r;
  for (int i = 0; i < n_; ++i) {
    const int r = rows_[static_cast<std::size_t>(i)];
    J.row(i) = Jf.row(r);
    drift[i] = acc[r];
    error[i] = e[r];
    xdd[i] = a[r] + kd * de[r] + kp * e[r];
  }
}

void FrameTask::set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) {
  Vector3& lin = f == ReferenceField::position ? p_r : f == ReferenceField::velocity ? v_r : a_r;
  set_masked(lin, values, mask, 0);
  if (f != ReferenceField::position) {
    set_masked(f == ReferenceField::velocity ? w_r : dw_r, values, mask, 3);
  } else if (mask[3] || mask[4] || mask[5]) {
    Vector3 w = Vector3::Zero();
    set_masked(w, values, mask, 3);
    R_r = model::exp3(w);
  }
}

Vector6 FrameTask::reference(ReferenceField f) const {
  if (f == ReferenceField::position) return stack(p_r, log3(R_r));
  return f == ReferenceField::velocity ? stack(v_r, w_r) : stack(a_r, dw_r);
}

void FrameTask::hold_here(const model::Model& m, model::Data& d) {
  const model::SE3 X = model::frame_placement(m, d, frame_);
  set_reference(X.p);
  R_r = X.R;
}

ComTask::ComTask(std::string name, const model::Model& m, std::array<bool, 3> axes) : Task(std::move(name)) {
  n_ = select_axes(axes, rows_, this->name());
  require_dofs(m, this->name().c_str());
  size_rows(n_, m.nv);
  Jc_.resize(3, m.nv);
}

void ComTask::update(const model::Model& m, model::Data& d, const RobotState& s) {
  Jc_ = model::com_jacobian(m, d);
  const Vector3 c = d.com;
  const Vector3 vc = Jc_ * s.v;
  // Drift: the mass-weighted classical acceleration of every body's COM at q̈ = 0 (d.a, d.v are
  // body-frame spatial quantities from forward_kinematics(q, v, 0)).
  Vector3 drift3 = Vector3::Zero();
  double mass = 0;
  for (int i = 1; i <= m.nbodies(); ++i) {
    const auto& I = m.inertias[static_cast<std::size_t>(i)];
    const Vector6& v = d.v[static_cast<std::size_t>(i)];
    const Vector6& a = d.a[static_cast<std::size_t>(i)];
    const Vector3 w = v.tail<3>(), vp = v.head<3>() + w.cross(I.com);
    const Vector3 ap = a.head<3>() + a.tail<3>().cross(I.com) + w.cross(vp);
    drift3 += I.mass * (d.oMi[static_cast<std::size_t>(i)].R * ap);
    mass += I.mass;
  }
  mass += m.inertias[0].mass;
  drift3 /= mass;
  for (int i = 0; i < n_; ++i) {
    const int r = rows_[static_cast<std::size_t>(i)];
    J.row(i) = Jc_.row(r);
    drift[i] = drift3[r];
    error[i] = p_r[r] - c[r];
    xdd[i] = a_r[r] + kd * (v_r[r] - vc[r]) + kp * error[i];
  }
}

void ComTask::set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) {
  set_masked(f == ReferenceField::position ? p_r : f == ReferenceField::velocity ? v_r : a_r, values, mask, 0);
}

Vector6 ComTask::reference(ReferenceField f) const {
  return stack(f == ReferenceField::position ? p_r : f == ReferenceField::velocity ? v_r : a_r, Vector3::Zero());
}

void ComTask::hold_here(const model::Model& m, model::Data& d) { p_r = model::center_of_mass(m, d); }

ForceTask::ForceTask(std::string name, const model::Model& m, int frame, Kind kind, std::array<bool, 3> axes)
    : Task(std::move(name)), frame_(frame), kind_(kind) {
  n_ = select_axes(axes, rows_, this->name());
  require_dofs(m, this->name().c_str());
  size_rows(n_, m.nv);
  Jc_.resize(3, m.nv);
  kp = 50, kd = 25;  // §5.6.4
}

void ForceTask::set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) {
  set_masked(f == ReferenceField::position ? f_d : f == ReferenceField::velocity ? df_d : ddf_d, values, mask, 0);
}

Vector6 ForceTask::reference(ReferenceField f) const {
  return stack(f == ReferenceField::position ? f_d : f == ReferenceField::velocity ? df_d : ddf_d, Vector3::Zero());
}

void ForceTask::hold_here(const model::Model&, model::Data&) { f_d = f_measured, df_d.setZero(), ddf_d.setZero(); }

void ForceTask::add_contact_torques(DofVector& tau) const {
  if (kind_ == Kind::rigid) tau.noalias() += J.transpose() * desired_force();  // (5.21)
  else tau.noalias() += Jc_.transpose() * f_measured;                          // (5.20): what the spring takes
}

TaskVector ForceTask::desired_force() const {
  TaskVector f(n_);
  for (int i = 0; i < n_; ++i) f[i] = f_d[rows_[static_cast<std::size_t>(i)]];
  return f;
}

void ForceTask::update(const model::Model& m, model::Data& d, const RobotState& s) {
  const auto& Jf = model::frame_jacobian(m, d, frame_, model::ReferenceFrame::local_world_aligned);
  Jc_ = Jf.topRows<3>();
  const Vector3 acc = model::frame_classical_acceleration(m, d, frame_, model::ReferenceFrame::local_world_aligned).head<3>();
  const Vector3 vel = Jc_ * s.v;
  const Vector3 df = k_s * vel;  // the spring's force rate
  for (int i = 0; i < n_; ++i) {
    const int r = rows_[static_cast<std::size_t>(i)];
    J.row(i) = Jc_.row(r);
    drift[i] = acc[r];
    error[i] = f_d[r] - f_measured[r];
    xdd[i] = kind_ == Kind::rigid ? 0.0 : (ddf_d[r] + kd * (df_d[r] - df[r]) + kp * error[i]) / k_s;
  }
}

const DofVector& PostureTask::desired(const RobotState& s) {
  const auto nv = s.v.size();
  qdd.resize(nv);
  if (!floating_) {
    qdd = a_r + kp * (q_r - s.q) - kd * (s.v - v_r);
    return qdd;
  }
  const auto& q = s.q;
  const Eigen::Quaterniond o(q[6], q[3], q[4], q[5]), o_r(q_r[6], q_r[3], q_r[4], q_r[5]);
  const Matrix3 R = o.normalized().toRotationMatrix(), R_r = o_r.normalized().toRotationMatrix();
  qdd.head<3>() = R.transpose() * (q_r.head<3>() - q.head<3>());  // q_r ⊖ q, into qdd first
  qdd.segment<3>(3) = model::log3(R.transpose() * R_r);
  qdd.tail(nv - 6) = q_r.tail(nv - 6) - q.tail(nv - 6);
  qdd = a_r + kp * qdd - kd * (s.v - v_r);
  return qdd;
}

void TaskSet::add(Task& t, int priority) {
  const bool rigid = t.rigid_contact();
  auto it = levels_.begin();
  while (it != levels_.end() && it->priority > priority) ++it;
  if (!levels_.empty() && levels_.front().rigid && it == levels_.begin() && it->priority != priority)
    throw std::invalid_argument(t.name() + ": nothing can rank above the rigid contact");
  if (rigid && it != levels_.end() && it->priority == priority && !it->rigid)
    throw std::invalid_argument(t.name() + ": the rigid contact's level is its own");
  if (it == levels_.end() || it->priority != priority) it = levels_.insert(it, Level{priority, {}, {}, {}, {}, false});
  int rows = t.dim();
  for (auto* o : it->tasks) rows += o->dim();
  if (rows > max_level_rows_)
    throw std::invalid_argument("priority " + std::to_string(priority) + ": more than " + std::to_string(max_level_rows_) + " rows");
  if (rigid && it != levels_.begin()) throw std::invalid_argument(t.name() + ": a rigid force task must have the top priority");
  if (!rigid && levels_.front().rigid && it == levels_.begin()) throw std::invalid_argument(t.name() + ": the rigid contact's level is its own");
  it->rigid = it->rigid || rigid;
  it->tasks.push_back(&t);
}

void TaskSet::update_tasks(const model::Model& m, model::Data& d, const RobotState& s) {
  for (auto& L : levels_)
    for (auto* t : L.tasks)
      if (t->enabled) t->update(m, d, s);
}

void TaskSet::update(const model::Model& m, model::Data& d, const RobotState& s) {
  if (max_level_rows_ > kMaxTaskDim) throw std::logic_error("TaskSet::update stacks at most 6 rows a level");
  model::forward_kinematics(m, d, s.q, s.v, d.zero);
  update_tasks(m, d, s);
  for (auto& L : levels_) {
    int rows = 0;
    for (auto* t : L.tasks) rows += t->enabled ? t->dim() : 0;
    L.J.resize(rows, m.nv);
    L.drift.resize(rows);
    L.xdd.resize(rows);
    int r = 0;
    for (auto* t : L.tasks) {
      if (!t->enabled) continue;
      L.J.middleRows(r, t->dim()) = t->J;
      L.drift.segment(r, t->dim()) = t->drift;
      L.xdd.segment(r, t->dim()) = t->xdd;
      r += t->dim();
    }
  }
}

void TaskSet::add_contact_torques(DofVector& tau) const {
  for (const auto& L : levels_)
    for (auto* t : L.tasks)
      if (t->enabled) t->add_contact_torques(tau);
}

}  // namespace skinwbc::control
