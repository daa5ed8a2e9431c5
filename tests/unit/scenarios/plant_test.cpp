// The bench's plant (sim::Plant, the motor sim's robot): until the controller drives it, the robot
// is held where it started, so a controller that starts late sees the very run of one that did not.
// Oracle: the same plant driven from the start, step for step; and the robot left unheld, which
// sags under gravity (what a held robot must not do).
#include <gtest/gtest.h>

#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/plant.hpp"
#include "skinwbc/sim/stance.hpp"

using namespace skinwbc;

namespace {

constexpr const char* kUrdf = SKINWBC_ROBOTS_DIR "/humanoid23.urdf";

// A joint-space PD about q0 on gravity compensation: a controller that depends on the state.
model::VectorX law(const model::Model& m, model::Data& d, const sim::Plant& p, const model::VectorX& q0, int nv0) {
  const int n = m.nv - nv0;  // the joints: q's and v's last n
  return model::gravity_torques(m, d, p.q()).tail(n) + 30 * (q0.tail(n) - p.q().tail(n)) - 1.0 * p.v().tail(n);
}

double max_joint_change(const model::VectorX& a, const model::VectorX& b, int nq0) { return (a - b).tail(a.size() - nq0).cwiseAbs().maxCoeff(); }

// Held for `late` periods, then `n` periods of the law: the trajectory (q after each driven period).
std::vector<model::VectorX> run(const model::Model& m, const model::VectorX& q0, const sim::SimRobotOptions* mj, int late, int n, int nv0,
                                double* held_time = nullptr) {
  auto p = sim::make_plant(m, q0, mj);
  model::Data d(m);
  for (int k = 0; k < late; ++k) {
    p->hold(static_cast<std::uint32_t>(k + 1));
    EXPECT_EQ(p->q(), q0) << "moved while held, period " << k;
    EXPECT_EQ(p->v().cwiseAbs().maxCoeff(), 0.0);
  }
  if (held_time) *held_time = p->time();
  std::vector<model::VectorX> qs;
  for (int k = 0; k < n; ++k) {
    p->advance(law(m, d, *p, q0, nv0), static_cast<std::uint32_t>(late + k + 1));
    qs.push_back(p->q());
  }
  return qs;
}

void expect_same_runs(const std::vector<model::VectorX>& a, const std::vector<model::VectorX>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "period " << k;  // the same arithmetic: bit for bit
}

}  // namespace

TEST(Plant, OursHeldUntilDrivenThenTheRunOfOneDrivenFromTheStart) {
  const model::Model m = model::model_from_urdf_file(kUrdf);
  const model::VectorX q0 = m.neutral();
  double t = 0;
  const auto late = run(m, q0, nullptr, 80, 200, 0, &t);
  EXPECT_NEAR(t, 0.080, 1e-12);  // time passed
  expect_same_runs(late, run(m, q0, nullptr, 0, 200, 0));
}

TEST(Plant, MujocosStandingRobotHeldUntilDrivenThenTheRunOfOneDrivenFromTheStart) {
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(kUrdf, uo);
  sim::SimRobotOptions o;
  o.twin = SKINWBC_ROBOTS_DIR "/humanoid23_floating.xml";
  o.stance = sim::stance_for(kUrdf);
  o.scene = "wall-push";
  const model::VectorX q0 = sim::standing_posture(m, o.stance, 0, true);
  double t = 0;
  const auto late = run(m, q0, &o, 80, 200, 6, &t);
  EXPECT_NEAR(t, 0.080, 1e-9);
  expect_same_runs(late, run(m, q0, &o, 0, 200, 6));

  // Not held, the same 80 ms with no torques (the motor sim before: its start-up's length changed
  // the run): the knees fold.
  auto p = sim::make_plant(m, q0, &o);
  for (int k = 0; k < 80; ++k) p->advance(model::VectorX::Zero(m.nv - 6), static_cast<std::uint32_t>(k + 1));
  EXPECT_GT(max_joint_change(p->q(), q0, 7), 5 * M_PI / 180);
}
