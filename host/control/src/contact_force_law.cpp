#include "skinwbc/control/contact_force_law.hpp"

#include <cmath>
#include <stdexcept>

namespace skinwbc::control {

namespace {
const ContactForceLawOptions& named(const ContactForceLawOptions& o) {
  if (o.joints.empty()) throw std::invalid_argument("contact force law: no joints to control");
  if (o.contact_frame.empty() || o.end_effector.empty()) throw std::invalid_argument("contact force law: name its contact frame and end-effector");
  return o;
}
}  // namespace

ContactForceLaw::ContactForceLaw(const model::Model& m, const ContactForceLawOptions& o)
    : m_(m), o_(named(o)), contact_(m.frame_id(o.contact_frame)), hand_(m.frame_id(o.end_effector)), is_controlled_(static_cast<std::size_t>(m.nv)) {
  if (!(o.force_N > 0) || !(o.period_s > 0) || !std::isfinite(o.amplitude_m) || o.push_local.norm() < 1e-9 || !(o.path.norm() > 1e-9))
    throw std::invalid_argument("contact force law: force_N and period_s must be positive, push_local and path non-zero");
  path_ = o.path.normalized();
  for (const auto& j : o.joints) {
    const int i = m.joint(j).idx_v;
    controlled_.push_back(i);
    is_controlled_[static_cast<std::size_t>(i)] = true;
  }
  pc_.f_N = o.force_N;
  pc_.k_f = o.k_f, pc_.k_i = o.k_i, pc_.adaptive_direction = !o.fixed_direction;
  q_hold_ = tau_ = a_ = th_ = model::VectorX::Zero(m.nv);
}

void ContactForceLaw::start(model::Data& d, const model::VectorX& q) {
  q_hold_ = q;
  model::forward_kinematics(m_, d, q);
  x0_ = x_d_ = x_hand_ = model::frame_placement(m_, d, hand_).p;
  pc_.integral.setZero();
  skin_seen_ = false;
  t_ = 0;
}

const model::VectorX& ContactForceLaw::update(model::Data& d, const model::VectorX& q, const model::VectorX& v, const Vector3& f, double dt) {
  model::forward_kinematics(m_, d, q);
  const model::SE3 Xc = model::frame_placement(m_, d, contact_);
  x_hand_ = model::frame_placement(m_, d, hand_).p;
  p_c_ = o_.use_skin && skin_seen_ ? Vector3(Xc.p + Xc.R * cop_local_) : x_hand_;
  const auto Jc = point_jacobian(m_, d, contact_, p_c_ - Xc.p);
  const Vector3 push = Xc.R * o_.push_local.normalized();
  if (o_.law == ContactForceLawOptions::Law::parallel) {
    x_d_ = x0_;
    x_d_ += 0.5 * o_.amplitude_m * (1 - std::cos(2 * M_PI * t_ / o_.period_s)) * path_;
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs> Je =
        model::frame_jacobian(m_, d, hand_, model::ReferenceFrame::local_world_aligned).topRows<3>();
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs> Jc3 = Jc.topRows<3>();
    const Vector3 xd = Je * v;
    pc_.approach = -push;
    pc_.update(m_, d, q, v, Je, Jc3, x_hand_, xd, x_d_, Vector3::Zero(), f, dt, tau_);
    f_d_ = pc_.f_d;
  } else {
    f_d_ = -o_.force_N * push;  // the object's force on the robot: the robot pushes along `push`
    Vector6 w_d = Vector6::Zero();
    w_d.head<3>() = f_d_;
    WrenchControlGains g;
    g.k_d = o_.k_d;
    wrench_control(m_, d, q, v, Jc, 3, w_d, Vector6::Zero(), g, tau_);
  }
  // The held joints: computed torque (their light links need it).
  const model::MatrixX& M = model::crba(m_, d, q);
  a_ = o_.hold_kp * (q_hold_ - q) - o_.hold_kd * v;
  for (int i : controlled_) a_[i] = 0;
  th_.noalias() = M * a_;
  const model::VectorX& h = model::nonlinear_effects(m_, d, q, v);
  for (int i = 0; i < m_.nv; ++i)
    if (!is_controlled_[static_cast<std::size_t>(i)]) tau_[i] = h[i] + th_[i];
  t_ += dt;
  return tau_;
}

}  // namespace skinwbc::control
