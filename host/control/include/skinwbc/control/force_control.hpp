// Chapter 4's contact force controllers for a fixed-base arm. Convention of (4.1): w = [f; μ] is
// the wrench the environment exerts on the robot at the contact point (what an F/T sensor reads),
// world axes, moment about the contact point; J is the (estimated) contact point's Jacobian,
// linear rows only when only force is controlled.
//   feedforward (4.4): τ = -J^T w_d + h - k_d q̇
//   feedback    (4.8): τ = -J^T (w_d + k_p (w_d - w)) + h - k_d q̇
//   parallel   (4.10): τ = J_c^T (F_c - f_d) + J^T F_p - k_d q̇ + h,
//                      F_p = k_p (x_d - x) + k_v (ẋ_d - ẋ) on the end-effector,
//                      F_c = -k_f (f_d - f) - k_i ∫ (f_d - f) dt at the contact point,
//                      f_d = f_N f / |f| once |f| > f_N / 2, else f_N along the approach direction.
#pragma once
#include "skinwbc/control/types.hpp"
#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::control {

// The Jacobian (local-world-aligned, 6 x nv) of a point at `offset` (world axes) from a frame's
// origin: v_p = v_o + ω x offset. forward_kinematics(q) first.
Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs> point_jacobian(const model::Model& m, model::Data& d, int frame, const Vector3& offset);

struct WrenchControlGains {
  double k_p = 0, k_d = 1;  // (4.8) with k_p = 0 is (4.4)
};
// (4.4)/(4.8). rows = 6 (wrench) or 3 (force). w_d and w: env on robot, as in (4.1).
model::VectorX wrench_control(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                              const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs>& J, int rows, const Vector6& w_d, const Vector6& w,
                              const WrenchControlGains& g);
// The same into tau (sized nv): no allocation.
void wrench_control(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDofs>& J, int rows, const Vector6& w_d, const Vector6& w,
                    const WrenchControlGains& g, model::VectorX& tau);

class ParallelForcePositionControl {
 public:
  double k_p = 150, k_v = 0, k_d = 0.02, k_f = 0.5, k_i = 0.02;  // §4.3.2.2
  double f_N = 3;                                                // desired force norm (N)
  Vector3 approach = Vector3(0, 0, -1);                          // force direction before contact (env on robot)
  bool adaptive_direction = true;                                // false: f_d along `approach` always
  // τ for end-effector Jacobian J_e (3 x nv, linear), the contact point's J_c (3 x nv), the
  // end-effector x, ẋ, the desired x_d, ẋ_d, the measured contact force f (env on robot); dt for
  // the integral. Returns τ and keeps f_d.
  model::VectorX update(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
                        const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_e,
                        const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_c, const Vector3& x, const Vector3& xd, const Vector3& x_d,
                        const Vector3& xd_d, const Vector3& f, double dt);
  // The same into tau (sized nv): no allocation.
  void update(const model::Model& m, model::Data& d, const model::VectorX& q, const model::VectorX& v,
              const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_e,
              const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDofs>& J_c, const Vector3& x, const Vector3& xd, const Vector3& x_d,
              const Vector3& xd_d, const Vector3& f, double dt, model::VectorX& tau);
  Vector3 f_d = Vector3::Zero();
  Vector3 integral = Vector3::Zero();
};

}  // namespace skinwbc::control
