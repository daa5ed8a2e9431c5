#include "skinwbc/sim/sim_robot.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/forearm_force.hpp"

namespace skinwbc::sim {

estimation::SkinPatch forearm_patch(const SimRobotOptions& o) {
  const std::string& frame = o.stance.forearm.frame;
  if (o.skin_taxels.empty()) return frame.empty() ? estimation::SkinPatch{} : estimation::make_forearm_patch(frame);
  if (frame.empty()) throw std::invalid_argument(o.skin_taxels + ": the stance has no forearm (the frame its taxels are in)");
  return estimation::read_skin_patch(o.skin_taxels, "", frame);
}

std::string build_scene(const model::Model& m, const VectorX& q0, const SimRobotOptions& o, const estimation::SkinPatch& patch) {
  if (o.scene == "wall-push" || o.scene == "stand") {
    if (!m.floating()) throw std::invalid_argument("scene " + o.scene + ": needs the floating-base model");
    return o.scene == "stand" ? stand_scene(o.twin, o.stance) : wall_push_scene(m, o.twin, q0, o.stance);
  }
  std::string world, opt = "<option timestep=\"0.0005\"/>\n", sensors;
  const SkinArm& arm = o.stance.forearm;
  std::vector<std::pair<std::string, std::string>> bodies;
  if (!arm.ft.empty()) {  // the F/T site on the sensor's frame
    bodies.push_back({arm.ft, "<site name=\"ft\"/>"});
    sensors = "<force name=\"ft_force\" site=\"ft\"/><torque name=\"ft_torque\" site=\"ft\"/>";
  }
  const bool forearm = o.scene.rfind("forearm-", 0) == 0;
  if (forearm && arm.frame.empty()) throw std::invalid_argument("scene " + o.scene + ": the stance has no forearm (the arm with the skin)");
  if (o.scene == "forearm-press") {
    if (!o.skin_taxels.empty())
      throw std::invalid_argument("scene forearm-press: the generated patch's (a positions file's cover: forearm-rope, -bar or -tripod)");
    model::Data d(m);
    model::forward_kinematics(m, d, q0);
    const model::SE3 X = model::frame_placement(m, d, m.frame_id(arm.frame));
    const Vector3 up = X.R.col(0), along = X.R.col(2), across = up.cross(along).normalized();
    const estimation::CylinderPatchSpec spec;  // the generated patch's cylinder: the bar at its centre
    const Vector3 c = X.p + X.R * Vector3(spec.radius, 0, spec.z_centre) + (0.01 - o.press_depth) * up;  // a 1 cm bar, pressed in
    char g[400];
    std::snprintf(g, sizeof g, "<geom name=\"object\" type=\"capsule\" size=\"0.01\" fromto=\"%.6f %.6f %.6f %.6f %.6f %.6f\"/>",
                  c.x() - 0.06 * across.x(), c.y() - 0.06 * across.y(), c.z() - 0.06 * across.z(), c.x() + 0.06 * across.x(),
                  c.y() + 0.06 * across.y(), c.z() + 0.06 * across.z());
    world = g;
    bodies.push_back({arm.frame, generated_cover_geom()});
  } else if (o.scene == "forearm-rope" || o.scene == "forearm-bar" || o.scene == "forearm-tripod") {  // forearm-force's objects, there from the start
    using Object = ForearmForceOptions::Object;
    const Object object = o.scene == "forearm-bar" ? Object::bar : o.scene == "forearm-tripod" ? Object::tripod : Object::rope;
    // As direct mode's: the parallel law's objects half its 5 cm path towards the elbow.
    const ForearmScene fs = forearm_scene(m, q0, patch, o.skin_taxels.empty(), arm.hand, object, object == Object::rope ? 0 : 0.025);
    world = fs.object_xml;
    bodies.push_back({arm.frame, fs.cover_geom});
  } else if (o.scene != "empty") {
    throw std::invalid_argument("unknown scene '" + o.scene +
                                "' (empty, forearm-press, forearm-rope, forearm-bar, forearm-tripod, wall-push, stand)");
  }
  std::string x = edit_mjcf(read_text(o.twin), bodies, world, sensors);
  x.insert(x.find("<size"), opt);
  return x;
}

SimRobot::SimRobot(const model::Model& m, const VectorX& q0, const SimRobotOptions& o)
    : m_(m), d_(m), o_(o), patch_(forearm_patch(o)), plant_(build_scene(m, q0, o, patch_), m, o.plant), skin_(patch_) {
  wall_ = o.scene == "wall-push", stand_ = o.scene == "stand";
  has_object_ = o.scene != "empty" && !wall_ && !stand_;
  const SkinArm& arm = o.stance.forearm;
  if (!wall_ && !stand_) {
    if (arm.frame.empty() || arm.ft.empty())
      throw std::invalid_argument("scene " + o.scene + ": the stance has no forearm (its skin's frame and F/T sensor)");
    forearm_ = m.frame_id(arm.frame), hand_ = m.frame_id(arm.hand);
  }
  pressed_ = o.scene != "forearm-press";  // the rope and the bar are there from the start
  if (!pressed_) plant_.set_collides("object", false);
  plant_.reset(q0, VectorX::Zero(m.nv));
  if ((wall_ || stand_) && (!o.skin_boards.empty() || o.ft_board >= 0))
    throw std::invalid_argument("scene " + o.scene + ": no skin or F/T physics in it");
  const std::size_t slots = o.skin_boards.size() * simshm::kSkinValues;
  if (!o.skin_boards.empty() && (skin_.taxels() > slots || skin_.taxels() <= slots - simshm::kSkinValues))
    throw std::invalid_argument("the forearm's " + std::to_string(skin_.taxels()) + " taxel slots need " +
                                std::to_string((skin_.taxels() + simshm::kSkinValues - 1) / simshm::kSkinValues) + " skin boards (" +
                                std::to_string(simshm::kSkinValues) + " a board), not " + std::to_string(o.skin_boards.size()));
  if (!wall_ && !stand_) {
    plant_.update_ft("ft");
    plant_.prime_ft(model::gravity_torques(m_, d_, q0).tail(plant_.tau_applied().size()));  // the resting reading: the arm held, not falling
  }
  if (!o.sensors.empty()) {
    writer_ = std::make_unique<SensorWriter>(o.sensors);
    // The resting readings before the first step: the boards take their baselines from them.
    simshm::Reading r;
    r.skin.fill(20000);
    if (!o_.skin_boards.empty()) {
      skin_.sample({}, 0, raw_);
      write_skin(r);
    }
    if (o_.ft_board >= 0) r.strain = ft_.sample(plant_.ft("ft")), writer_->write(o_.ft_board, r);
  }
  if (!o.truth.empty()) {
    truth_.open(o.truth);
    if (!truth_) throw std::runtime_error(o.truth + ": cannot write");
    truth_ << (wall_    ? "t,com_x,com_y,com_z,f_wall_y,base_z\n"
               : stand_ ? "t,com_x,com_y,com_z,f_r_sole_z,base_z\n"
                        : "t,x,y,z,fx,fy,fz,x_forearm,y_forearm,z_forearm,fx_forearm,fy_forearm,fz_forearm,x_hand,y_hand,z_hand\n");
  }
}

void SimRobot::step(const VectorX& tau, std::uint32_t sync_cycle) {
  if (has_object_ && !pressed_ && plant_.time() >= o_.press_at) {  // the bar arrives where the forearm is now
    model::forward_kinematics(m_, d_, plant_.q());
    const model::SE3 X = model::frame_placement(m_, d_, forearm_);
    const Vector3 up = X.R.col(0), across = up.cross(Vector3(X.R.col(2))).normalized();
    const estimation::CylinderPatchSpec spec;  // the generated patch's cylinder: the bar at its centre
    plant_.place_geom("object", X.p + X.R * Vector3(spec.radius, 0, spec.z_centre) + (0.01 - o_.press_depth) * up, across);
    plant_.set_collides("object", true);
    pressed_ = true;
  }
  const int n = std::max(1, static_cast<int>(std::lround(1e-3 / plant_.timestep())));
  for (int k = 0; k < n; ++k) plant_.step(tau);
  observe(sync_cycle);
}

// raw_ to the skin boards, 192 slots each (slots past the patch's end at rest); r.skin is reused.
void SimRobot::write_skin(simshm::Reading& r) {
  for (std::size_t b = 0; b < o_.skin_boards.size(); ++b) {
    r.skin.fill(20000);
    for (std::size_t k = 0; k < r.skin.size(); ++k) {
      const std::size_t i = b * r.skin.size() + k;
      if (i < raw_.size()) r.skin[k] = raw_[i];
    }
    writer_->write(o_.skin_boards[b], r);
  }
  r.skin.fill(20000);
}

void SimRobot::hold(std::uint32_t sync_cycle) {
  plant_.hold(1e-3);
  observe(sync_cycle);
}

void SimRobot::observe(std::uint32_t sync_cycle) {
  ++cycle_;
  if (wall_ || stand_) {  // the truth: the COM, the hand's force on the wall (y, robot on the wall) or the
                          // ground's on the right sole (z), the base's height
    if (truth_.is_open() && cycle_ % 10 == 0) {
      double f = 0;
      if (wall_)
        for (const auto& c : plant_.contacts("hand")) f -= c.force.y();
      else
        for (const auto& c : plant_.contacts(kRightSoleGeom)) f += c.force.z();
      model::forward_kinematics(m_, d_, plant_.q());
      const Vector3 c = model::center_of_mass(m_, d_);
      truth_ << plant_.time() << ',' << c.x() << ',' << c.y() << ',' << c.z() << ',' << f << ',' << plant_.q()[2] << '\n';
      truth_.flush();
    }
    return;
  }
  // The truth on the forearm.
  f_.setZero(), p_.setZero();
  double fn = 0;
  std::vector<std::pair<Vector3, double>> local;
  model::forward_kinematics(m_, d_, plant_.q());
  const model::SE3 X = model::frame_placement(m_, d_, forearm_);
  if (has_object_)
    for (const auto& c : plant_.contacts("forearm_skin")) {
      f_ += c.force, p_ += c.normal_force * c.position, fn += c.normal_force;
      local.push_back({X.R.transpose() * (c.position - X.p), c.normal_force});
    }
  if (fn > 0) p_ /= fn;
  if (writer_) {
    simshm::Reading r;
    r.cycle = sync_cycle ? sync_cycle : cycle_;
    r.skin.fill(20000);
    if (!o_.skin_boards.empty()) {
      skin_.sample(local, plant_.time(), raw_);
      write_skin(r);
    }
    if (o_.ft_board >= 0) {
      r.strain = ft_.sample(plant_.ft("ft"));
      writer_->write(o_.ft_board, r);
    }
  }
  if (truth_.is_open() && cycle_ % 10 == 0) {
    const Vector3 pl = X.R.transpose() * (p_ - X.p);
    truth_ << plant_.time() << ',' << p_.x() << ',' << p_.y() << ',' << p_.z() << ',' << f_.x() << ',' << f_.y() << ',' << f_.z() << ','
           << (fn > 0 ? pl.x() : 0) << ',' << (fn > 0 ? pl.y() : 0) << ',' << (fn > 0 ? pl.z() : 0);
    const Vector3 fl = X.R.transpose() * f_, xh = model::frame_placement(m_, d_, hand_).p;
    truth_ << ',' << fl.x() << ',' << fl.y() << ',' << fl.z() << ',' << xh.x() << ',' << xh.y() << ',' << xh.z() << '\n';
    truth_.flush();
  }
}

}  // namespace skinwbc::sim
