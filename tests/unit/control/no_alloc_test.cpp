// The controllers allocate nothing per cycle: the heap (operator new and malloc, which Eigen's
// dynamic matrices use) is counted over 10 000 cycles of TSID, UF and WBCF on Table 5.3's task set.
#include <gtest/gtest.h>

#include "../count_allocations.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include "robots.hpp"
#include "skinwbc/control/contact_force_law.hpp"
#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests

// The counter itself: it must see Eigen's heap (malloc), not only operator new.
TEST(ControlNoAlloc, TheCounterSeesEigensHeapAndOperatorNew) {
  long a0 = g_allocs.load();
  Eigen::VectorXd v(1000);
  v.setOnes();
  EXPECT_GE(g_allocs.load() - a0, 1);
  a0 = g_allocs.load();
  auto* p = new std::array<double, 16>();
  EXPECT_EQ(g_allocs.load() - a0, 1);
  delete p;
  a0 = g_allocs.load();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8> bounded(5, 5);  // bounded: on the stack
  bounded.setZero();
  EXPECT_EQ(g_allocs.load() - a0, 0);
  EXPECT_DOUBLE_EQ(v.sum() + bounded.sum(), 1000);
}

TEST(ControlNoAlloc, SolversAllocateNothingPerCycle) {
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  model::Data d(m);
  ForceTask F("F", m, m.frame_id("r_hand"), ForceTask::Kind::rigid);
  F.f_d = Vector3(10, 0, 0);
  FrameTask T2("T2", m, m.frame_id("l_hand")), T1("T1", m, m.frame_id("neck_base"), {true, false, false, false, false, false});
  ComTask com("com", m, {true, true, false});
  ForceTask soft("soft", m, m.frame_id("l_hand"), ForceTask::Kind::soft, {false, false, true});
  PostureTask P(m);
  TaskSet tasks;
  tasks.add(F, 4);
  tasks.add(T2, 3);
  tasks.add(T1, 2);
  tasks.add(com, 1);
  tasks.add(soft, 0);
  tasks.set_posture(P);
  Tsid tsid;
  UnifiedFramework uf;
  Wbcf wbcf;
  model::VectorX q = table53_posture(m, stance_for(robot_path("humanoid23")).arms_forward), v = model::VectorX::Constant(m.nv, 0.1);
  TaskSolver* solvers[3] = {&tsid, &uf, &wbcf};
  for (auto* s : solvers) s->solve(m, d, RobotState{q, v}, tasks);  // warm up
  const long before = g_allocs.load();
  double sink = 0;
  for (int k = 0; k < 10000; ++k) {
    T2.set_reference(Vector3(0.1, 0.2, 0.3 + 1e-5 * k));
    sink += solvers[k % 3]->solve(m, d, RobotState{q, v}, tasks)[0];
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// §4.3.2's contact force law, in skinwbc-controller's loop: nothing per cycle, either law.
TEST(ControlNoAlloc, ContactForceLawAllocatesNothingPerCycle) {
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  model::Data d(m);
  for (const auto law : {ContactForceLawOptions::Law::feedforward, ContactForceLawOptions::Law::parallel}) {
    ContactForceLawOptions o;
    o.law = law;
    o.joints = {"r_shoulder_pitch", "r_shoulder_roll", "r_elbow"}, o.contact_frame = "r_forearm", o.end_effector = "r_hand";
    ContactForceLaw c(m, o);
    model::VectorX q = table53_posture(m, stance_for(robot_path("humanoid23")).arms_forward), v = model::VectorX::Constant(m.nv, 0.1);
    c.start(d, q);
    c.update(d, q, v, Vector3(-1, 0, 0), 1e-3);  // warm up
    const long before = g_allocs.load();
    double sink = 0;
    for (int k = 0; k < 2000; ++k) {
      c.set_skin_contact(Vector3(0.03, 0, -0.1 + 1e-5 * k));
      sink += c.update(d, q, v, Vector3(-2 - 1e-3 * k, 0.1, 0), 1e-3)[0];
    }
    EXPECT_EQ(g_allocs.load() - before, 0);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

// Chapter 6's FloatingTsid as the controller runs it (wall-push: both soles supporting, the hand
// force-controlled, the COM task, the posture): nothing per cycle, with and without the QP, once
// the first step has seen the support set.
TEST(ControlNoAlloc, FloatingTsidAllocatesNothingPerCycle) {
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"), uo);
  for (const bool qp : {false, true}) {
    FloatingTsid t(m);
    for (const char* s : {"l_sole", "r_sole"}) {
      Contact& c = t.add_contact(s, m.frame_id(s), {true, true, true, true, true, true}, Contact::Mode::support);
      c.corners = {{0.1, 0.05, 0}, {0.1, -0.05, 0}, {-0.1, 0.05, 0}, {-0.1, -0.05, 0}};
    }
    Contact& hand = t.add_contact("r_hand", m.frame_id("r_hand"), {false, true, false, false, false, false}, Contact::Mode::force);
    t.inequalities.enabled = qp;
    ComTask com("com", m, {true, true, false});
    t.add_task(com, 2);
    const model::VectorX q = standing_posture(m, stance_for(robot_path("humanoid23")));
    model::VectorX v = model::VectorX::Zero(m.nv);
    v.tail(m.nv - 6).setConstant(0.05);
    t.set_posture(q);
    t.compute(q, v, 1e-3);  // warm up: the support set's sufficiency, the QP's workspace
    const long before = g_allocs.load();
    double sink = 0;
    for (int k = 0; k < 2000; ++k) {
      hand.f_desired[0] = -1e-2 * k;
      com.p_r.y() = -1e-5 * k;
      sink += t.compute(q, v, 1e-3)[3];
    }
    EXPECT_EQ(g_allocs.load() - before, 0) << (qp ? "with the QP" : "equality law");
    EXPECT_TRUE(std::isfinite(sink));
  }
}
