// Frames for the controller's cycle without a bus: what the motor, skin and F/T boards would send
// (tests/unit/runtime/controller_loop_test.cpp, tests/bench/bench_runtime.cpp).
#pragma once
#include <cmath>
#include <string>

#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/runtime/control_loop.hpp"

namespace skinwbc::test {

// A controller config's loop on its robot, in Table 5.3's posture (`auto& [cfg, m, loop, q] = bench;`).
struct BenchLoop {
  explicit BenchLoop(const std::string& config)
      : cfg(rt::load_config(config)),
        m(model::model_from_urdf_file(cfg.urdf)),
        loop(cfg, m),
        q(sim::table53_posture(m, sim::stance_for(cfg.urdf).arms_forward)) {}
  const rt::ControllerConfig cfg;
  const model::Model m;
  runtime::ControlLoop loop;
  const model::VectorX q;
};
// Joint-state frames of every motor board for cycle k, at q (every joint's velocity v_all, rad/s).
inline void feed(runtime::ControlLoop& loop, const model::VectorX& q, std::uint32_t k, std::int64_t t, int skip_board = -1, double v_all = 0) {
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
      v.value[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::lround(v_all / 1e-3));
      p.valid_mask = v.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
    }
    hub.on_frame(0, *proto::encode(p, hub.motor_address(b)), t);
    hub.on_frame(0, *proto::encode(v, hub.motor_address(b)), t);
  }
}
// One skin triangle of board `addr`, every taxel at `value`.
inline void feed_triangle(runtime::ControlLoop& loop, std::uint8_t addr, int triangle, std::uint8_t value, std::uint8_t seq, std::int64_t t) {
  proto::SkinTaxelsLo lo;
  proto::SkinTaxelsHi hi;
  lo.triangle = hi.triangle = static_cast<std::uint8_t>(triangle);
  lo.seq = hi.seq = seq;
  lo.taxel.fill(value);
  hi.taxel.fill(value);
  loop.hub().on_frame(0, *proto::encode(lo, addr), t);
  loop.hub().on_frame(0, *proto::encode(hi, addr), t);
}
// An F/T sample of board `addr` (5: the bench's) in Q15 of the 100 N / 100 N m full scale.
inline void feed_ft(runtime::ControlLoop& loop, const model::Vector6& w, std::uint8_t seq, std::int64_t t, std::uint8_t addr = 5) {
  proto::FtForce f;
  proto::FtTorque m;
  for (int i = 0; i < 3; ++i) {
    f.value[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(std::lround(w[i] / 100.0 * 32768.0));
    m.value[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(std::lround(w[3 + i] / 100.0 * 32768.0));
  }
  f.seq = m.seq = seq;
  loop.hub().on_frame(0, *proto::encode(f, addr), t);
  loop.hub().on_frame(0, *proto::encode(m, addr), t);
}

}  // namespace skinwbc::test
