// Unconstrained floating-base control (thesis §6.2): partial feedback linearization. The base
// (6 passive DoFs, velocity first in v) is driven only through its coupling to the n joints:
//   M = [M_b M_bj; M_bjᵀ M_j],  S = [0 I],  S̄ = [-M_b⁻¹ M_bj; I]  (6.4)-(6.5).
// Every law ends in the hybrid-dynamics form (6.7), τ = N_j⁻¹ q̈_j* + S̄ᵀ h, computed as
// q̈_b = -M_b⁻¹ (M_bj q̈_j* + h_b), then τ = (M q̈ + h)_j by one RNEA: only M_b and M_bj are needed.
#pragma once
#include <Eigen/Cholesky>
#include <vector>

#include "skinwbc/control/pinv.hpp"
#include "skinwbc/control/types.hpp"
#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::control {

// The floating-base quantities of one state: M_b, M_bj, h (from crba and rnea), M_b's Cholesky.
class FloatingBase {
 public:
  explicit FloatingBase(const model::Model& m);
  // At (q, v): fills M_b, M_bj, h. d.M holds the whole M afterwards (crba).
  void update(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v);

  const Eigen::Matrix<double, 6, 6>& Mb() const { return Mb_; }
  const TaskJacobian& Mbj() const { return Mbj_; }
  const model::VectorX& h() const { return h_; }
  int n() const { return n_; }  // actuated joints

  // (6.7): the torques giving the joints q̈_j*, and the base acceleration that results.
  const model::VectorX& collocated(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                   model::ConstRefVector qdd_j, model::Vector6* xdd_b = nullptr);
  // (6.10): the torques giving the base ẍ_b* (strong inertial coupling: rank M_bj = 6), the
  // joints' null-space motion from tau0 (N_j τ̃0; zero by default).
  const model::VectorX& noncollocated(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                      const model::Vector6& xdd_b, const model::VectorX* tau0 = nullptr);
  // (6.11): task-space PFL for one task (J over all n + 6 velocities, drift = J̇ q̇, ẍ*), the
  // null space filled by q̈_j0 (zero when null). Ĵ = J S̄ = J_j - J_b M_b⁻¹ M_bj.
  const model::VectorX& task_space(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                   const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& drift,
                                   const Eigen::Ref<const Eigen::VectorXd>& xdd, const model::VectorX* qdd_j0 = nullptr);
  const TaskJacobian& generalized_jacobian() const { return Jhat_; }  // Ĵ of the last task_space call
  double damping = 0;                                                 // of the pseudoinverses (0: exact)

 private:
  int n_;
  Eigen::Matrix<double, 6, 6> Mb_;
  TaskJacobian Mbj_, Jhat_;
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt_;
  model::VectorX h_, qdd_, tau_;
  DofVector qj_, tmp_;
  DofMatrix P_;
  TaskVector r_;
  Pinv pinv_;
};

}  // namespace skinwbc::control

namespace skinwbc::control {

// Constrained floating base (§6.3): k rigid contact constraints J_c q̈ = -J̇_c q̇ with forces f,
// M q̈ + h - J_cᵀ f = Sᵀ τ (6.13). Dense, dynamic sizes (k may exceed 6): these allocate, and are
// not yet in the real-time loop.
struct Constraints {
  Eigen::MatrixXd Jc;     // k x (n + 6)
  Eigen::VectorXd drift;  // J̇_c q̇
};

// (6.22): rank(V_2ᵀ Sᵀ) = n + 6 - k, V_2 a basis of J_c's null space, S = [0 I]; singular values
// of V_2ᵀ Sᵀ below `threshold` (relative to the largest) count as zero (§6.3.4).
struct SufficiencyReport {
  bool sufficient = false;
  int rank = 0, needed = 0;
  double smallest = 0;  // the smallest relevant singular value of V_2ᵀ Sᵀ
};
SufficiencyReport sufficiently_constrained(const Eigen::MatrixXd& Jc, int n, double threshold = 1e-6);

// (6.18): constrained direct dynamics, q̈ = M_c⁻¹ (N_cᵀ (Sᵀ τ - h) - J_c⁺ J̇_c q̇), M_c = N_cᵀ M + J_c⁺ J_c.
Eigen::VectorXd constrained_forward_dynamics(const Eigen::MatrixXd& M, const Eigen::VectorXd& h, const Constraints& c, const Eigen::VectorXd& tau);

// (6.23) in its V_2 form: τ* = (V_2ᵀ Sᵀ)⁺ V_2ᵀ (M q̈* + h), with M q̈* + h by one RNEA.
Eigen::VectorXd constrained_joint_control(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                          const Constraints& c, const Eigen::VectorXd& qdd_star);

// One equality task of the hierarchy: J q̈ + drift = ẍ*.
struct FloatingTask {
  Eigen::MatrixXd J;
  Eigen::VectorXd drift, xdd;
};
// (6.26): tasks[0] has the top priority; q̈_0* fills what the tasks leave (zero when empty). Returns
// q̈*, constraint consistent; the torques are constrained_joint_control(q̈*). With one task this is
// task-space control (6.25).
Eigen::VectorXd constrained_task_accelerations(const Constraints& c, const std::vector<FloatingTask>& tasks, const Eigen::VectorXd& qdd0 = {});

// (6.29) partial force control: `support` keeps the robot sufficiently constrained (feet); the
// constraints J_f (a hand on a wall) get the forces f*. q̈* must satisfy both sets (build it with
// constrained_task_accelerations on the stacked J_cf). τ* = (V_2ᵀ Sᵀ)⁺ V_2ᵀ (M q̈* + h - J_fᵀ f*),
// V_2 a basis of null(J_c).
Eigen::VectorXd partial_force_control(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                      const Constraints& support, const Eigen::MatrixXd& Jf, const Eigen::VectorXd& f_star,
                                      const Eigen::VectorXd& qdd_star);
// (6.27) complete force control, N = 0: all the constraint forces f* (the environment's on the
// robot, as (6.13)) through the generalized Jacobian J_c S̄:
//   q̈_j* = (J_c S̄)⁺ (J_cb M_b⁻¹ (h_b - J_cbᵀ f*) - J̇_c q̇) + (I - (J_c S̄)⁺ J_c S̄) q̈_j0,
//   τ* = -(J_c S̄)ᵀ f* + N_j⁻¹ q̈_j* + S̄ᵀ h,
// computed in the hybrid form: q̈_b = M_b⁻¹ (J_cbᵀ f* - h_b - M_bj q̈_j*), τ* = (M q̈ + h - J_cᵀ f*)_j
// by one RNEA. `fb` must be updated at (q, v). When J_c S̄ has full row rank, f = f*.
Eigen::VectorXd complete_force_control(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                       const FloatingBase& fb, const Constraints& c, const Eigen::VectorXd& f_star,
                                       const Eigen::VectorXd& qdd_j0 = {});
// J_cf and J̇_cf q̇: the supporting and the controlled constraints stacked.
Constraints stack(const Constraints& a, const Constraints& b);

}  // namespace skinwbc::control
