// The controller's objects, built from the configuration: its tasks (make_task) in a TaskSet with
// the posture, and the task solver; or control.force_law's contact force law (§4.3.2); or, with
// robot.floating_base, FloatingTsid (ch. 6) on control.floating's contacts with the base from the
// anchor; control.script's targets. ControlLoop runs them.
#pragma once
#include <memory>
#include <vector>

#include "skinwbc/control/contact_force_law.hpp"
#include "skinwbc/control/floating_tsid.hpp"
#include "skinwbc/control/solvers.hpp"
#include "skinwbc/control/tasks.hpp"
#include "skinwbc/estimation/anchored_base.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/runtime/script.hpp"

namespace skinwbc::runtime {

struct Controller {
  const rt::ControllerConfig& cfg;
  const model::Model& m;
  model::Data d{m};
  std::vector<std::unique_ptr<control::Task>> owned;
  control::TaskSet tasks;
  control::PostureTask posture{m};
  std::unique_ptr<control::TaskSolver> solver;
  // control.force_law: in place of the task solver once the law's F/T sensor is tared (the task
  // solver holds the posture until then).
  std::unique_ptr<control::ContactForceLaw> law;
  int law_ft = -1, law_skin_frame = -1;
  // robot.floating_base: FloatingTsid (chapter 6) on control.floating's contacts, in place of the
  // task solver, the base from the anchor (leg odometry).
  std::unique_ptr<control::FloatingTsid> floating;
  std::unique_ptr<estimation::AnchoredBase> base;
  std::unique_ptr<Script> script;

  Controller(const rt::ControllerConfig& c, const model::Model& model);
  // References where the robot is now (on entering normal control).
  void latch(const model::VectorX& q);
};

}  // namespace skinwbc::runtime
