#include "skinwbc/sim/forearm_force.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "skinwbc/control/contact_force_law.hpp"
#include "skinwbc/estimation/skin_contacts.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"

namespace skinwbc::sim {

namespace {
constexpr double kForearmRadius = 0.032;  // the skin's cylinder (make_forearm_patch)
constexpr double kSigma = 0.005;          // m: the pressure kernel of one contact on the taxels
constexpr double kGain = 40;              // counts per N at the contact's centre
}  // namespace

model::VectorX forearm_force_posture(const model::Model& m) {
  model::VectorX q0 = m.neutral();
  q0[m.joint("r_shoulder_pitch").idx_v] = -0.6;
  q0[m.joint("r_shoulder_roll").idx_v] = -0.2;
  q0[m.joint("r_elbow").idx_v] = -1.0;
  return q0;
}

std::string forearm_force_object(const model::Model& m, const model::VectorX& q0, ForearmForceOptions::Object object) {
  using Object = ForearmForceOptions::Object;
  model::Data d(m);
  model::forward_kinematics(m, d, q0);
  const model::SE3 Xf = model::frame_placement(m, d, m.frame_id("r_forearm"));
  const Vector3 up = Xf.R.col(0);  // the patch's side
  // The object touches the skin's surface at 10 cm from the elbow, 9 cm from the end-effector.
  const Vector3 touch = Xf.p + Xf.R * Vector3(kForearmRadius, 0, -0.10);
  char g[1200];
  if (object == Object::tripod) {
    const Vector3 along = -Xf.R.col(2);  // towards the hand
    const Vector3 across = up.cross(along).normalized();
    const double r = 0.01, half = 0.05, slant = 30 * M_PI / 180, tilt = 10 * M_PI / 180;
    const Vector3 dir = std::cos(tilt) * (std::cos(slant) * across + std::sin(slant) * along) + std::sin(tilt) * up;
    const Vector3 c = touch + r * up;  // the pan bar, touching the skin at its middle
    const Vector3 a = c - half * dir, b = c + half * dir;
    const double rk = 0.008;
    const Vector3 k = touch - 0.025 * along + (rk - 0.004) * up;  // the knob, 4 mm proud, towards the elbow
    std::snprintf(g, sizeof g,
                  "<geom name=\"object\" type=\"capsule\" size=\"%.4f\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\" friction=\"0.3 0.005 0.0001\"/>\n"
                  "<geom name=\"object_knob\" type=\"sphere\" size=\"%.4f\" pos=\"%.6f %.6f %.6f\" friction=\"0.3 0.005 0.0001\"/>",
                  r, a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), rk, k.x(), k.y(), k.z());
  } else if (object != Object::rope) {
    const Vector3 c = touch + 0.01 * up;  // a rigid bar across the forearm, the forearm slides under it
    std::snprintf(g, sizeof g,
                  "<geom name=\"object\" type=\"capsule\" size=\"0.01\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\" friction=\"0.3 0.005 0.0001\"/>",
                  c.x(), c.y() - 0.06, c.z(), c.x(), c.y() + 0.06, c.z());
  } else {
    const Vector3 c = touch + 0.004 * up;  // a rope across the forearm
    std::snprintf(g, sizeof g, "<geom name=\"object\" type=\"capsule\" size=\"0.004\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\"/>", c.x(),
                  c.y() - 0.06, c.z(), c.x(), c.y() + 0.06, c.z());
  }
  return g;
}

ForearmScore score_forearm_force(const std::vector<ForearmTruthRow>& rows, bool parallel, double amplitude_m, double period_s, double force_N,
                                 bool fixed_direction) {
  const double fN = force_N > 0 ? force_N : parallel ? 3 : 5;
  ForearmScore s;
  if (rows.empty()) return s;
  const Vector3 x0 = rows.front().x_hand;
  double ef = 0, ep = 0;
  for (const auto& r : rows) {
    if (r.t < 1.0 - 1e-9) continue;
    const double n = r.f_forearm.norm();
    const Vector3 f_d = parallel && !fixed_direction && n > fN / 2 ? Vector3(fN * r.f_forearm / n) : Vector3(-fN * Vector3::UnitX());
    ef += (r.f_forearm - f_d).norm();
    Vector3 x_d = x0;
    x_d.x() -= 0.5 * amplitude_m * (1 - std::cos(2 * M_PI * r.t / period_s));
    ep += (x_d - r.x_hand).norm();
    ++s.rows;
  }
  if (s.rows > 0) s.force_error_N = ef / s.rows, s.position_error_cm = parallel ? 100 * ep / s.rows : 0;
  return s;
}

ForearmForceResult run_forearm_force(const model::Model& m, const ForearmForceOptions& o) {
  using Mode = ForearmForceOptions::Mode;
  const bool parallel = o.mode == Mode::parallel;
  model::Data d(m);
  const model::VectorX q0 = forearm_force_posture(m);
  const int forearm = m.frame_id("r_forearm");
  std::string scene = edit_mjcf(read_text(o.twin), {{"r_forearm", kForearmSkinGeom}},
                                forearm_force_object(m, q0,
                                                     o.object != ForearmForceOptions::Object::by_law ? o.object
                                                     : parallel                                      ? ForearmForceOptions::Object::bar
                                                                                                     : ForearmForceOptions::Object::rope),
                                "");
  scene.insert(scene.find("<size"), "<option timestep=\"0.0005\"/>\n");
  PlantOptions po;
  po.motor_cutoff_hz = o.motor_cutoff_hz;
  MujocoPlant plant(scene, m, po);
  plant.reset(q0, model::VectorX::Zero(m.nv));

  const estimation::SkinPatch patch = estimation::make_forearm_patch();
  estimation::SkinContactDetector detector(patch, forearm, 10);
  estimation::ContactList contacts;
  std::vector<std::uint8_t> act(patch.taxels.size());
  std::mt19937 rng(o.seed);
  std::uniform_int_distribution<int> noise(-2, 2);

  control::ContactForceLawOptions lo;
  lo.law = parallel ? control::ContactForceLawOptions::Law::parallel : control::ContactForceLawOptions::Law::feedforward;
  lo.force_N = o.force_N > 0 ? o.force_N : parallel ? 3 : 5;  // §4.3.2.2, §4.3.2.1
  lo.amplitude_m = o.amplitude_m, lo.period_s = o.period_s;
  lo.hold_kp = o.hold_kp, lo.hold_kd = o.hold_kd;
  lo.use_skin = o.use_skin;
  lo.k_f = o.k_f, lo.k_i = o.k_i, lo.fixed_direction = o.fixed_direction;
  control::ContactForceLaw law(m, lo);
  law.start(d, q0);
  const double T = o.duration > 0 ? o.duration : parallel ? 16.0 : 6.0, t_measure = 1.0, dt = 1e-3;
  const int substeps = static_cast<int>(std::lround(dt / plant.timestep()));
  ForearmForceResult r;
  Vector3 f_meas = Vector3::Zero();
  double ef = 0, ep = 0, el = 0, fsum = 0;
  int n = 0;
  for (double t = 0; t < T - 1e-9; t += dt) {
    const model::VectorX q = plant.q(), v = plant.v();
    r.max_joint_travel_deg = std::max(r.max_joint_travel_deg, (q - q0).cwiseAbs().maxCoeff() * 180 / M_PI);
    // The truth: MuJoCo's contacts on the forearm.
    const auto truth = plant.contacts("forearm_skin");
    Vector3 f = Vector3::Zero(), p_true = Vector3::Zero();
    double fn = 0;
    for (const auto& c : truth) f += c.force, p_true += c.normal_force * c.position, fn += c.normal_force;
    if (fn > 0) p_true /= fn;
    // The skin: pressure at each taxel, 8-bit, noisy; then the detector.
    model::forward_kinematics(m, d, q);
    const model::SE3 X = model::frame_placement(m, d, forearm);
    for (std::size_t i = 0; i < act.size(); ++i) {
      double a = noise(rng);
      for (const auto& c : truth) {
        const Vector3 cl = X.R.transpose() * (c.position - X.p);
        a += kGain * c.normal_force * std::exp(-(patch.taxels[i].p - cl).squaredNorm() / (2 * kSigma * kSigma));
      }
      act[i] = static_cast<std::uint8_t>(std::clamp(std::lround(a), 0L, 255L));
    }
    contacts.count = 0;
    detector.detect(act, contacts);
    if (contacts.count > 0) {
      ++r.skin_samples;
      law.set_skin_contact(contacts.items[0].cop);
    }
    if (o.force_cutoff_hz > 0) f_meas += (1 - std::exp(-2 * M_PI * o.force_cutoff_hz * dt)) * (f - f_meas);
    else f_meas = f;
    const model::VectorX& tau = law.update(d, q, v, f_meas, dt);
    const Vector3 cop_world = law.contact_point();
    const Vector3 f_d = law.f_d(), x_d = law.x_d(), x_h = law.x_hand();
    if (!tau.allFinite()) {
      r.finite = false;
      break;
    }
    for (int s = 0; s < substeps; ++s) plant.step(tau);
    if (t >= t_measure) {
      ef += (f - f_d).norm();
      ep += (x_d - x_h).norm();
      el += fn > 0 ? (cop_world - p_true).norm() : 0;
      fsum += f.norm();
      ++n;
    }
    if (std::fmod(t + 1e-9, 0.01) < dt) r.truth.push_back({t, X.R.transpose() * f, x_h});
    if (std::fmod(t + 1e-9, 0.01) < dt) r.trace.push_back({t, f.norm(), f_d.norm(), (x_d - x_h).norm(), fn > 0 ? (cop_world - p_true).norm() : 0});
  }
  if (n > 0) {
    r.force_error_N = ef / n;
    r.position_error_cm = parallel ? 100 * ep / n : 0;
    r.localisation_error_mm = 1e3 * el / n;
    r.mean_force_N = fsum / n;
  }
  return r;
}

}  // namespace skinwbc::sim
