// The controller's cycle (check -> control -> torque frames) on fed joint states: normal control
// when every board speaks, safe mode with gravity compensation on the cycle a board falls silent,
// back when it returns; 10 000 cycles allocate nothing.
#include <gtest/gtest.h>

#include "../count_allocations.hpp"
#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/runtime/control_loop.hpp"
#include "feed.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"

using namespace skinwbc;
using namespace skinwbc::test;

TEST(ControlLoop, NormalSafeAndBackWithoutAllocating) {
  BenchLoop bench(SKINWBC_HIL_DIR "/controller-bench.yaml");
  auto& [cfg, m, loop, q] = bench;
  constexpr std::int64_t ms = 1'000'000;
  std::int64_t t = 0;
  feed(loop, q, 0, t);
  loop.step(t);
  EXPECT_EQ(loop.state(), rt::LoopState::normal);
  EXPECT_EQ(loop.frames().size(), 8u);
  const long before = g_allocs.load();
  for (std::uint32_t k = 1; k <= 10000; ++k) {
    t += ms;
    feed(loop, q, k, t);
    loop.step(t);
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_EQ(loop.state(), rt::LoopState::normal);
  // Holding still where the references were latched: the torques are gravity's (the tasks' errors are zero).
  model::Data d(m);
  const model::VectorX g = model::gravity_torques(m, d, q);
  EXPECT_LT((loop.tau() - g).cwiseAbs().maxCoeff(), 0.05);
  // Board 2 falls silent: safe from the first cycle past stale_board_ms, gravity plus damping.
  int cycles_to_safe = 0;
  while (loop.state() == rt::LoopState::normal && cycles_to_safe < 1000) {
    t += ms;
    feed(loop, q, 0, t, 2);
    loop.step(t);
    ++cycles_to_safe;
  }
  EXPECT_EQ(loop.state(), rt::LoopState::safe);
  EXPECT_EQ(cycles_to_safe, static_cast<int>(cfg.safety.stale_board_ms) + 1);
  EXPECT_EQ(loop.stale_mask(), 1u << 2);
  EXPECT_LT((loop.tau() - g).cwiseAbs().maxCoeff(), 0.05);
  // The torque frames carry it, per board, in 0.01 N m.
  const auto c = proto::decode<proto::TorqueCommand>(loop.frames()[0]);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->msg.torque[1] * 1e-2, loop.tau()[1], 0.006);
  EXPECT_EQ(c->dst, loop.hub().motor_address(0));
  // Back: normal on the next cycle.
  t += ms;
  feed(loop, q, 0, t);
  loop.step(t);
  EXPECT_EQ(loop.state(), rt::LoopState::normal);
}

// The F/T tare waits for the robot to still: a reading taken while the joints move (the motors
// taking the arm) is not the offset. Moving at 0.05 rad/s with one reading, then still with
// another: the tare is the still one's. A robot that never stills is tared after the longest wait.
TEST(ControlLoop, TheFtTareWaitsForTheRobotToStill) {
  const rt::ControllerConfig cfg = rt::load_config(SKINWBC_HIL_DIR "/controller-full.yaml");
  const model::Model m = model::model_from_urdf_file(cfg.urdf);
  const model::VectorX q = sim::table53_posture(m, sim::stance_for(cfg.urdf).arms_forward);
  constexpr std::int64_t ms = 1'000'000;
  const model::Vector6 moving = (model::Vector6() << 3.0, -1.0, 9.5, 0.2, 0.0, -0.1).finished();
  const model::Vector6 still = (model::Vector6() << 1.5, -2.0, 8.0, 0.1, 0.05, -0.2).finished();
  using E = runtime::Estimator;
  for (const bool stills : {true, false}) {
    runtime::ControlLoop loop(cfg, m);
    std::int64_t t = 0;
    std::uint32_t k = 0;
    auto cycle = [&](const model::Vector6& ft, double v) {
      t += ms, ++k;
      feed(loop, q, k, t, -1, v);
      feed_ft(loop, ft, static_cast<std::uint8_t>(k), t);
      for (int tri = 0; tri < 16; ++tri) feed_triangle(loop, 2, tri, 0, static_cast<std::uint8_t>(k & 63), t);
      loop.step(t);
    };
    if (stills) {
      for (int i = 0; i < 150; ++i) cycle(moving, 0.05);
      EXPECT_FALSE(loop.estimator().tared(0));
      for (int i = 0; i < E::kSettleCycles + E::kTareCycles - 1; ++i) cycle(still, 0);
      EXPECT_FALSE(loop.estimator().tared(0));
      cycle(still, 0);
      ASSERT_TRUE(loop.estimator().tared(0));
      cycle(still, 0);
      EXPECT_LT(loop.estimator().external_wrench(0).norm(), 0.01);  // the moving reading's offset would leave 2.2 N
    } else {
      for (int i = 0; i < E::kSettleMaxCycles + E::kTareCycles + 1; ++i) cycle(moving, 0.05);
      EXPECT_TRUE(loop.estimator().tared(0));
    }
  }
}

// The estimate stage on the whole bench robot: a press on module 0 of the forearm skin becomes one
// contact at the module's taxels' centroid, and the F/T change (after the tare) becomes its wrench:
// a wrench w_ext = [f; p x f] at the sensor must come back as the force f at p with no moment
// (one contact: a full wrench, §3.2.1). References change the tasks; no cycle allocates.
TEST(ControlLoop, ContactWrenchFromSkinAndFtAndReferencesWithoutAllocating) {
  BenchLoop bench(SKINWBC_HIL_DIR "/controller-full.yaml");
  auto& [cfg, m, loop, q] = bench;
  constexpr std::int64_t ms = 1'000'000;
  const model::Vector6 raw0 = (model::Vector6() << 1.5, -2.0, 8.0, 0.1, 0.05, -0.2).finished();  // any resting reading
  std::int64_t t = 0;
  std::uint32_t k = 0;
  auto cycle = [&](const model::Vector6& ft, std::uint8_t skin_value) {
    t += ms, ++k;
    feed(loop, q, k, t);
    feed_ft(loop, ft, static_cast<std::uint8_t>(k), t);
    for (int tri = 0; tri < 16; ++tri) feed_triangle(loop, 2, tri, tri == 0 ? skin_value : 0, static_cast<std::uint8_t>(k & 63), t);
    loop.step(t);
  };
  for (int i = 0; i < runtime::Estimator::kSettleCycles + runtime::Estimator::kTareCycles + 5; ++i) cycle(raw0, 0);
  ASSERT_TRUE(loop.estimator().tared(0));
  EXPECT_EQ(loop.estimator().contacts().size(), 0u);
  EXPECT_LT(loop.estimator().external_wrench(0).norm(), 0.01);

  // The oracle: module 0's taxel centroid and mean normal, in the sensor frame, by kinematics.
  const auto taxels = estimation::read_taxel_file(SKINWBC_ROBOTS_DIR "/humanoid23_r_forearm.taxels");
  model::Vector3 c = model::Vector3::Zero(), nrm = model::Vector3::Zero();
  for (int i = 0; i < 12; ++i) c += taxels[static_cast<std::size_t>(i)].p / 12.0, nrm += taxels[static_cast<std::size_t>(i)].n;
  nrm.normalize();
  model::Data d(m);
  model::forward_kinematics(m, d, q);
  const model::SE3 Xs = model::frame_placement(m, d, m.frame_id("r_upper_arm_ft"));
  const model::SE3 Xsc = Xs.inverse() * model::frame_placement(m, d, m.frame_id("r_forearm"));
  const model::Vector3 p = Xsc.act(c);
  const model::Vector3 f = -6.0 * (Xsc.R * nrm) + model::Vector3(0.5, -0.3, 0.2);  // pushing in, a little sideways
  model::Vector6 w_ext;
  w_ext << f, p.cross(f);
  for (int i = 0; i < 3; ++i) cycle(raw0 - w_ext, 120);

  const auto contacts = loop.estimator().contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].skin.ntaxels, 12);
  EXPECT_LT((contacts[0].skin.cop - c).norm(), 1e-9);
  ASSERT_TRUE(contacts[0].has_wrench);
  EXPECT_EQ(contacts[0].type, estimation::ContactType::wrench);
  EXPECT_LT((contacts[0].wrench.head<3>() - Xs.R * f).norm(), 0.02);  // Q15 of 100 N: 3 mN a step
  EXPECT_LT(contacts[0].wrench.tail<3>().norm(), 0.01);

  // A reference moves the right hand's target on its three axes.
  rt::ReferenceBatch b;
  const double target[3] = {0.30, -0.20, 0.90};
  rt::ReferenceMessage msg;
  msg.task = "r_hand";
  msg.position = target;
  ASSERT_FALSE(rt::references_from_message(cfg, msg, b));
  ASSERT_EQ(b.count, 1);
  auto snap = std::make_unique<runtime::Snapshot>();
  const long before = g_allocs.load();
  EXPECT_TRUE(loop.apply(b.items[0]));
  for (int i = 0; i < 10000; ++i) {
    cycle(raw0 - w_ext, 120);
    loop.fill(*snap);
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  const auto& hand = dynamic_cast<const control::FrameTask&>(*loop.controller().owned[0]);
  EXPECT_EQ(hand.p_r, model::Vector3(0.30, -0.20, 0.90));
  EXPECT_EQ(snap->contact_count, 1);
  EXPECT_NEAR(snap->contacts[0].wrench[2], (Xs.R * f)[2], 0.02);
  EXPECT_EQ(snap->skin_count, 1);
  EXPECT_EQ(snap->skin[0].taxels[5], 120);
  EXPECT_EQ(snap->skin[0].taxels[12], 0);
  EXPECT_EQ(snap->joints, m.nv);
  EXPECT_GT(snap->tasks[0].error, 0.1);  // the hand is far from its new target (the robot is not simulated here)
  // Disabled: its error is no longer reported and the solver drops it.
  rt::ReferenceMessage off;
  off.task = "r_hand";
  off.action = 2;
  ASSERT_FALSE(rt::references_from_message(cfg, off, b));
  EXPECT_TRUE(loop.apply(b.items[0]));
  cycle(raw0 - w_ext, 120);
  loop.fill(*snap);
  EXPECT_FALSE(snap->tasks[0].enabled);
}

// robot.floating_base (host/sim/scenarios/controllers/controller-wall-push.yaml): the base from the joints puts the
// anchor sole where the configuration says; control.script drives the hand's force and the COM exactly as
// direct mode's WallPushReference does, cycle by cycle; FloatingTsid runs; nothing allocates.
TEST(ControlLoop, FloatingBaseWallPushScriptWithoutAllocating) {
  const rt::ControllerConfig cfg = rt::load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-wall-push.yaml");
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(cfg.urdf, uo);
  runtime::ControlLoop loop(cfg, m);
  const model::VectorX qf = sim::standing_posture(m, sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf"), 0, true);
  const model::VectorX qj = qf.tail(m.nv - 6);
  constexpr std::int64_t ms = 1'000'000;
  std::int64_t t = 0;
  feed(loop, qj, 0, t);
  loop.step(t);
  ASSERT_EQ(loop.state(), rt::LoopState::normal);
  ASSERT_TRUE(loop.script_started());
  model::Data d(m);
  model::forward_kinematics(m, d, loop.q_model());
  const auto& a = cfg.floating.anchor_position;
  EXPECT_LT((model::frame_placement(m, d, m.frame_id("l_sole")).p - model::Vector3(a[0], a[1], a[2])).norm(), 1e-9);
  EXPECT_LT((loop.q_model().head<3>() - qf.head<3>()).norm(), 1e-3);  // where standing_posture put it (joints quantised)
  EXPECT_LT((model::frame_placement(m, d, m.frame_id("l_sole")).R - model::Matrix3::Identity()).norm(), 1e-9);
  const model::Vector3 com0 = model::center_of_mass(m, d);
  sim::WallPushReference ref;
  ref.step(0);
  auto& hand = loop.controller().floating->contact("r_hand");
  auto* com = dynamic_cast<const control::ComTask*>(loop.controller().owned[0].get());
  ASSERT_TRUE(com);
  EXPECT_NEAR(hand.f_desired[0], ref.force(), 1e-12);
  const long before = g_allocs.load();
  double worst_f = 0, worst_c = 0;
  for (std::uint32_t k = 1; k <= 6000; ++k) {
    t += ms;
    feed(loop, qj, k, t);
    loop.step(t);
    ref.step(k * 1e-3);
    worst_f = std::max(worst_f, std::abs(hand.f_desired[0] - ref.force()));
    worst_c = std::max(worst_c, (com->p_r.head<2>() - com0.head<2>() - ref.com_offset()).norm());
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_EQ(loop.state(), rt::LoopState::normal);
  EXPECT_LT(worst_f, 1e-6);  // the script is the reference
  EXPECT_LT(worst_c, 1e-9);
  EXPECT_NEAR(hand.f_desired[0], -20, 1e-3);
  EXPECT_NEAR(com->p_r.y() - com0.y(), -0.03, 1e-3);  // 6 s: 3 cm towards the wall
  EXPECT_TRUE(loop.tau().allFinite());
  EXPECT_GT(loop.tau().cwiseAbs().maxCoeff(), 1.0);  // the legs carry the robot
  // A motor board falls silent: safe mode `stand` (the config's) keeps FloatingTsid on with its
  // references stopped where they were (the script paused): the torques then stay constant (the
  // joints do not move), unlike gravity_damping's; and nothing allocates.
  ASSERT_EQ(cfg.safety.safe_mode, rt::SafeMode::stand);
  const double f_held = hand.f_desired[0];
  model::VectorX tau_safe = loop.tau();
  const long before_safe = g_allocs.load();
  double v_before = 0;
  for (std::uint32_t k = 6001; k <= 8000; ++k) {
    t += ms;
    feed(loop, qj, k, t, 7);
    loop.step(t);
    if (k == 7000) v_before = com->v_r.norm();  // the COM on its way back (6 s to 7.5 s)
    if (k == 7002) tau_safe = loop.tau();       // safe from 7001 (stale_board_ms 1000)
  }
  EXPECT_GT(v_before, 1e-3);
  EXPECT_EQ(com->v_r.norm(), 0.0);  // stopped where it was
  EXPECT_EQ(com->a_r.norm(), 0.0);
  EXPECT_EQ(g_allocs.load() - before_safe, 0);
  EXPECT_EQ(loop.state(), rt::LoopState::safe);
  EXPECT_NEAR(hand.f_desired[0], f_held, 1e-6);
  EXPECT_LT((loop.tau() - tau_safe).cwiseAbs().maxCoeff(), 1e-6);
  model::Data dg(m);
  EXPECT_GT((loop.tau() - model::gravity_torques(m, dg, loop.q_model()).tail(m.nv - 6)).cwiseAbs().maxCoeff(), 1.0);
}
