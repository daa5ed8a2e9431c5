// Tasks (§5.1.2): a Jacobian J, a drift J̇q̇ and a desired acceleration ẍ* (J q̈ + J̇q̇ = ẍ*), from a
// reference (x_r, ẋ_r, ẍ_r) and PD gains: ẍ* = ẍ_r + K_d (ẋ_r - ẋ) + K_p (x_r - x).
// Tasks are objects added to a TaskSet at a priority level; update() fills their terms after
// forward_kinematics(q, v, 0) (so that frame accelerations are the drifts). No allocation.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "skinwbc/control/types.hpp"
#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::control {

struct RobotState {
  Eigen::Ref<const model::VectorX> q, v;
};

// The one reference interface of every task (tsid's TrajectorySample): a field's values on the
// task's axes [x y z rx ry rz]; a COM task has x y z, a force task the force it exerts on x y z
// (its position field) and that force's derivatives.
enum class ReferenceField { position, velocity, acceleration };
using AxisMask = std::array<bool, 6>;

class Task {
 public:
  explicit Task(std::string name) : name_(std::move(name)) {}
  virtual ~Task() = default;
  // Fill J, drift, xdd for state (q, v); d holds forward_kinematics(q, v, 0).
  virtual void update(const model::Model& m, model::Data& d, const RobotState& s) = 0;
  // Sets the masked axes of a reference field; the others keep their value. A rotational position
  // is a rotation vector (world): any of rx ry rz masked sets the whole orientation, from the
  // masked components (0 for the others).
  virtual void set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) = 0;
  virtual Vector6 reference(ReferenceField f) const = 0;  // a rotational position as a rotation vector
  // The reference where the task is now (d after forward_kinematics(q)): the controller latches it
  // on entering normal control.
  virtual void hold_here(const model::Model& m, model::Data& d) = 0;
  // A force task's (§5.5.3): a rigid contact ranks alone at the top; τ's contact terms.
  virtual bool rigid_contact() const { return false; }
  virtual void add_contact_torques(DofVector& /*tau*/) const {}
  const std::string& name() const { return name_; }
  int dim() const { return static_cast<int>(J.rows()); }
  bool enabled = true;
  double kp = 10, kd = 5;  // PD gains (§5.6.2)

 protected:
  void size_rows(int n, int nv) {  // J, drift, xdd and error for n rows
    J.resize(n, nv), drift.resize(n), xdd.resize(n), error.resize(n);
  }

 public:
  TaskJacobian J;
  TaskVector drift, xdd;
  TaskVector error;  // x_r - x after update (for reports)

 private:
  std::string name_;
};

// Position (world axes) and/or orientation of a frame, any selection of the 6 axes
// [x y z rx ry rz]. Orientation error: log of R_r R^T (world axes).
class FrameTask : public Task {
 public:
  FrameTask(std::string name, const model::Model& m, int frame, std::array<bool, 6> axes = {true, true, true, false, false, false});
  void update(const model::Model& m, model::Data& d, const RobotState& s) override;
  void set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) override;
  Vector6 reference(ReferenceField f) const override;
  void hold_here(const model::Model& m, model::Data& d) override;
  void set_reference(const Vector3& p, const Vector3& v = Vector3::Zero(), const Vector3& a = Vector3::Zero()) { p_r = p, v_r = v, a_r = a; }
  Vector3 p_r = Vector3::Zero(), v_r = Vector3::Zero(), a_r = Vector3::Zero();
  Matrix3 R_r = Matrix3::Identity();
  Vector3 w_r = Vector3::Zero(), dw_r = Vector3::Zero();
  int frame() const { return frame_; }
  Vector3 position = Vector3::Zero();  // after update

 private:
  int frame_;
  std::array<int, 6> rows_{};
  int n_ = 0;
};

// Centre of mass (world), any selection of x y z.
class ComTask : public Task {
 public:
  ComTask(std::string name, const model::Model& m, std::array<bool, 3> axes = {true, true, true});
  void update(const model::Model& m, model::Data& d, const RobotState& s) override;
  void set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) override;  // x y z of the mask
  Vector6 reference(ReferenceField f) const override;
  void hold_here(const model::Model& m, model::Data& d) override;
  Vector3 p_r = Vector3::Zero(), v_r = Vector3::Zero(), a_r = Vector3::Zero();

 private:
  std::array<int, 3> rows_{};
  int n_ = 0;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs> Jc_;
};

// The lowest-priority stabiliser (§5.4.3): q̈_0* = q̈_r + K_p (q_r ⊖ q) - K_d (q̇ - q̇_r), J = I. On a
// floating base it holds all n + 6 DoFs (§6.4.2): the free flyer's error is its pose's, in the
// base frame (v's axes); on a fixed base q_r ⊖ q = q_r - q.
class PostureTask {
 public:
  explicit PostureTask(const model::Model& m)
      : q_r(m.neutral()), v_r(model::VectorX::Zero(m.nv)), a_r(model::VectorX::Zero(m.nv)), floating_(m.floating()) {
    require_dofs(m, "posture");
  }
  const DofVector& desired(const RobotState& s);
  model::VectorX q_r, v_r, a_r;
  double kp = 10, kd = 5;
  DofVector qdd;

 private:
  bool floating_;
};

// Force tasks on a contact point (a frame, linear, world axes; `force` is what the robot exerts on
// the environment).
//   rigid (§5.5.3.2): J_c q̈ + J̇_c q̇ = 0 and τ gets J_c^T f_d; always at the top priority.
//   soft (§5.5.3.1): a linear spring of estimated stiffness k_s: ẍ* = k_s^-1 f̈*,
//     f̈* = f̈_d + K_d (ḟ_d - ḟ) + K_p (f_d - f), with f measured and ḟ = k_s J_c q̇.
class ForceTask : public Task {
 public:
  enum class Kind { rigid, soft };
  ForceTask(std::string name, const model::Model& m, int frame, Kind kind, std::array<bool, 3> axes = {true, true, true});
  void update(const model::Model& m, model::Data& d, const RobotState& s) override;
  void set_reference(ReferenceField f, const Vector6& values, const AxisMask& mask) override;  // f_d, ḟ_d, f̈_d
  Vector6 reference(ReferenceField f) const override;
  void hold_here(const model::Model& m, model::Data& d) override;  // f_d = the measured force
  bool rigid_contact() const override { return kind_ == Kind::rigid; }
  void add_contact_torques(DofVector& tau) const override;
  Kind kind() const { return kind_; }
  int frame() const { return frame_; }
  Vector3 f_d = Vector3::Zero(), df_d = Vector3::Zero(), ddf_d = Vector3::Zero();  // desired force and derivatives
  Vector3 f_measured = Vector3::Zero();
  double k_s = 1e3;                  // §5.6.4; kp 50, kd 25
  TaskVector desired_force() const;  // the selected rows of f_d
  // The full 3 x nv contact Jacobian after update (for τ += J^T f).
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& contact_jacobian() const { return Jc_; }

 private:
  int frame_;
  Kind kind_;
  std::array<int, 3> rows_{};
  int n_ = 0;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs> Jc_;
};

// Tasks at priority levels (larger = higher), plus the posture: the one ordering of the fixed-base
// solvers and of FloatingTsid. At most max_level_rows rows a level (update() stacks at most
// kMaxTaskDim; FloatingTsid stacks its larger levels itself).
class TaskSet {
 public:
  explicit TaskSet(int max_level_rows = kMaxTaskDim) : max_level_rows_(max_level_rows) {}
  void add(Task& t, int priority);
  void set_posture(PostureTask& p) { posture_ = &p; }
  // Levels from the highest priority down; filled by update().
  struct Level {
    int priority = 0;
    std::vector<Task*> tasks;
    TaskJacobian J;
    TaskVector drift, xdd;
    bool rigid = false;  // holds the rigid contact
  };
  // Updates every task (forward_kinematics(q, v, 0) first) and stacks each level.
  void update(const model::Model& m, model::Data& d, const RobotState& s);
  // Only the enabled tasks' terms; d holds forward_kinematics(q, v, 0).
  void update_tasks(const model::Model& m, model::Data& d, const RobotState& s);
  std::vector<Level>& levels() { return levels_; }
  const std::vector<Level>& levels() const { return levels_; }
  PostureTask* posture() const { return posture_; }
  // τ's contact terms: J_c^T f_d for the rigid contact (5.21), J_c^T f for soft ones (the measured
  // force the spring takes, (5.20)).
  void add_contact_torques(DofVector& tau) const;

 private:
  std::vector<Level> levels_;
  PostureTask* posture_ = nullptr;
  int max_level_rows_;
};

}  // namespace skinwbc::control
