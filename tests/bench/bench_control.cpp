// Controller step on Table 5.3's tasks (F rigid 3-DoF, T2 3-DoF, T1 1-DoF, posture) on the 23-DoF
// humanoid: TSID, UF and WBCF in one run (the TSID/WBCF ratio is read off the same output).
#include <benchmark/benchmark.h>

#include <random>

#include "skinwbc/sim/experiments.hpp"
#include "skinwbc/control/floating.hpp"
#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/control/floating_tsid.hpp"
#include "skinwbc/control/qp.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;
using namespace skinwbc::sim;  // our simulator and the thesis's tests

namespace {
template <class Solver>
void step(benchmark::State& st) {
  static const model::Model m = model::model_from_urdf_file(std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf");
  static const ArmsForward arms = stance_for(std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf").arms_forward;
  model::Data d(m);
  ForceTask F("F", m, m.frame_id(arms.wall), ForceTask::Kind::rigid);
  F.f_d = Vector3(10, 0, 0);
  FrameTask T2("T2", m, m.frame_id(arms.circle)), T1("T1", m, m.frame_id(arms.head), {true, false, false, false, false, false});
  PostureTask P(m);
  TaskSet tasks;
  tasks.add(F, 3);
  tasks.add(T2, 2);
  tasks.add(T1, 1);
  tasks.set_posture(P);
  const model::VectorX q = table53_posture(m, arms), v = model::VectorX::Constant(m.nv, 0.05);
  P.q_r = q;
  T2.set_reference(Vector3(0.2, 0.2, 0.3));
  Solver solver;
  for (auto _ : st) benchmark::DoNotOptimize(solver.solve(m, d, RobotState{q, v}, tasks)[0]);
}
void BM_Table53StepTsid(benchmark::State& st) { step<Tsid>(st); }
void BM_Table53StepUf(benchmark::State& st) { step<UnifiedFramework>(st); }
void BM_Table53StepWbcf(benchmark::State& st) { step<Wbcf>(st); }
BENCHMARK(BM_Table53StepTsid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Table53StepUf)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Table53StepWbcf)->Unit(benchmark::kMicrosecond);

// The QP alone at whole-body size: 41 variables (23 joints, 6 base, 12 force components), 6
// equalities, 80 inequalities (friction pyramids, unilateral normals, torque limits); a random
// strictly convex instance with many active constraints.
void BM_Qp41Vars6Eq80Ineq(benchmark::State& st) {
  using Qp = QpSolver<64, 128>;
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, 1);
  const int n = 41, me = 6, mi = 80;
  Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return N(rng); });
  Qp::Mat G = B * B.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
  Qp::Vec g = Eigen::VectorXd::NullaryExpr(n, [&] { return 3 * N(rng); }), x0 = Eigen::VectorXd::NullaryExpr(n, [&] { return N(rng); }), x;
  Qp::ConMat Ae = Eigen::MatrixXd::NullaryExpr(me, n, [&] { return N(rng); }), Ai = Eigen::MatrixXd::NullaryExpr(mi, n, [&] { return N(rng); });
  Qp::ConVec be = Ae * x0, bi = Ai * x0;
  for (int i = 0; i < mi; ++i) bi[i] -= std::abs(N(rng));
  Qp qp;
  for (auto _ : st) benchmark::DoNotOptimize(qp.solve(G, g, Ae, be, Ai, bi, x));
  st.counters["active"] = qp.active_count();
  st.counters["iterations"] = qp.iterations();
}
BENCHMARK(BM_Qp41Vars6Eq80Ineq)->Unit(benchmark::kMicrosecond);
}  // namespace

// Test 3's control step on the floating humanoid (§6.4.4): both feet supporting, the right hand
// force-controlled on a wall, the COM task, the posture: Jacobians, the hierarchy (6.26) on J_cf,
// and (6.29). The first, dense version (dynamic sizes, SVD pseudoinverses), no inequalities.
static void BM_WallPushStepPartialForceControl(benchmark::State& state) {
  model::UrdfOptions o;
  o.floating_base = true;
  static const model::Model m = model::model_from_urdf_file(std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf", o);
  model::Data d(m);
  const model::VectorX q = m.neutral();
  const model::VectorX v = model::VectorX::Zero(m.nv);
  const int lf = m.frame_id("l_foot"), rf = m.frame_id("r_foot"), hand = m.frame_id("r_hand");
  const Eigen::VectorXd f_star = (Eigen::VectorXd(3) << 20, 0, 0).finished();
  for (auto _ : state) {
    model::forward_kinematics(m, d, q);
    control::Constraints feet, wall;
    feet.Jc.resize(12, m.nv);
    feet.Jc.topRows<6>() = model::frame_jacobian(m, d, lf, model::ReferenceFrame::local);
    feet.Jc.bottomRows<6>() = model::frame_jacobian(m, d, rf, model::ReferenceFrame::local);
    feet.drift = Eigen::VectorXd::Zero(12);
    wall.Jc = model::frame_jacobian(m, d, hand, model::ReferenceFrame::local_world_aligned).topRows<3>();
    wall.drift = Eigen::VectorXd::Zero(3);
    control::FloatingTask com{model::com_jacobian(m, d), Eigen::VectorXd::Zero(3), Eigen::VectorXd::Constant(3, 0.1)};
    const Eigen::VectorXd qdd = control::constrained_task_accelerations(control::stack(feet, wall), {com}, Eigen::VectorXd::Zero(m.nv));
    benchmark::DoNotOptimize(control::partial_force_control(m, d, q, v, feet, wall.Jc, f_star, qdd));
  }
}
BENCHMARK(BM_WallPushStepPartialForceControl)->Unit(benchmark::kMicrosecond);

// FloatingTsid standing as the robot's stance file says (ROBOT.stance.yaml: posture, soles 6D with
// their corners, mu 0.8), moving (v = 0.05 rad/s on every joint), with the COM xy task; arg 1 adds
// the QP (friction pyramids at the corners, unilateral normals, torque limits).
struct Standing {
  model::Model m;
  sim::Stance stance;
  model::VectorX q, v;
  control::FloatingTsid t;
  control::ComTask com;
  Standing(const std::string& urdf, bool qp, bool wall_push = false)
      : m(model::model_from_urdf_file(urdf,
                                      [] {
                                        model::UrdfOptions o;
                                        o.floating_base = true;
                                        return o;
                                      }())),
        stance(sim::stance_for(urdf)),
        q(sim::standing_posture(m, stance, 0, wall_push)),
        v(model::VectorX::Zero(m.nv)),
        t(m),
        com("com", m, {true, true, false}) {
    v.tail(m.nv - 6).setConstant(0.05);
    for (const std::string& s : stance.soles) {
      auto& c = t.add_contact(s, m.frame_id(s), {true, true, true, true, true, true}, control::Contact::Mode::support);
      c.corners = stance.corners;
      c.mu = 0.8;
    }
    t.add_task(com, 1);
    t.set_posture(q);
    t.inequalities.enabled = qp;
  }
  void run(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(t.compute(q, v, 1e-3).data());
    if (t.inequalities.enabled && t.qp_status() != control::FloatingTsid::QpStatus::optimal) state.SkipWithError("the QP failed");
  }
};

// Test 3's tasks, as skinwbc-floating-tests wall-push runs them: the humanoid's soles, its hand
// force-controlled on y (20 N), the COM xy, the posture of all 29 DoFs.
static void BM_FloatingTsidWallPush(benchmark::State& state) {
  Standing s(std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf", state.range(0) != 0, true);
  auto& hand = s.t.add_contact(s.stance.hand, s.m.frame_id(s.stance.hand), {false, true, false, false, false, false}, control::Contact::Mode::force);
  hand.f_desired[0] = -20;
  s.run(state);
}
BENCHMARK(BM_FloatingTsidWallPush)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// [icub]'s target: FloatingTsid on the full iCub v2.7 (nv = 38) standing, the COM xy and the
// posture; <= 15 us a step without the QP (arg 0), <= 30 us with it (arg 1).
static void BM_FloatingTsidIcubStand(benchmark::State& state) {
  Standing s(std::string(SKINWBC_ROBOTS_DIR) + "/icub/iCubGazeboV2_7.urdf", state.range(0) != 0);
  s.run(state);
}
BENCHMARK(BM_FloatingTsidIcubStand)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
