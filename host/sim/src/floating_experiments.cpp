#include "skinwbc/sim/floating_experiments.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "skinwbc/control/trajectory.hpp"

namespace skinwbc::sim {
using namespace control;  // the controllers under test

namespace {

// The robot on the ground with its controller: both soles supporting (6D, with their corners), a
// COM task, the posture.
struct Rig {
  const model::Model& m;
  const FloatingOptions& o;
  model::Data d;
  Simulator sim;
  FloatingTsid tsid;
  ComTask com_xy, com_z;
  int left_sole, right_sole;
  model::VectorX q0;
  Vector3 com0;
  std::array<Vector3, 2> sole0;
  FloatingResult res;
  // The result; with the QP, its steps that fell back to the equality law (asserted zero).
  FloatingResult done() {
    if (o.inequalities) res.metrics["qp_fallbacks"] = static_cast<double>(tsid.qp_fallbacks().total());
    return res;
  }
  model::VectorX tau_prev;
  double sum_e2 = 0;
  int samples = 0;

  Rig(const model::Model& mm, const FloatingOptions& oo, const model::VectorX& q_start)
      : m(mm),
        o(oo),
        d(mm),
        sim(mm, oo.sim_dt),
        tsid(mm),
        com_xy("com_xy", mm, {true, true, false}),
        com_z("com_z", mm, {false, false, true}),
        left_sole(mm.frame_id(oo.stance.soles[0])),
        right_sole(mm.frame_id(oo.stance.soles[1])),
        q0(q_start) {
    sim.reset(q0, model::VectorX::Zero(m.nv));
    for (int f : {left_sole, right_sole})
      for (const auto& c : o.stance.corners) sim.add_surface_contact(f, c, Vector3::UnitZ(), o.mu);
    for (std::size_t k = 0; k < 2; ++k) {
      Contact& c = tsid.add_contact(o.stance.soles[k], k ? right_sole : left_sole, {true, true, true, true, true, true}, Contact::Mode::support);
      c.corners = o.stance.corners;
      c.mu = o.mu > 0 ? o.mu : 1.0;
    }
    tsid.inequalities.enabled = o.inequalities;
    tsid.set_posture(q0, o.posture_kp, o.posture_kd);
    com_xy.kp = com_z.kp = o.com_kp;
    com_xy.kd = com_z.kd = o.com_kd;
    model::forward_kinematics(m, d, q0);
    com0 = model::center_of_mass(m, d);
    sole0 = {model::frame_placement(m, d, left_sole).p, model::frame_placement(m, d, right_sole).p};
    com_xy.p_r = com_z.p_r = com0;
    tau_prev = model::VectorX::Zero(m.nv - 6);
  }

  // Sole `f`'s force on the ground (the sum of its 4 corners).
  Vector3 sole_force(int f) const {
    Vector3 s = Vector3::Zero();
    for (const auto& c : sim.contacts)
      if (c.frame == f) s += c.force;
    return s;
  }

  // One control cycle: compute, record, simulate 1 ms. Returns false when the robot fell.
  bool cycle(double t) {
    const auto t0 = std::chrono::steady_clock::now();
    const model::VectorX& tau = tsid.compute(sim.q(), sim.v(), o.control_dt);
    res.step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (!tau.allFinite()) return res.finite = false;
    if (t > 0) res.tau_jump.push_back((tau - tau_prev).cwiseAbs().maxCoeff());
    tau_prev = tau;
    sim.advance(tau, o.control_dt);
    for (const auto& c : sim.contacts) {
      res.max_slip_m = std::max(res.max_slip_m, c.slip);
      const double fn = -c.force.dot(c.normal);
      if (c.unilateral && c.mu != 0 && fn > 1.0) res.max_cone_ratio = std::max(res.max_cone_ratio, (c.force + fn * c.normal).norm() / fn);
    }
    for (const auto& c : tsid.contacts())
      if (c.mode == Contact::Mode::support && c.dim() == 6 && -c.force[2] > 10)
        res.max_foot_ratio = std::max(res.max_foot_ratio, c.force.head<2>().norm() / -c.force[2]);
    if (!sim.q().allFinite() || std::abs(sim.q()[2] - q0[2]) > 0.25) return !(res.fell = true);
    model::forward_kinematics(m, d, sim.q());
    for (int k = 0; k < 2; ++k)
      res.max_foot_travel_m =
          std::max(res.max_foot_travel_m, (model::frame_placement(m, d, k ? right_sole : left_sole).p - sole0[k]).head<2>().norm());
    return true;
  }
  Vector3 com() {
    model::forward_kinematics(m, d, sim.q());
    return model::center_of_mass(m, d);
  }
  void record(double t, const Vector3& c, const Vector3& c_ref, double f, double f_ref) {
    if (std::fmod(t + 1e-9, 0.01) < o.control_dt) res.trace.push_back({t, c.x(), c.y(), c.z(), c_ref.x(), c_ref.y(), c_ref.z(), f, f_ref});
  }
};
double rms(double sum_sq, int n) { return n > 0 ? std::sqrt(sum_sq / n) : 0.0; }
}  // namespace

Eigen::Vector2d balance_swing(double t, char axis, double amplitude_m) {
  const int k = axis == 'x' ? 0 : 1;
  const double A = amplitude_m > 0 ? amplitude_m : k == 0 ? 0.03 : 0.04;
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  d[k] = t < 0.5 ? 0 : t < 3.5 ? A : t < 6.5 ? -A : 0;
  return d;
}

// Test 1: the COM's ground projection (2 DoF) swings left-right (or back-forth); posture below.
FloatingResult run_balance(const model::Model& m, const FloatingOptions& o) {
  Rig rig(m, o, standing_posture(m, o.stance, o.leg_splay));
  rig.tsid.add_task(rig.com_xy, 2);
  MinJerkFilter<2> ref(1.5, o.control_dt);
  ref.reset(rig.com0.head<2>());
  for (double t = 0; t < 10 - 1e-9; t += o.control_dt) {
    ref.step(Eigen::Vector2d(rig.com0.head<2>() + balance_swing(t, o.swing_axis, o.swing_m)));
    rig.com_xy.p_r.head<2>() = ref.x(), rig.com_xy.v_r.head<2>() = ref.v(), rig.com_xy.a_r.head<2>() = ref.a();
    if (!rig.cycle(t)) break;
    const Vector3 c = rig.com();
    rig.sum_e2 += (c.head<2>() - ref.x()).squaredNorm(), ++rig.samples;
    rig.record(t, c, rig.com_xy.p_r, 0, 0);
  }
  rig.res.metrics["com_rmse_mm"] = 1e3 * rms(rig.sum_e2, rig.samples);
  return rig.done();
}

// Test 2: COM xy held (priority 2), COM z a 12 cm, 6 s squat below it (priority 1), posture last.
FloatingResult run_squat(const model::Model& m, const FloatingOptions& o) {
  Rig rig(m, o, standing_posture(m, o.stance, o.leg_splay));
  rig.tsid.add_task(rig.com_xy, 2);
  rig.tsid.add_task(rig.com_z, 1);
  MinJerkFilter<1> ref(1.0, o.control_dt);
  ref.reset(Eigen::Matrix<double, 1, 1>(rig.com0.z()));
  double exy = 0, ez = 0;
  for (double t = 0; t < 12 - 1e-9; t += o.control_dt) {
    const double zd = rig.com0.z() - 0.06 * (1 - std::cos(2 * M_PI * t / 6.0));
    ref.step(Eigen::Matrix<double, 1, 1>(zd));
    rig.com_z.p_r.z() = ref.x()[0], rig.com_z.v_r.z() = ref.v()[0], rig.com_z.a_r.z() = ref.a()[0];
    if (!rig.cycle(t)) break;
    const Vector3 c = rig.com();
    exy += (c.head<2>() - rig.com0.head<2>()).squaredNorm();
    ez += std::pow(c.z() - ref.x()[0], 2);
    ++rig.samples;
    rig.record(t, c, Vector3(rig.com0.x(), rig.com0.y(), ref.x()[0]), 0, 0);
  }
  rig.res.metrics["com_xy_rmse_mm"] = 1e3 * rms(exy, rig.samples);
  rig.res.metrics["com_z_rmse_mm"] = 1e3 * rms(ez, rig.samples);
  return rig.done();
}

// Test 3: the right hand on a wall at its right (normal +y, frictionless) pushes push_N along y by
// partial force control (6.29), top priority; the COM shifts 3 cm towards the wall and back.
WallPushReference::WallPushReference(double push_N, double dt) : push_N_(push_N), fref_(1.0, dt), cref_(1.5, dt) {
  fref_.reset(Eigen::Matrix<double, 1, 1>(0.0));
  cref_.reset(Eigen::Vector2d::Zero());
}

void WallPushReference::step(double t) {
  fref_.step(Eigen::Matrix<double, 1, 1>(t < 0.5 ? 0.0 : -push_N_));  // robot on the wall: -y
  cref_.step(Eigen::Vector2d(0.0, t >= 3 && t < 6 ? -0.03 : 0.0));
}

FloatingResult run_wall_push(const model::Model& m, const FloatingOptions& o) {
  Rig rig(m, o, standing_posture(m, o.stance, o.leg_splay, true));
  const int hand = m.frame_id(o.stance.hand);
  rig.sim.add_surface_contact(hand, Vector3::Zero(), Vector3::UnitY(), 0.0).active = false;  // placed after the settling
  Contact& c = rig.tsid.add_contact(o.stance.hand, hand, {false, true, false, false, false, false}, Contact::Mode::force);
  rig.tsid.add_task(rig.com_xy, 2);
  WallPushReference ref(o.push_N, o.control_dt);
  const std::size_t wall_i = rig.sim.contacts.size() - 1;
  double ef = 0, ec = 0;
  int nf = 0;
  for (double t = 0; t < 9 - 1e-9; t += o.control_dt) {
    if (t >= 0.5 && !rig.sim.contacts[wall_i].active) {  // the wall, just touching the hand after 0.5 s of settling
      model::forward_kinematics(m, rig.d, rig.sim.q());
      rig.sim.contacts[wall_i].anchor = model::frame_placement(m, rig.d, hand).p;
      rig.sim.contacts[wall_i].active = true;
    }
    ref.step(t);
    c.f_desired[0] = ref.force();
    auto& com = rig.com_xy;
    com.p_r.head<2>() = rig.com0.head<2>() + ref.com_offset(), com.v_r.head<2>() = ref.com_velocity(), com.a_r.head<2>() = ref.com_acceleration();
    if (!rig.cycle(t)) break;
    const double f = rig.sim.contacts[wall_i].force.y();
    const Vector3 cm = rig.com();
    ec += (cm.head<2>() - com.p_r.head<2>()).squaredNorm(), ++rig.samples;
    if (t >= 0.5) ef += std::pow(f - ref.force(), 2), ++nf;
    rig.record(t, cm, Vector3(com.p_r.x(), com.p_r.y(), rig.com0.z()), f, ref.force());
  }
  rig.res.metrics["force_rmse_N"] = rms(ef, nf);
  rig.res.metrics["com_rmse_mm"] = 1e3 * rms(ec, rig.samples);
  return rig.done();
}

// Test 4: the COM moves over the left foot; the right foot is released (force-controlled from its
// force to zero, §6.4.5), then engaged again (to the force it takes as a support) and supports
// once more; the COM returns to the middle.
FloatingResult run_switch_support(const model::Model& m, const FloatingOptions& o) {
  Rig rig(m, o, standing_posture(m, o.stance, o.leg_splay));
  rig.tsid.add_task(rig.com_xy, 2);
  MinJerkFilter<2> cref(1.5, o.control_dt);
  cref.reset(rig.com0.head<2>());
  model::forward_kinematics(m, rig.d, rig.q0);
  const double y_left = model::frame_placement(m, rig.d, rig.left_sole).p.y();
  const double inward = model::frame_placement(m, rig.d, rig.right_sole).p.y() > y_left ? 1 : -1;  // towards the right sole
  Contact& rf = rig.tsid.contact(o.stance.soles[1]);
  double ef = 0, ec = 0;
  int nf = 0;
  bool released = false, engaged = false;
  double f_start = 0, f_end = 0;
  for (double t = 0; t < 12 - 1e-9; t += o.control_dt) {
    Eigen::Vector2d xd = rig.com0.head<2>();
    if (t >= 0.5 && t < 9) xd.y() = y_left + 0.01 * inward;  // over the left sole, 1 cm inside its centre
    cref.step(xd);
    rig.com_xy.p_r.head<2>() = cref.x(), rig.com_xy.v_r.head<2>() = cref.v(), rig.com_xy.a_r.head<2>() = cref.a();
    if (!released && t >= 4) rig.tsid.release(o.stance.soles[1], 2.0), released = true, f_start = rf.force[2];
    if (!engaged && t >= 6) rig.tsid.engage(o.stance.soles[1], 2.0), engaged = true;
    const bool force_mode = rf.mode == Contact::Mode::force;
    if (!rig.cycle(t)) break;
    if (engaged && rf.mode == Contact::Mode::support && f_end == 0) f_end = rf.force[2];
    const Vector3 f = rig.sole_force(rig.right_sole);
    if (force_mode) ef += (f - rf.f_desired.head<3>()).squaredNorm(), ++nf;
    const Vector3 cm = rig.com();
    ec += (cm.head<2>() - cref.x()).squaredNorm(), ++rig.samples;
    rig.record(t, cm, Vector3(cref.x().x(), cref.x().y(), rig.com0.z()), f.z(), rf.force[2]);
  }
  rig.res.metrics["force_rmse_N"] = rms(ef, nf);
  rig.res.metrics["com_rmse_mm"] = 1e3 * rms(ec, rig.samples);
  double jump = 0;
  for (double j : rig.res.tau_jump) jump = std::max(jump, j);
  rig.res.metrics["max_torque_jump_Nm"] = jump;
  rig.res.metrics["released_from_N"] = f_start;
  rig.res.metrics["engaged_to_N"] = f_end;
  return rig.done();
}

}  // namespace skinwbc::sim
