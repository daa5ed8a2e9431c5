// TSID for a constrained floating-base robot (thesis §6.3), with contacts, tasks and formulation as
// separate objects (as stack-of-tasks/tsid):
//   - Contact: a frame's 6D wrench (a flat foot) or 3D force (a hand on a wall), on any selection
//     of its axes. A contact is supporting (a rigid constraint whose force the dynamics decide),
//     force-controlled (a rigid constraint with the force f*, partial force control (6.29)) or off.
//   - Tasks: the Task objects of tasks.hpp at priority levels, plus the posture of all n + 6 DoFs.
//   - FloatingTsid::compute: q̈* by the hierarchy (6.26) in the null space of the stacked
//     constraints J_cf, then τ* = (V_2ᵀ Sᵀ)⁺ V_2ᵀ (M q̈* + h - J_fᵀ f*) (6.29).
// Contact switching (§6.4.5) is part of the API: release() force-controls a support from its
// current force to zero; engage() ramps a force-controlled contact to the force it will carry as a
// support, then makes it one. Both keep the torques continuous.
// Beyond the thesis (§6.5.1): with `inequalities.enabled`, the supporting forces come from a QP
// (Goldfarb-Idnani, qp.hpp) over the forces at each support's corners: linearised friction cones,
// unilateral normals and torque limits. q̈* (the strict hierarchy) is kept exactly.
// Bounded sizes (kMaxContacts contacts, kMaxContactRows rows): once the first step has run, a
// step allocates nothing (ControlNoAlloc.FloatingTsid...), switching supports too: the first step
// checks the sufficiency of every set of its contacts once. One rare path still allocates: the SVD
// fallback of a rank-deficient support (§6.3.4).
#pragma once
#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "skinwbc/control/floating.hpp"
#include "skinwbc/control/qp.hpp"
#include "skinwbc/control/tasks.hpp"
#include "skinwbc/proto/limits.hpp"

namespace skinwbc::control {

inline constexpr int kMaxContacts = proto::kSupportContacts;
inline constexpr int kMaxContactRows = 24;  // all contacts' selected axes together
using ContactJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxDofs>;
using ContactVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using CornerForces = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1>;
using ForceGenerator = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 32>;

struct Contact {
  enum class Mode { support, force, off };
  std::string name;
  int frame = -1;
  std::array<bool, 6> axes{};  // world axes [x y z rx ry rz] at the frame's origin
  Mode mode = Mode::support;
  ContactVector f_desired;  // force mode: f* on the selected axes (robot on environment)
  // For the inequalities (support contacts): the contact's corners in the frame (a 6D contact's
  // wrench is the sum of their forces; a point contact has none), friction coefficient, least normal force.
  std::vector<model::Vector3> corners;
  double mu = 0.5, min_normal = 0.0;

  int dim() const;
  // Its rows at d (after forward_kinematics(q, v, 0)): J and drift on the selected axes, and the
  // frame's orientation.
  void update(const model::Model& m, model::Data& d);
  // The force generator G (dim x generator_cols()): the selected wrench rows from its corners'
  // forces (3 each, world axes, robot on environment); a point contact's is I on its own rows.
  int generator_cols() const { return corners.empty() ? dim() : 3 * static_cast<int>(corners.size()); }
  ForceGenerator force_generator() const;  // at most 32 columns (10 corners): solve_qp checks
  // Each corner's inner friction pyramid, A λ_i >= b (the QP's sense): -λ_i·n >= min_normal, |λ_i·t| <= mu/√2 (-λ_i·n)
  // (n, t: the frame's z, x and y).
  void friction_pyramid(Eigen::Matrix<double, 5, 3>& A, Eigen::Matrix<double, 5, 1>& b) const;
  // After compute(): the rows of the selected axes, and the contact's force on them (support: from
  // the dynamics; force mode: f*).
  ContactJacobian J;
  ContactVector drift, force;
  model::Matrix3 R = model::Matrix3::Identity();  // the frame's orientation, after update
};

class FloatingTsid {
 public:
  explicit FloatingTsid(const model::Model& m);
  ~FloatingTsid();

  Contact& add_contact(const std::string& name, int frame, std::array<bool, 6> axes, Contact::Mode mode);
  Contact& contact(const std::string& name);  // throws std::invalid_argument when unknown
  // Larger priority = higher; the tasks of one priority are stacked.
  void add_task(Task& t, int priority);

  // The lowest-priority posture of all n + 6 DoFs (the base's pose too, §6.4.2): q̈₀* =
  // kp (q_r ⊖ q) - kd v. Its reference is the configuration it is given.
  void set_posture(const model::VectorX& q_r, double kp = 10, double kd = 5);

  // Contact switching (§6.4.5). release: support -> force mode, f* from the contact's current force
  // to zero in `duration` s (a quintic), then f* = 0 (the contact may be turned off). engage: force
  // (or off) -> force mode, f* from its value to the force the contact would carry as a support,
  // then support. Throws on a contact in the wrong mode.
  void release(const std::string& name, double duration);
  void engage(const std::string& name, double duration);
  void turn_off(const std::string& name);
  // Back to a support at once, its ramp dropped (a script that restarts from the configured set).
  void make_support(const std::string& name);
  bool switching() const;
  // Safe mode (stand): a release under way turns into an engage from where it is, over the time
  // it has run (the sole is still down); engages run on. A released contact stays released.
  void cancel_releases();

  struct Inequalities {
    bool enabled = false;
    bool torque_limits = true;     // |τ_i| <= the model's effort limits
    double regularization = 1e-4;  // weight of ||λ||² beside ||τ||²
  } inequalities;
  // The QP's outcome; on infeasible or too_large the step used the equality law instead (a fallback).
  enum class QpStatus { unused, optimal, infeasible, too_large };
  struct QpFallbacks {
    std::uint64_t infeasible = 0, too_large = 0;  // steps that fell back to the equality law, by reason
    std::uint64_t total() const { return infeasible + too_large; }
  };

  // One control step at (q, v); dt advances the switching ramps. Returns τ* (n).
  const model::VectorX& compute(const model::VectorX& q, const model::VectorX& v, double dt);
  const model::VectorX& tau() const { return tau_; }
  const DofVector& qdd() const { return qdd_; }
  const SufficiencyReport& sufficiency() const { return sufficiency_; }  // of the last step's support set
  QpStatus qp_status() const { return qp_status_; }
  const QpFallbacks& qp_fallbacks() const { return qp_fallbacks_; }
  int qp_iterations() const { return qp_iterations_; }
  // The forces at the corners of the support contacts from the last QP (3 per corner, robot on
  // environment, world axes), in contact order.
  const CornerForces& corner_forces() const { return lambda_; }
  std::vector<Contact>& contacts() { return contacts_; }
  double damping = kDamping;  // of the task pseudoinverses; the projectors are undamped (§6.4.1)

 private:
  struct Ramp {
    enum class Kind { none, release, engage } kind = Kind::none;
    double t = 0, duration = 0;
    ContactVector f0;
  };
  // A set of contact indices, without the heap.
  struct Indices {
    std::array<int, kMaxContacts> i{};
    int n = 0;
    void push(int k) { i[static_cast<std::size_t>(n++)] = k; }
    const int* begin() const { return i.data(); }
    const int* end() const { return i.data() + n; }
    bool operator==(const Indices& o) const { return n == o.n && std::equal(begin(), end(), o.begin()); }
  };
  void update_contacts(const model::Model& m);
  // q̈* (6.26) into qdd_; the supports and the force-controlled contacts.
  void desired_accelerations(const model::VectorX& q, const model::VectorX& v, Indices& support, Indices& forced);
  // τ from b = M q̈* + h - J_fᵀ f* for the support rows `support` (indices of contacts); fills
  // each support's force. With `qp`, by the inequality QP.
  void distribute(const Indices& support, const DofVector& b, bool qp, model::VectorX& tau);
  QpStatus solve_qp(const Indices& support, const DofVector& b, model::VectorX& tau);

  const model::Model& m_;
  model::Data d_;
  int n_;
  std::vector<Contact> contacts_;
  std::vector<Ramp> ramps_;
  TaskSet tasks_;  // the levels, 12 rows at most each, and the posture once set
  PostureTask posture_;
  model::VectorX tau_, tau_s_;
  DofVector qdd_;
  CornerForces lambda_;
  SufficiencyReport sufficiency_;
  // Every set of contacts (bit i: contact i) checked once, by the first step after add_contact.
  std::array<SufficiencyReport, (1u << kMaxContacts)> sufficiency_table_{};
  bool table_built_ = false;
  void build_sufficiency_table();
  using Qp = QpSolver<32, 128>;  // 8 corners x 3 forces; 6 + 40 + 46 constraints
  std::unique_ptr<Qp> qp_;       // made on the first QP step
  QpStatus qp_status_ = QpStatus::unused;
  QpFallbacks qp_fallbacks_;
  int qp_iterations_ = 0;
};

}  // namespace skinwbc::control
