// control.script in the loop: each target (a task's position, a contact's force) follows a
// minimum-jerk filter (§5.6.2) whose input steps at the script's times, from the start of normal
// control; a support is released or engaged (§6.4.5) at its steps' times. Built from the
// configuration; a cycle allocates nothing.
#pragma once
#include <algorithm>
#include <vector>

#include "skinwbc/control/floating_tsid.hpp"
#include "skinwbc/control/tasks.hpp"
#include "skinwbc/control/trajectory.hpp"
#include "skinwbc/rt/config.hpp"

namespace skinwbc::runtime {

class Script {
 public:
  using Vec = control::MinJerkFilter<6>::Vec;
  struct Target {
    control::Task* task = nullptr;
    control::Contact* contact = nullptr;
    control::AxisMask axes{};   // a task's linear axes
    std::array<int, 6> axis{};  // task: the linear axis of each value; contact: its own rows
    int dim = 0;
    control::MinJerkFilter<6> filter;
    Vec origin = Vec::Zero(), input = Vec::Zero();
  };
  struct Step {
    double at_s = 0;
    std::size_t target = 0;
    Vec value = Vec::Zero();  // a task's offset, a contact's force
    bool done = false;
    rt::ScriptStep::Switch switch_kind = rt::ScriptStep::Switch::none;
    double switch_s = 0;
    std::string contact;  // a switch's
  };

  // `find_task`/`find_contact` turn names into the controller's objects; `floating` switches the
  // supports (the script's switch steps need it).
  template <class FindTask, class FindContact>
  Script(const rt::ControllerConfig& c, double dt, FindTask find_task, FindContact find_contact, control::FloatingTsid* floating = nullptr)
      : dt_(dt), floating_(floating) {
    for (const auto& s : c.script) {
      if (s.switch_kind != rt::ScriptStep::Switch::none) {
        if (!floating_) throw rt::ConfigError(c.path + ": control.script: a contact's switch needs control.floating");
        Step st;
        st.at_s = s.at_s;
        st.switch_kind = s.switch_kind, st.switch_s = s.switch_s, st.contact = s.contact;
        steps_.push_back(st);
        switched_.push_back(s.contact);
        continue;
      }
      std::size_t k = 0;
      while (k < targets_.size() && !(names_[k] == s.task + "\n" + s.contact)) ++k;
      if (k == targets_.size()) {
        Target t{.filter = control::MinJerkFilter<6>(s.filter_s, dt)};
        if (!s.task.empty()) {
          t.task = find_task(s.task);
          for (int a = 0; a < 3; ++a) t.axes[static_cast<std::size_t>(a)] = c.task(s.task)->axes[static_cast<std::size_t>(a)];
        } else {
          t.contact = find_contact(s.contact);
        }
        targets_.push_back(t);
        names_.push_back(s.task + "\n" + s.contact);
      }
      Step st;
      st.at_s = s.at_s, st.target = k;
      for (std::size_t i = 0; i < s.values.size(); ++i) st.value[static_cast<int>(i)] = s.values[i];
      steps_.push_back(st);
    }
    std::stable_sort(steps_.begin(), steps_.end(), [](const Step& a, const Step& b) { return a.at_s < b.at_s; });
  }

  // At the start of normal control, after the tasks latched their references.
  void start() {
    t_ = 0;
    for (auto& s : steps_) s.done = false;
    for (const auto& n : switched_) floating_->make_support(n);  // the configured supports again
    for (auto& t : targets_) {
      t.origin.setZero(), t.dim = 0;
      if (t.contact) {
        t.dim = t.contact->dim();
        for (int i = 0; i < t.dim; ++i) t.axis[static_cast<std::size_t>(i)] = i;
      } else {
        const model::Vector6 p = t.task->reference(control::ReferenceField::position);
        for (int a = 0; a < 3; ++a)
          if (t.axes[static_cast<std::size_t>(a)]) t.axis[static_cast<std::size_t>(t.dim)] = a, t.origin[t.dim++] = p[a];
      }
      t.input = t.origin;
      t.filter.reset(t.origin);
    }
  }
  // Safe mode `stand`: every task target stops where it is (its reference's velocity and
  // acceleration zero); contact forces keep their value. update() resumes from there.
  void hold() {
    for (auto& t : targets_) {
      if (t.contact) continue;
      t.task->set_reference(control::ReferenceField::velocity, model::Vector6::Zero(), t.axes);
      t.task->set_reference(control::ReferenceField::acceleration, model::Vector6::Zero(), t.axes);
    }
  }
  // One cycle: the steps that are due, then every filter, into the references.
  void update() {
    for (auto& s : steps_)
      if (!s.done && s.at_s <= t_ + 1e-9) {
        s.done = true;
        if (s.switch_kind != rt::ScriptStep::Switch::none) {
          const bool support = floating_->contact(s.contact).mode == control::Contact::Mode::support;
          if (s.switch_kind == rt::ScriptStep::Switch::release && support) floating_->release(s.contact, s.switch_s);
          if (s.switch_kind == rt::ScriptStep::Switch::engage && !support) floating_->engage(s.contact, s.switch_s);
          continue;
        }
        Target& t = targets_[s.target];
        t.input = t.contact ? s.value : Vec(t.origin + s.value);
      }
    for (auto& t : targets_) {
      t.filter.step(t.input);
      if (t.contact) {
        t.contact->f_desired = t.filter.x().head(t.dim);
        continue;
      }
      model::Vector6 p = model::Vector6::Zero(), v = model::Vector6::Zero(), a = model::Vector6::Zero();
      for (int i = 0; i < t.dim; ++i) {
        const int ax = t.axis[static_cast<std::size_t>(i)];
        p[ax] = t.filter.x()[i], v[ax] = t.filter.v()[i], a[ax] = t.filter.a()[i];
      }
      t.task->set_reference(control::ReferenceField::position, p, t.axes);
      t.task->set_reference(control::ReferenceField::velocity, v, t.axes);
      t.task->set_reference(control::ReferenceField::acceleration, a, t.axes);
    }
    t_ += dt_;
  }

 private:
  double dt_, t_ = 0;
  control::FloatingTsid* floating_ = nullptr;
  std::vector<std::string> switched_;  // the contacts the script switches
  std::vector<Target> targets_;
  std::vector<std::string> names_;
  std::vector<Step> steps_;
};

}  // namespace skinwbc::runtime
