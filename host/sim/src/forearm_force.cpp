#include "skinwbc/sim/forearm_force.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "skinwbc/control/contact_force_law.hpp"
#include "skinwbc/estimation/skin_contacts.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"

namespace skinwbc::sim {

namespace {
constexpr double kSigma = 0.005;  // m: the pressure kernel of one contact on the taxels
constexpr double kGain = 40;      // counts per N at the contact's centre
}  // namespace

namespace {
// The object's geoms touching the skin at `touch` (world): `up` the skin's outward normal there,
// `along` the forearm towards the hand; the rope and the bar lie along `across`.
std::string object_geoms(const Vector3& touch, const Vector3& up, const Vector3& along, const Vector3& across, ForearmForceOptions::Object object) {
  using Object = ForearmForceOptions::Object;
  char g[1200];
  if (object == Object::tripod) {
    const Vector3 side = up.cross(along).normalized();
    const double r = 0.01, half = 0.05, slant = 30 * M_PI / 180, tilt = 10 * M_PI / 180;
    const Vector3 dir = std::cos(tilt) * (std::cos(slant) * side + std::sin(slant) * along) + std::sin(tilt) * up;
    const Vector3 c = touch + r * up;  // the pan bar, touching the skin at its middle
    const Vector3 a = c - half * dir, b = c + half * dir;
    const double rk = 0.008;
    const Vector3 k = touch - 0.025 * along + (rk - 0.004) * up;  // the knob, 4 mm proud, towards the elbow
    std::snprintf(g, sizeof g,
                  "<geom name=\"object\" type=\"capsule\" size=\"%.4f\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\" friction=\"0.3 0.005 0.0001\"/>\n"
                  "<geom name=\"object_knob\" type=\"sphere\" size=\"%.4f\" pos=\"%.6f %.6f %.6f\" friction=\"0.3 0.005 0.0001\"/>",
                  r, a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), rk, k.x(), k.y(), k.z());
    return g;
  }
  const bool bar = object != Object::rope;  // a rigid bar the forearm slides under, or a rope
  const double r = bar ? 0.01 : 0.004;
  const Vector3 c = touch + r * up, a = c - 0.06 * across, b = c + 0.06 * across;
  std::snprintf(g, sizeof g, "<geom name=\"object\" type=\"capsule\" size=\"%.4g\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\"%s/>", r, a.x(), a.y(),
                a.z(), b.x(), b.y(), b.z(), bar ? " friction=\"0.3 0.005 0.0001\"" : "");
  return g;
}
}  // namespace

std::string forearm_force_object(const model::Model& m, const model::VectorX& q0, const std::string& frame, ForearmForceOptions::Object object) {
  model::Data d(m);
  model::forward_kinematics(m, d, q0);
  const model::SE3 Xf = model::frame_placement(m, d, m.frame_id(frame));
  // The object touches the cylinder at its centre, on +x; the rope and the bar lie along the
  // world's y, across the forearm pointing forward.
  const estimation::CylinderPatchSpec spec;  // the generated patch's cylinder
  const Vector3 touch = Xf.p + Xf.R * Vector3(spec.radius, 0, spec.z_centre);
  return object_geoms(touch, Xf.R.col(0), -Xf.R.col(2), Vector3::UnitY(), object);
}

ForearmScene forearm_scene(const model::Model& m, const model::VectorX& q0, const estimation::SkinPatch& patch, bool generated,
                           const std::string& hand_frame, ForearmForceOptions::Object object, double shift_m) {
  ForearmScene fs;
  if (generated) {
    fs.cover_geom = generated_cover_geom();
    fs.object_xml = forearm_force_object(m, q0, patch.frame, object);
    return fs;
  }
  model::Data d(m);
  model::forward_kinematics(m, d, q0);
  const model::SE3 X = model::frame_placement(m, d, m.frame_id(patch.frame));
  const Vector3 hand = model::frame_placement(m, d, m.frame_id(hand_frame)).p;
  // The touch faces up (against gravity); shifted towards the elbow from the patch's middle.
  const Vector3 to_hand = X.R.transpose() * (hand - X.p);
  const SkinCover cover = fit_skin_cover(patch, X.R.transpose() * -m.gravity.normalized(), -to_hand, shift_m);
  const estimation::Taxel& t = patch.taxels[static_cast<std::size_t>(cover.touch)];
  const Vector3 touch = X.act(t.p), up = X.R * t.n;
  Vector3 along = X.R * cover.axis;
  if ((hand - touch).dot(along) < 0) along = -along;
  fs.object_xml = object_geoms(touch, up, along, up.cross(along).normalized(), object);
  char g[400];
  std::snprintf(g, sizeof g,
                "<geom name=\"forearm_skin\" type=\"capsule\" size=\"%.5f\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\" mass=\"0\" contype=\"1\" "
                "conaffinity=\"1\"/>",
                cover.radius, cover.from.x(), cover.from.y(), cover.from.z(), cover.to.x(), cover.to.y(), cover.to.z());
  fs.cover_geom = g;
  fs.push_local = t.n, fs.path = -along;  // pushing out of the skin; the hand's path back towards the elbow
  fs.touch = cover.touch;
  return fs;
}

std::string generated_cover_geom() {
  const estimation::CylinderPatchSpec spec;
  char g[300];
  std::snprintf(
      g, sizeof g,
      "<geom name=\"forearm_skin\" type=\"capsule\" size=\"%.6g\" fromto=\"0 0 %.6g 0 0 %.6g\" mass=\"0\" contype=\"1\" conaffinity=\"1\"/>",
      spec.radius, spec.z_centre + 0.07, spec.z_centre - 0.07);
  return g;
}

SkinCover fit_skin_cover(const estimation::SkinPatch& patch, const Vector3& side, const Vector3& toward, double shift) {
  std::vector<int> in;
  for (std::size_t i = 0; i < patch.taxels.size(); ++i)
    if (patch.taxels[i].n.norm() > 0.5) in.push_back(static_cast<int>(i));
  const std::string who = "skin cover of '" + patch.name + "'";
  if (in.size() < 3) throw std::invalid_argument(who + ": fewer than 3 taxels");
  model::Matrix3 N = model::Matrix3::Zero();
  for (int i : in) N += patch.taxels[static_cast<std::size_t>(i)].n * patch.taxels[static_cast<std::size_t>(i)].n.transpose();
  const Eigen::SelfAdjointEigenSolver<model::Matrix3> es(N);
  if (es.eigenvalues()[1] < 0.05 * static_cast<double>(in.size()))
    throw std::invalid_argument(who + ": its normals do not turn about an axis (a flat patch), so no cylinder fits it");
  SkinCover c;
  c.axis = es.eigenvectors().col(0);
  // The circle across the axis, least squares (Kasa): 2 a x + 2 b y + k = x^2 + y^2, r^2 = k + a^2 + b^2.
  const Vector3 u = c.axis.unitOrthogonal(), w = c.axis.cross(u);
  Eigen::MatrixX3d A(static_cast<long>(in.size()), 3);
  Eigen::VectorXd rhs(static_cast<long>(in.size()));
  double smin = 1e30, smax = -1e30;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const Vector3& p = patch.taxels[static_cast<std::size_t>(in[k])].p;
    const double x = p.dot(u), y = p.dot(w), s = p.dot(c.axis);
    A.row(static_cast<long>(k)) << 2 * x, 2 * y, 1;
    rhs[static_cast<long>(k)] = x * x + y * y;
    smin = std::min(smin, s), smax = std::max(smax, s);
  }
  const Eigen::Vector3d abk = A.colPivHouseholderQr().solve(rhs);
  const double r2 = abk[2] + abk[0] * abk[0] + abk[1] * abk[1];
  if (!(r2 > 1e-6)) throw std::invalid_argument(who + ": no circle fits its taxels across the axis");
  c.radius = std::sqrt(r2);
  // The touch taxel: facing `side` (within 0.15 of the best), nearest the middle (+ shift) along the axis.
  double top = -2;
  for (int i : in) top = std::max(top, side.dot(patch.taxels[static_cast<std::size_t>(i)].n));
  const double mid = (smin + smax) / 2 + (c.axis.dot(toward) < 0 ? -shift : shift);
  double best = 1e30;
  for (int i : in) {
    const auto& t = patch.taxels[static_cast<std::size_t>(i)];
    const double off = std::abs(t.p.dot(c.axis) - mid);
    if (side.dot(t.n) >= top - 0.15 && off < best) best = off, c.touch = i;
  }
  const auto& t = patch.taxels[static_cast<std::size_t>(c.touch)];
  const Vector3 line = t.p - c.radius * t.n;  // on the capsule's axis, under the touch taxel
  const double st = t.p.dot(c.axis);
  c.from = line + (smin - 0.02 - st) * c.axis, c.to = line + (smax + 0.02 - st) * c.axis;
  return c;
}

ForearmScore score_forearm_force(const std::vector<ForearmTruthRow>& rows, bool parallel, double amplitude_m, double period_s, double force_N,
                                 bool fixed_direction, const Vector3& push_local) {
  const double fN = force_N > 0 ? force_N : parallel ? 3 : 5;
  ForearmScore s;
  if (rows.empty()) return s;
  const Vector3 x0 = rows.front().x_hand;
  double ef = 0, ep = 0;
  for (const auto& r : rows) {
    if (r.t < 1.0 - 1e-9) continue;
    const double n = r.f_forearm.norm();
    const Vector3 f_d = parallel && !fixed_direction && n > fN / 2 ? Vector3(fN * r.f_forearm / n) : Vector3(-fN * push_local.normalized());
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
  const SkinArm& arm = o.arm;
  const bool generated = o.patch.taxels.empty();  // the generated forearm in arm.frame
  if (arm.joints.empty() || arm.hand.empty() || (generated && arm.frame.empty()))
    throw std::invalid_argument(
        "forearm-force: name the arm: its patch's frame, the force-controlled joints and the hand (ROBOT.stance.yaml: forearm)");
  model::VectorX q0 = posture_on_neutral(m, arm.posture, "the forearm-force posture");
  const estimation::SkinPatch patch = generated ? estimation::make_forearm_patch(arm.frame) : o.patch;
  const int forearm = m.frame_id(patch.frame);
  const auto object = o.object != ForearmForceOptions::Object::by_law ? o.object
                      : parallel                                      ? ForearmForceOptions::Object::bar
                                                                      : ForearmForceOptions::Object::rope;
  const ForearmScene fs = forearm_scene(m, q0, patch, generated, arm.hand, object, parallel ? o.amplitude_m / 2 : 0);
  const Vector3 push_local = fs.push_local, path = fs.path;
  std::string scene = edit_mjcf(read_text(o.twin), {{m.frames[static_cast<std::size_t>(forearm)].name, fs.cover_geom}}, fs.object_xml, "");
  const auto size_at = scene.find("<size");
  scene.insert(size_at != std::string::npos ? size_at : scene.find("<worldbody"), "<option timestep=\"0.0005\"/>\n");
  PlantOptions po;
  po.motor_cutoff_hz = o.motor_cutoff_hz;
  MujocoPlant plant(scene, m, po);
  plant.reset(q0, model::VectorX::Zero(m.nv));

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
  lo.joints = arm.joints, lo.contact_frame = patch.frame, lo.end_effector = arm.hand;
  lo.push_local = push_local, lo.path = path;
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
      if (patch.taxels[i].n.norm() < 0.5) {  // a slot with no taxel (iCub's all-zero lines)
        act[i] = 0;
        continue;
      }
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
