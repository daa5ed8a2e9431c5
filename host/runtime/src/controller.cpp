#include "skinwbc/runtime/controller.hpp"

#include <algorithm>

#include "skinwbc/runtime/task_factory.hpp"

namespace skinwbc::runtime {

Controller::Controller(const rt::ControllerConfig& c, const model::Model& model) : cfg(c), m(model) {
  for (const auto& t : c.tasks) {
    owned.push_back(make_task(t, m, c.path));
    tasks.add(*owned.back(), t.priority);
  }
  posture.kp = c.posture_kp, posture.kd = c.posture_kd;
  tasks.set_posture(posture);
  if (c.force_law.enabled) {
    const rt::ForceLawConfig& f = c.force_law;
    control::ContactForceLawOptions o;
    o.law = f.parallel ? control::ContactForceLawOptions::Law::parallel : control::ContactForceLawOptions::Law::feedforward;
    o.use_skin = f.use_skin, o.joints = f.joints, o.contact_frame = f.contact_frame, o.end_effector = f.end_effector;
    o.push_local = model::Vector3(f.push_axis[0], f.push_axis[1], f.push_axis[2]);
    o.force_N = f.force_N, o.k_d = f.k_d, o.amplitude_m = f.amplitude_m, o.period_s = f.period_s, o.hold_kp = f.hold_kp, o.hold_kd = f.hold_kd;
    o.k_f = f.k_f, o.k_i = f.k_i, o.fixed_direction = f.fixed_direction;
    try {
      law = std::make_unique<control::ContactForceLaw>(m, o);
    } catch (const std::exception& e) {
      throw rt::ConfigError(c.path + ": control.force_law: " + e.what());
    }
    for (std::size_t i = 0; i < c.ft_sensors.size(); ++i)
      if (c.ft_sensors[i].name == f.ft) law_ft = static_cast<int>(i);
    if (f.use_skin) law_skin_frame = m.frame_id(std::find_if(c.skin.begin(), c.skin.end(), [&](const auto& s) { return s.name == f.skin; })->frame);
  }
  if (c.floating_base) {
    if (!m.floating()) throw rt::ConfigError(c.path + ": robot.floating_base: the model has a fixed base");
    const rt::FloatingConfig& f = c.floating;
    floating = std::make_unique<control::FloatingTsid>(m);
    try {
      for (const auto& cc : f.contacts) {
        control::Contact& k = floating->add_contact(cc.name, m.frame_id(cc.frame), cc.axes,
                                                    cc.support ? control::Contact::Mode::support : control::Contact::Mode::force);
        for (const auto& p : cc.corners) k.corners.emplace_back(p[0], p[1], p[2]);
        k.mu = cc.mu;
      }
      for (std::size_t i = 0; i < owned.size(); ++i) floating->add_task(*owned[i], c.tasks[i].priority);
    } catch (const std::invalid_argument& e) {
      throw rt::ConfigError(c.path + ": control.floating: " + e.what());
    }
    floating->inequalities.enabled = f.inequalities;
    model::SE3 oMa;
    oMa.p = model::Vector3(f.anchor_position[0], f.anchor_position[1], f.anchor_position[2]);
    if (f.anchor_yaw != 0) oMa.R = Eigen::AngleAxisd(f.anchor_yaw, model::Vector3::UnitZ()).toRotationMatrix();
    base = std::make_unique<estimation::AnchoredBase>(m, m.frame_id(f.anchor), oMa);
  }
  if (!c.script.empty())
    script = std::make_unique<Script>(
        c, 1.0 / c.rt.rate_hz,
        [&](const std::string& n) {
          for (auto& o : owned)
            if (o->name() == n) return o.get();
          return static_cast<control::Task*>(nullptr);
        },
        [&](const std::string& n) { return &floating->contact(n); }, floating.get());
  if (c.solver == rt::SolverKind::tsid) solver = std::make_unique<control::Tsid>();
  else if (c.solver == rt::SolverKind::uf) solver = std::make_unique<control::UnifiedFramework>();
  else solver = std::make_unique<control::Wbcf>();
}

void Controller::latch(const model::VectorX& q) {
  model::forward_kinematics(m, d, q);
  for (auto& t : owned) t->hold_here(m, d);
  posture.q_r = q;
  if (floating) {
    floating->set_posture(q, cfg.posture_kp, cfg.posture_kd);
    for (auto& k : floating->contacts()) k.f_desired.setZero();
  }
  if (script) script->start();
}

}  // namespace skinwbc::runtime
