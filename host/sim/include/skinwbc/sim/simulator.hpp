// A small deterministic simulator for tests and benchmarks, fixed or floating base: our dynamics,
// M q̈ + h = Sᵀτ + Σ J_k^T f_k, integrated by semi-implicit Euler at a fixed step (the free flyer's
// quaternion by the exponential map), with spring-damper contacts (k = 2e5 N/m, d = 1e3 N s/m,
// §5.6.1, §6.4.1): a point of a frame held to an anchor in the world,
// f_robot_on_env = k (x - anchor) + d ẋ on the selected axes. A unilateral contact (the ground, a
// wall) pushes only along its normal, and its tangential spring slips past the Coulomb limit
// mu |f_n| (the anchor moves; `slip` adds up how far). MuJoCo stays the oracle.
#pragma once
#include <Eigen/Cholesky>
#include <array>
#include <vector>

#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::sim {

struct SpringContact {
  int frame = -1;
  model::Vector3 offset = model::Vector3::Zero();  // the point, in the frame
  model::Vector3 anchor = model::Vector3::Zero();  // world
  std::array<bool, 3> axes = {true, true, true};   // world axes it acts on
  double k = 2e5, d = 1e3;
  // Optionally the frame's orientation too (a fully constrained end-effector): a rotational
  // spring-damper on the world axes selected, on log(R R_anchor^T).
  std::array<bool, 3> rot_axes = {false, false, false};
  double k_rot = 2e4, d_rot = 1e2;
  model::Matrix3 R_anchor = model::Matrix3::Identity();
  bool active = true;
  // Unilateral: `normal` (world, out of the environment) is the only direction pushed; the anchor's
  // normal component is the surface. Tangentially a spring-damper limited to mu |f_n| (mu < 0:
  // never slips, mu = 0: frictionless).
  bool unilateral = false;
  model::Vector3 normal = model::Vector3::UnitZ();
  double mu = -1;
  double slip = 0;                                 // m, the anchor's tangential travel
  bool touching = false;                           // last step
  model::Vector3 force = model::Vector3::Zero();   // robot on environment, world, last step
  model::Vector3 moment = model::Vector3::Zero();  // likewise, about the frame's origin
};

class Simulator {
 public:
  explicit Simulator(const model::Model& m, double dt = 1e-4);
  void reset(const model::VectorX& q, const model::VectorX& v);
  // Advances `duration` seconds under the constant torques tau (zero-order hold).
  void advance(const model::VectorX& tau, double duration);
  // `duration` passes with the robot held still where it is.
  void hold(double duration) { t_ += duration; }
  // A contact anchored where the frame's point `offset` is now.
  SpringContact& add_contact_here(int frame, std::array<bool, 3> axes = {true, true, true}, const model::Vector3& offset = model::Vector3::Zero());
  // A unilateral contact with friction at the frame's point `offset`, touching its surface now.
  SpringContact& add_surface_contact(int frame, const model::Vector3& offset, const model::Vector3& normal, double mu);
  const model::VectorX& q() const { return q_; }
  const model::VectorX& v() const { return v_; }
  const model::VectorX& qdd() const { return qdd_; }
  double time() const { return t_; }
  std::vector<SpringContact> contacts;

 private:
  void step(const model::VectorX& tau);
  void integrate();
  const model::Model& m_;
  model::Data d_;
  double dt_, t_ = 0;
  model::VectorX q_, v_, qdd_, rhs_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jp_;
  Eigen::LDLT<model::MatrixX> ldlt_;
};

}  // namespace skinwbc::sim
