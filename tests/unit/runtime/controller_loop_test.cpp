// The controller's cycle (check -> control -> torque frames) on fed joint states: normal control
// when every board speaks, safe mode with gravity compensation on the cycle a board falls silent,
// back when it returns; 10 000 cycles allocate nothing.
#include <gtest/gtest.h>

#include "../count_allocations.hpp"
#include "controller_loop.hpp"

using namespace skinwbc;

namespace {
// Joint-state frames of every motor board for cycle k, at q (v = 0).
void feed(app::ControlLoop& loop, const model::VectorX& q, std::uint32_t k, std::int64_t t, int skip_board = -1) {
  auto& hub = loop.hub();
  for (int b = 0; b < static_cast<int>(hub.motors().size()); ++b) {
    if (b == skip_board) continue;
    proto::JointPosition p;
    proto::JointVelocity v;
    p.cycle = v.cycle = static_cast<std::uint8_t>(k);
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * b + j;
      if (i >= q.size()) continue;
      p.value[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::lround(q[i] / 1e-4));
      p.valid_mask = v.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
    }
    hub.on_frame(0, *proto::encode(p, hub.motor_address(b)), t);
    hub.on_frame(0, *proto::encode(v, hub.motor_address(b)), t);
  }
}
}  // namespace

TEST(ControlLoop, NormalSafeAndBackWithoutAllocating) {
  const rt::ControllerConfig cfg = rt::load_config(SKINWBC_HIL_DIR "/controller-bench.yaml");
  const model::Model m = model::model_from_urdf_file(cfg.urdf);
  app::ControlLoop loop(cfg, m);
  const model::VectorX q = control::table53_posture(m);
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
