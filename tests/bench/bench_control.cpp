// Controller step on Table 5.3's tasks (F rigid 3-DoF, T2 3-DoF, T1 1-DoF, posture) on the 23-DoF
// humanoid: TSID, UF and WBCF in one run (the TSID/WBCF ratio is read off the same output).
#include <benchmark/benchmark.h>

#include <random>

#include "skinwbc/control/experiments.hpp"
#include "skinwbc/control/qp.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::control;

namespace {
template <class Solver>
void step(benchmark::State& st) {
  static const model::Model m = model::model_from_urdf_file(std::string(SKINWBC_ROBOTS_DIR) + "/humanoid23.urdf");
  model::Data d(m);
  ForceTask F("F", m, m.frame_id("r_hand"), ForceTask::Kind::rigid);
  F.f_d = Vector3(10, 0, 0);
  FrameTask T2("T2", m, m.frame_id("l_hand")), T1("T1", m, m.frame_id("neck_base"), {true, false, false, false, false, false});
  PostureTask P(m);
  TaskSet tasks;
  tasks.add(F, 3);
  tasks.add(T2, 2);
  tasks.add(T1, 1);
  tasks.set_posture(P);
  const model::VectorX q = table53_posture(m), v = model::VectorX::Constant(m.nv, 0.05);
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

BENCHMARK_MAIN();
