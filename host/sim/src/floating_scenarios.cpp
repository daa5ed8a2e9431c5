#include "skinwbc/sim/floating_scenarios.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "skinwbc/control/trajectory.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"

namespace skinwbc::sim {

namespace {
// The floating twin on a ground plane, a box under each of the stance's soles (its corners'
// rectangle, 1 cm thick, its bottom face on the sole frame; geoms kLeftSoleGeom and
// kRightSoleGeom); `extra` geoms in the world; `hand` a 1 cm sphere on the stance's hand.
std::string standing_scene(const std::string& twin_path, const Stance& st, const std::string& extra, bool hand) {
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& c : st.corners) lo = lo.cwiseMin(c.head<2>()), hi = hi.cwiseMax(c.head<2>());
  const Eigen::Vector2d mid = (lo + hi) / 2, half = (hi - lo) / 2;
  auto sole = [&](const char* name) {
    char g[300];
    std::snprintf(g, sizeof g,
                  "<geom name=\"%s\" type=\"box\" size=\"%.4f %.4f 0.005\" pos=\"%.4f %.4f 0.005\" friction=\"1 0.005 0.0001\" solref=\"0.002 1\"/>",
                  name, half.x(), half.y(), mid.x(), mid.y());
    return std::string(g);
  };
  std::vector<std::pair<std::string, std::string>> bodies = {{st.soles[0], sole(kLeftSoleGeom)}, {st.soles[1], sole(kRightSoleGeom)}};
  if (hand) {
    if (st.hand.empty()) throw std::invalid_argument("wall-push scene: the stance has no wall_push hand");
    bodies.push_back({st.hand, "<geom name=\"hand\" type=\"sphere\" size=\"0.01\" condim=\"1\"/>"});
  }
  std::string sc = edit_mjcf(read_text(twin_path), bodies, std::string("<geom name=\"ground\" type=\"plane\" size=\"5 5 0.1\"/>") + extra, "");
  const auto size_at = sc.find("<size");
  sc.insert(size_at != std::string::npos ? size_at : sc.find("<worldbody"), "<option timestep=\"0.0005\" noslip_iterations=\"20\"/>\n");
  return sc;
}
}  // namespace

std::string wall_push_scene(const model::Model& m, const std::string& twin_path, const model::VectorX& q0, const Stance& st) {
  model::Data d(m);
  model::forward_kinematics(m, d, q0);
  if (st.hand.empty()) throw std::invalid_argument("wall-push scene: the stance has no wall_push hand");
  const Vector3 ph = model::frame_placement(m, d, m.frame_id(st.hand)).p;
  const double hand_radius = 0.01;
  char wall[300];  // its face just touching the hand's sphere, on the hand's -y side
  std::snprintf(wall, sizeof wall, "<geom name=\"wall\" type=\"box\" size=\"0.3 0.02 0.4\" pos=\"%.6f %.6f %.6f\" condim=\"1\"/>", ph.x(),
                ph.y() - hand_radius - 0.02, ph.z());
  return standing_scene(twin_path, st, wall, true);
}

std::string stand_scene(const std::string& twin_path, const Stance& st) { return standing_scene(twin_path, st, "", false); }

WallPushScore score_wall_push(const std::vector<WallPushTruthRow>& rows, double push_N, double dt) {
  WallPushScore s;
  if (rows.empty()) return s;
  sim::WallPushReference ref(push_N, dt);
  const Vector3 com0 = rows.front().com;
  double ef = 0, ec = 0;
  int nf = 0, k = 0;
  for (const auto& r : rows) {
    const int step = static_cast<int>(std::lround(r.t / dt));
    for (; k <= step; ++k) ref.step(k * dt);
    ec += (r.com.head<2>() - com0.head<2>() - ref.com_offset()).squaredNorm(), ++s.rows;
    s.trace.push_back({r.t, r.force, ref.force(), r.com.y() - com0.y(), ref.com_offset().y()});
    if (r.t >= 1.5) ef += std::pow(r.force - ref.force(), 2), ++nf;
    s.final_force_N = r.force;
  }
  s.force_rmse_N = nf ? std::sqrt(ef / nf) : 0;
  s.com_rmse_mm = 1e3 * std::sqrt(ec / s.rows);
  return s;
}

SwitchSupportScore score_switch_support(const std::vector<WallPushTruthRow>& rows, double dt) {
  SwitchSupportScore s;
  if (rows.empty()) return s;
  control::MinJerkFilter<2> ref(1.5, dt);
  ref.reset(Eigen::Vector2d::Zero());
  const Vector3 com0 = rows.front().com;
  double ec = 0, least = 1e9;
  int k = 0;
  for (const auto& r : rows) {
    const int step = static_cast<int>(std::lround(r.t / dt));
    for (; k <= step; ++k) ref.step(Eigen::Vector2d(0, k * dt >= 0.5 && k * dt < 9 ? 0.06 : 0));
    ec += (r.com.head<2>() - com0.head<2>() - ref.x()).squaredNorm(), ++s.rows;
    s.trace.push_back({r.t, r.force, r.com.y() - com0.y(), ref.x().y()});
    if (r.t <= 4.0 + 1e-9) s.force_at_release_N = r.force;
    if (r.t >= 5.9 && r.t <= 6.0 + 1e-9) least = std::min(least, r.force);
    if (r.t <= 8.0 + 1e-9) s.force_engaged_N = r.force;
  }
  s.com_rmse_mm = 1e3 * std::sqrt(ec / s.rows);
  s.force_released_N = least < 1e9 ? least : std::nan("");
  return s;
}

BalanceScore score_balance(const std::vector<WallPushTruthRow>& rows, char axis, double amplitude_m, double dt) {
  BalanceScore s;
  if (rows.empty()) return s;
  control::MinJerkFilter<2> ref(1.5, dt);
  ref.reset(Eigen::Vector2d::Zero());
  const Vector3 com0 = rows.front().com;
  const int a = axis == 'x' ? 0 : 1;
  double ec = 0;
  int k = 0;
  for (const auto& r : rows) {
    const int step = static_cast<int>(std::lround(r.t / dt));
    for (; k <= step; ++k) ref.step(balance_swing(k * dt, axis, amplitude_m));
    const Eigen::Vector2d e = r.com.head<2>() - com0.head<2>();
    ec += (e - ref.x()).squaredNorm(), ++s.rows;
    s.trace.push_back({r.t, e[a], ref.x()[a]});
  }
  s.com_rmse_mm = 1e3 * std::sqrt(ec / s.rows);
  return s;
}

namespace {
// FloatingTsid standing on both soles (their corners, μ = 0.8, the QP if asked) with the COM's xy
// task (priority 2) at q0's COM and the posture q0: chapter 6's controller on MuJoCo.
struct StandingController {
  control::FloatingTsid tsid;
  control::ComTask com;
  StandingController(const model::Model& m, const model::VectorX& q0, const sim::FloatingOptions& o)
      : tsid(m), com("com_xy", m, {true, true, false}) {
    using control::Contact;
    for (const std::string& s : o.stance.soles) {
      Contact& c = tsid.add_contact(s, m.frame_id(s), {true, true, true, true, true, true}, Contact::Mode::support);
      c.corners = o.stance.corners;
      c.mu = 0.8;
    }
    tsid.inequalities.enabled = o.inequalities;
    com.kp = o.com_kp, com.kd = o.com_kd;
    tsid.add_task(com, 2);
    tsid.set_posture(q0, o.posture_kp, o.posture_kd);
    model::Data d(m);
    model::forward_kinematics(m, d, q0);
    com.p_r = model::center_of_mass(m, d);
  }
  // One control period on the plant: τ (its time into res.step_us), then the plant's steps under
  // it. False, with res saying why, when τ is not finite or the robot fell (its base 25 cm off z0).
  bool step(MujocoPlant& plant, double dt, double z0, sim::FloatingResult& res) {
    const auto t0 = std::chrono::steady_clock::now();
    tau = tsid.compute(plant.q(), plant.v(), dt);
    res.step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (!tau.allFinite()) {
      res.finite = false;
      return false;
    }
    const int substeps = static_cast<int>(std::lround(dt / plant.timestep()));
    for (int s = 0; s < substeps; ++s) plant.step(tau);
    if (!plant.q().allFinite() || std::abs(plant.q()[2] - z0) > 0.25) {
      res.fell = true;
      return false;
    }
    return true;
  }
  model::VectorX tau;  // the last step's
};

// The floating twin in `scene`, at rest at q0 with ideal motors and F/T (as chapter 6's runs on our
// simulator), and the standing controller for it.
struct StandingRun {
  static PlantOptions ideal() {
    PlantOptions po;
    po.motor_cutoff_hz = 0, po.ft_cutoff_hz = 0;
    return po;
  }
  MujocoPlant plant;
  StandingController sc;
  StandingRun(const model::Model& m, const std::string& scene, const model::VectorX& q0, const sim::FloatingOptions& o)
      : plant(scene, m, ideal()), sc(m, q0, o) {
    plant.reset(q0, model::VectorX::Zero(m.nv));
  }
};
}  // namespace

sim::FloatingResult run_wall_push_mujoco(const model::Model& m, const std::string& twin_path, const sim::FloatingOptions& o) {
  using namespace control;
  model::Data d(m);
  const model::VectorX q0 = standing_posture(m, o.stance, o.leg_splay, true);
  const int hand = m.frame_id(o.stance.hand);
  StandingRun run(m, wall_push_scene(m, twin_path, q0, o.stance), q0, o);
  MujocoPlant& plant = run.plant;
  StandingController& sc = run.sc;
  FloatingTsid& tsid = sc.tsid;
  ComTask& com = sc.com;
  Contact& push = tsid.add_contact(o.stance.hand, hand, {false, true, false, false, false, false}, Contact::Mode::force);
  const Vector3 com0 = com.p_r;
  sim::WallPushReference ref(o.push_N, o.control_dt);
  FloatingResult res;
  double ef = 0, ec = 0;
  int nf = 0, nc = 0;
  const double T = o.duration_s > 0 ? o.duration_s : 9;
  for (double t = 0; t < T - 1e-9; t += o.control_dt) {
    ref.step(t);
    push.f_desired[0] = ref.force();
    com.p_r.head<2>() = com0.head<2>() + ref.com_offset(), com.v_r.head<2>() = ref.com_velocity(), com.a_r.head<2>() = ref.com_acceleration();
    if (!sc.step(plant, o.control_dt, q0[2], res)) break;
    double f = 0;  // the hand's force on the wall along y (robot on environment)
    for (const auto& c : plant.contacts("hand")) f -= c.force.y();
    model::forward_kinematics(m, d, plant.q());
    const Vector3 cm = model::center_of_mass(m, d);
    ec += (cm.head<2>() - com.p_r.head<2>()).squaredNorm(), ++nc;
    if (t >= 1.5) ef += std::pow(f - ref.force(), 2), ++nf;  // after the first second of the ramp (MuJoCo's soft contact settles)
    if (std::fmod(t + 1e-9, 0.01) < o.control_dt)
      res.trace.push_back({t, cm.x(), cm.y(), cm.z(), com.p_r.x(), com.p_r.y(), com0.z(), f, ref.force()});
  }
  res.metrics["force_rmse_N"] = nf ? std::sqrt(ef / nf) : 0;
  res.metrics["com_rmse_mm"] = nc ? 1e3 * std::sqrt(ec / nc) : 0;
  if (o.inequalities) res.metrics["qp_fallbacks"] = static_cast<double>(tsid.qp_fallbacks().total());
  return res;
}

sim::FloatingResult run_balance_mujoco(const model::Model& m, const std::string& twin_path, const sim::FloatingOptions& o) {
  using namespace control;
  model::Data d(m);
  const model::VectorX q0 = standing_posture(m, o.stance, o.leg_splay);
  StandingRun run(m, stand_scene(twin_path, o.stance), q0, o);
  MujocoPlant& plant = run.plant;
  StandingController& sc = run.sc;
  ComTask& com = sc.com;
  const Vector3 com0 = com.p_r;
  MinJerkFilter<2> ref(1.5, o.control_dt);
  ref.reset(com0.head<2>());
  FloatingResult res;
  double ec = 0;
  int nc = 0;
  const double T = o.duration_s > 0 ? o.duration_s : 10;
  for (double t = 0; t < T - 1e-9; t += o.control_dt) {
    ref.step(Eigen::Vector2d(com0.head<2>() + balance_swing(t, o.swing_axis, o.swing_m)));
    com.p_r.head<2>() = ref.x(), com.v_r.head<2>() = ref.v(), com.a_r.head<2>() = ref.a();
    if (!sc.step(plant, o.control_dt, q0[2], res)) break;
    model::forward_kinematics(m, d, plant.q());
    const Vector3 cm = model::center_of_mass(m, d);
    ec += (cm.head<2>() - ref.x()).squaredNorm(), ++nc;
    if (std::fmod(t + 1e-9, 0.01) < o.control_dt) res.trace.push_back({t, cm.x(), cm.y(), cm.z(), ref.x().x(), ref.x().y(), com0.z(), 0, 0});
  }
  res.metrics["com_rmse_mm"] = nc ? 1e3 * std::sqrt(ec / nc) : 0;
  if (o.inequalities) res.metrics["qp_fallbacks"] = static_cast<double>(sc.tsid.qp_fallbacks().total());
  return res;
}

sim::FloatingResult run_switch_support_mujoco(const model::Model& m, const std::string& twin_path, const sim::FloatingOptions& o) {
  using namespace control;
  model::Data d(m);
  const model::VectorX q0 = standing_posture(m, o.stance, o.leg_splay);
  model::forward_kinematics(m, d, q0);
  const double y_left = model::frame_placement(m, d, m.frame_id(o.stance.soles[0])).p.y();
  const double inward = model::frame_placement(m, d, m.frame_id(o.stance.soles[1])).p.y() > y_left ? 1 : -1;  // towards the right sole
  StandingRun run(m, stand_scene(twin_path, o.stance), q0, o);
  MujocoPlant& plant = run.plant;
  StandingController& sc = run.sc;
  FloatingTsid& tsid = sc.tsid;
  ComTask& com = sc.com;
  Contact& rf = tsid.contact(o.stance.soles[1]);
  const Vector3 com0 = com.p_r;
  MinJerkFilter<2> cref(1.5, o.control_dt);
  cref.reset(com0.head<2>());
  FloatingResult res;
  double ef = 0, ec = 0, jump = 0, f_start = 0, f_end = 0;
  int nf = 0, nc = 0;
  bool released = false, engaged = false;
  model::VectorX tau_prev;
  const double T = o.duration_s > 0 ? o.duration_s : 12;
  for (double t = 0; t < T - 1e-9; t += o.control_dt) {
    Eigen::Vector2d xd = com0.head<2>();
    if (t >= 0.5 && t < 9) xd.y() = y_left + 0.01 * inward;  // over the left sole, as run_switch_support
    cref.step(xd);
    com.p_r.head<2>() = cref.x(), com.v_r.head<2>() = cref.v(), com.a_r.head<2>() = cref.a();
    if (!released && t >= 4) tsid.release(o.stance.soles[1], 2.0), released = true, f_start = rf.force[2];
    if (!engaged && t >= 6) tsid.engage(o.stance.soles[1], 2.0), engaged = true;
    const bool force_mode = rf.mode == Contact::Mode::force;
    if (!sc.step(plant, o.control_dt, q0[2], res)) break;
    if (tau_prev.size()) jump = std::max(jump, (sc.tau - tau_prev).cwiseAbs().maxCoeff());
    tau_prev = sc.tau;
    if (engaged && rf.mode == Contact::Mode::support && f_end == 0) f_end = rf.force[2];
    Vector3 f = Vector3::Zero();  // the right sole on the ground (robot on environment)
    for (const auto& c : plant.contacts(kRightSoleGeom)) f -= c.force;
    if (force_mode) ef += (f - rf.f_desired.head<3>()).squaredNorm(), ++nf;
    model::forward_kinematics(m, d, plant.q());
    const Vector3 cm = model::center_of_mass(m, d);
    ec += (cm.head<2>() - cref.x()).squaredNorm(), ++nc;
    if (std::fmod(t + 1e-9, 0.01) < o.control_dt)
      res.trace.push_back({t, cm.x(), cm.y(), cm.z(), cref.x().x(), cref.x().y(), com0.z(), f.z(), rf.force[2]});
  }
  res.metrics["force_rmse_N"] = nf ? std::sqrt(ef / nf) : 0;
  res.metrics["com_rmse_mm"] = nc ? 1e3 * std::sqrt(ec / nc) : 0;
  res.metrics["max_torque_jump_Nm"] = jump;
  res.metrics["released_from_N"] = f_start;
  res.metrics["engaged_to_N"] = f_end;
  if (o.inequalities) res.metrics["qp_fallbacks"] = static_cast<double>(tsid.qp_fallbacks().total());
  return res;
}

}  // namespace skinwbc::sim
