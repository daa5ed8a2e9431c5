#include "skinwbc/sim/floating_scenarios.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "skinwbc/control/trajectory.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"

namespace skinwbc::sim {

control::FloatingResult run_wall_push_mujoco(const model::Model& m, const std::string& twin_path, const control::FloatingOptions& o) {
  using namespace control;
  model::Data d(m);
  model::VectorX q0 = standing_posture(m, o.leg_splay);
  q0[m.joint("r_shoulder_roll").idx_q] = -0.7;
  q0[m.joint("r_elbow").idx_q] = -0.4;
  const int hand = m.frame_id("r_hand");
  model::forward_kinematics(m, d, q0);
  const Vector3 ph = model::frame_placement(m, d, hand).p;
  const double r_hand = 0.01;
  char wall[300];  // its face just touching the hand's sphere
  std::snprintf(wall, sizeof wall, "<geom name=\"wall\" type=\"box\" size=\"0.3 0.02 0.4\" pos=\"%.6f %.6f %.6f\" condim=\"1\"/>", ph.x(),
                ph.y() - r_hand - 0.02, ph.z());
  const std::string sole = "<geom type=\"box\" size=\"0.1 0.05 0.005\" pos=\"0 0 0.005\" friction=\"1 0.005 0.0001\"/>";
  const std::string scene =
      edit_mjcf(read_text(twin_path), {{"l_sole", sole}, {"r_sole", sole}, {"r_hand", "<geom name=\"hand\" type=\"sphere\" size=\"0.01\" condim=\"1\"/>"}},
                std::string("<geom name=\"ground\" type=\"plane\" size=\"5 5 0.1\"/>") + wall, "");
  std::string sc = scene;
  sc.insert(sc.find("<size"), "<option timestep=\"0.0005\"/>\n");
  PlantOptions po;
  po.motor_cutoff_hz = 0;  // ideal motors, as the chapter 6 runs on our simulator
  po.ft_cutoff_hz = 0;
  MujocoPlant plant(sc, m, po);
  plant.reset(q0, model::VectorX::Zero(m.nv));

  FloatingTsid tsid(m);
  for (const char* s : {"l_sole", "r_sole"}) {
    Contact& c = tsid.add_contact(s, m.frame_id(s), {true, true, true, true, true, true}, Contact::Mode::support);
    c.corners = {{0.1, 0.05, 0}, {0.1, -0.05, 0}, {-0.1, 0.05, 0}, {-0.1, -0.05, 0}};
    c.mu = 0.8;
  }
  tsid.inequalities.enabled = o.inequalities;
  Contact& push = tsid.add_contact("r_hand", hand, {false, true, false, false, false, false}, Contact::Mode::force);
  ComTask com("com_xy", m, {true, true, false});
  com.kp = o.com_kp, com.kd = o.com_kd;
  tsid.add_task(com, 2);
  tsid.set_posture(q0, o.posture_kp, o.posture_kd);
  const Vector3 com0 = model::center_of_mass(m, d);
  com.p_r = com0;
  MinJerkFilter<1> fref(1.0, o.control_dt);
  MinJerkFilter<2> cref(1.5, o.control_dt);
  fref.reset(Eigen::Matrix<double, 1, 1>(0.0));
  cref.reset(com0.head<2>());
  const int substeps = static_cast<int>(std::lround(o.control_dt / plant.timestep()));
  FloatingResult res;
  double ef = 0, ec = 0;
  int nf = 0, nc = 0;
  for (double t = 0; t < 9 - 1e-9; t += o.control_dt) {
    fref.step(Eigen::Matrix<double, 1, 1>(t < 0.5 ? 0.0 : -o.push_N));
    Eigen::Vector2d xd = com0.head<2>();
    xd.y() += t >= 3 && t < 6 ? -0.03 : 0.0;
    cref.step(xd);
    push.f_desired[0] = fref.x()[0];
    com.p_r.head<2>() = cref.x(), com.v_r.head<2>() = cref.v(), com.a_r.head<2>() = cref.a();
    const auto t0 = std::chrono::steady_clock::now();
    const model::VectorX tau = tsid.compute(plant.q(), plant.v(), o.control_dt);
    res.step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (!tau.allFinite()) {
      res.finite = false;
      break;
    }
    for (int s = 0; s < substeps; ++s) plant.step(tau);
    if (!plant.q().allFinite() || std::abs(plant.q()[2] - q0[2]) > 0.25) {
      res.fell = true;
      break;
    }
    double f = 0;  // the hand's force on the wall along y (robot on environment)
    for (const auto& c : plant.contacts("hand")) f -= c.force.y();
    model::forward_kinematics(m, d, plant.q());
    const Vector3 cm = model::center_of_mass(m, d);
    ec += (cm.head<2>() - cref.x()).squaredNorm(), ++nc;
    if (t >= 1.5) ef += std::pow(f - fref.x()[0], 2), ++nf;  // after the first second of the ramp (MuJoCo's soft contact settles)
    if (std::fmod(t + 1e-9, 0.01) < o.control_dt) res.trace.push_back({t, cm.x(), cm.y(), cm.z(), cref.x().x(), cref.x().y(), com0.z(), f, fref.x()[0]});
  }
  res.metrics["force_rmse_N"] = nf ? std::sqrt(ef / nf) : 0;
  res.metrics["com_rmse_mm"] = nc ? 1e3 * std::sqrt(ec / nc) : 0;
  return res;
}

}  // namespace skinwbc::sim
