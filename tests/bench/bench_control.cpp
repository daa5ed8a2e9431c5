// Controller step on Table 5.3's tasks (F rigid 3-DoF, T2 3-DoF, T1 1-DoF, posture) on the 23-DoF
// humanoid: TSID, UF and WBCF in one run (the TSID/WBCF ratio is read off the same output).
#include <benchmark/benchmark.h>

#include "skinwbc/control/experiments.hpp"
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
}  // namespace

BENCHMARK_MAIN();
