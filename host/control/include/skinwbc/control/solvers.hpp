// Three prioritised task-space torque controllers behind one interface, so that one TaskSet runs
// on each (ch. 5):
//   Tsid              (5.19)/(5.21): null-space recursion with orthogonal projectors, then
//                     τ = M q̈* + h + J_c^T f_d by one RNEA call (no M, no Λ).
//   UnifiedFramework  (5.7) with V = M² W (W = I by default): each task solved alone, projected into the
//                     higher tasks' null space (approach B, (5.16)); sound, not optimal.
//   Wbcf              (5.8) Sentis & Khatib 2005, with its hybrid force (§5.3.2): task-space
//                     inertias Λ_p(i) and dynamically consistent projectors; needs M and M^-1.
// All use damped pseudoinverses (5e-3, §5.6.2) and undamped projectors. No allocation per call.
#pragma once
#include <Eigen/Cholesky>

#include "skinwbc/control/pinv.hpp"
#include "skinwbc/control/tasks.hpp"

namespace skinwbc::control {

class TaskSolver {
 public:
  virtual ~TaskSolver() = default;
  // Joint torques for state s and the task set (which this updates).
  virtual const DofVector& solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) = 0;
  virtual const char* name() const = 0;
  double damping = kDamping;

 protected:
  DofVector tau_, qdd_, tmp_;
  DofMatrix N_;
  Pinv pinv_;
};

class Tsid final : public TaskSolver {
 public:
  const DofVector& solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) override;
  const char* name() const override { return "TSID"; }
  const DofVector& qdd() const { return qdd_; }  // q̈* of (5.19)
};

class UnifiedFramework final : public TaskSolver {
 public:
  // W of (5.6), diagonal (empty: I). The pseudoinverses and projectors are W-weighted.
  DofVector weight;
  const DofVector& qdd() const { return qdd_; }
  const DofVector& solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) override;
  const char* name() const override { return "UF"; }
};

class Wbcf final : public TaskSolver {
 public:
  const DofVector& solve(const model::Model& m, model::Data& d, const RobotState& s, TaskSet& tasks) override;
  const char* name() const override { return "WBCF"; }

 private:
  DofMatrix M_, Minv_, Jbar_, big_;
  DofVector h_, r_;
  TaskJacobian Jp_;
  TaskMatrix L_;
  Eigen::LDLT<DofMatrix> ldlt_{kMaxDofs};
  Eigen::SelfAdjointEigenSolver<DofMatrix> es_{kMaxDofs};
};

}  // namespace skinwbc::control
