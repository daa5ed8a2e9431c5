#include "skinwbc/sim/experiments.hpp"

#include <chrono>
#include <cmath>

#include "skinwbc/control/trajectory.hpp"
#include "skinwbc/sim/scenario_file.hpp"

namespace skinwbc::sim {
using namespace control;  // the controllers under test

model::VectorX table53_posture(const model::Model& m, const ArmsForward& a) {
  if (a.wall.empty()) throw ScenarioError(m.name + ": its stance has no arms_forward (Table 5.3's frames and posture)");
  return posture_on_neutral(m, a.posture, "arms_forward.posture");
}

Table53Result run_table_5_3(const model::Model& m, TaskSolver& solver, const Table53Options& o) {
  model::Data d(m);
  Simulator sim(m, o.sim_dt);
  const model::VectorX q0 = table53_posture(m, o.arms);
  sim.reset(q0, model::VectorX::Zero(m.nv));
  const int wall = m.frame_id(o.arms.wall), circle = m.frame_id(o.arms.circle), head = m.frame_id(o.arms.head);
  sim.add_contact_here(wall);  // the wall: the hand touches it at the start
  model::forward_kinematics(m, d, q0);
  const Vector3 l0 = model::frame_placement(m, d, circle).p, n0 = model::frame_placement(m, d, head).p;

  ForceTask F("F", m, wall, ForceTask::Kind::rigid);
  FrameTask T2("T2", m, circle), T1("T1", m, head, {true, false, false, false, false, false});
  PostureTask P(m);
  P.q_r = q0;
  TaskSet tasks;
  tasks.add(F, 3);
  tasks.add(T2, 2);
  tasks.add(T1, 1);
  tasks.set_posture(P);

  MinJerkFilter<3> fref(1.0, o.control_dt), t2ref(1.0, o.control_dt);
  MinJerkFilter<1> t1ref(1.0, o.control_dt);
  fref.reset(Vector3::Zero());
  const double R = 0.05, w = 0.5, A = 0.03, f1 = 0.25;
  t2ref.reset(l0);
  t1ref.reset(Eigen::Matrix<double, 1, 1>(n0.x()));
  Table53Result res;
  double eF = 0, e2 = 0, e1 = 0, eP = 0;
  int n = 0;
  model::VectorX tau(m.nv);
  for (double t = 0; t < o.duration - 1e-9; t += o.control_dt) {
    // Desired trajectories, then the references.
    fref.step(Vector3(10, 0, 0));
    t2ref.step(l0 + Vector3(0, R * (std::cos(w * t) - 1), R * std::sin(w * t)));
    t1ref.step(Eigen::Matrix<double, 1, 1>(n0.x() + A * std::sin(2 * M_PI * f1 * t)));
    F.f_d = fref.x();
    F.f_measured = sim.contacts[0].force;
    T2.set_reference(t2ref.x(), t2ref.v(), t2ref.a());
    T1.set_reference(Vector3(t1ref.x()[0], 0, 0), Vector3(t1ref.v()[0], 0, 0), Vector3(t1ref.a()[0], 0, 0));
    const RobotState s{sim.q(), sim.v()};
    const auto t0 = std::chrono::steady_clock::now();
    const DofVector& u = solver.solve(m, d, s, tasks);
    const auto t1 = std::chrono::steady_clock::now();
    res.time_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    tau = u;
    if (!tau.allFinite()) {
      res.finite = false;
      break;
    }
    // Errors of this cycle (the state the controller saw).
    eF += (F.f_measured - F.f_d).norm();
    e2 += T2.error.norm();
    e1 += std::abs(T1.error[0]);
    eP += (sim.q() - q0).norm();
    ++n;
    sim.advance(tau, o.control_dt);
  }
  res.err_F_N = eF / n;
  res.err_T2_mm = 1e3 * e2 / n;
  res.err_T1_mm = 1e3 * e1 / n;
  res.err_P_deg = eP / n * 180 / M_PI;
  return res;
}

SoftForceResult run_soft_force(const model::Model& m, const ArmsForward& a, double k_s_estimate, double duration) {
  model::Data d(m);
  Simulator sim(m, 1e-4);
  const model::VectorX q0 = table53_posture(m, a);
  sim.reset(q0, model::VectorX::Zero(m.nv));
  const int hand = m.frame_id(a.wall);
  auto& wall = sim.add_contact_here(hand, {true, false, false});  // elastic along x only
  wall.k = 1e3;
  wall.d = 0;
  ForceTask F("F", m, hand, ForceTask::Kind::soft, {true, false, false});
  F.k_s = k_s_estimate;
  F.kp = 50, F.kd = 25;  // §5.6.4
  FrameTask hold("hold", m, hand, {false, true, true, false, false, false});
  model::forward_kinematics(m, d, q0);
  hold.set_reference(model::frame_placement(m, d, hand).p);
  PostureTask P(m);
  P.q_r = q0;
  TaskSet tasks;
  tasks.add(F, 2);
  tasks.add(hold, 1);
  tasks.set_posture(P);
  Tsid tsid;
  MinJerkFilter<1> fref(1.0, 1e-3);
  fref.reset(Eigen::Matrix<double, 1, 1>(0.0));
  SoftForceResult r;
  r.k_s_estimate = k_s_estimate;
  double err = 0;
  int n = 0;
  model::VectorX tau(m.nv);
  for (int k = 0; k * 1e-3 < duration - 1e-9; ++k) {
    fref.step(Eigen::Matrix<double, 1, 1>(10.0));
    F.f_d = Vector3(fref.x()[0], 0, 0);
    F.df_d = Vector3(fref.v()[0], 0, 0);
    F.ddf_d = Vector3(fref.a()[0], 0, 0);
    F.f_measured = sim.contacts[0].force;
    tau = tsid.solve(m, d, RobotState{sim.q(), sim.v()}, tasks);
    err += std::abs(F.f_measured.x() - F.f_d.x());
    ++n;
    if (k % 10 == 0) r.t.push_back(k * 1e-3), r.f.push_back(F.f_measured.x()), r.f_ref.push_back(F.f_d.x());
    sim.advance(tau, 1e-3);
  }
  r.mean_error_N = err / n;
  r.final_force_N = sim.contacts[0].force.x();
  return r;
}

}  // namespace skinwbc::sim
