// Contact wrench estimation from an F/T sensor and the skin (ch. 3). For the sub-chain beyond the
// sensor, A x = b with b the external wrench at the sensor (3.1)-(3.2) (FtCompensator gives it from
// RNEA quantities) and one block of columns per contact (§3.2.1):
//   wrench       6 unknowns  [I 0; S(r) I]
//   force        3 unknowns  [I; S(r)]           (the moment is known, usually zero)
//   force_module 1 unknown   [u; r x u]          (the direction u is known)
// solved by the pseudoinverse, the min-norm solution when under-determined (§3.2.3); or, beyond
// the thesis (§3.3), with each force in a cone about the inward normal (pushing only), as a
// non-negative least squares over the cone's edges. No allocation per call.
#pragma once
#include <Eigen/Cholesky>
#include <span>
#include <vector>

#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/proto/limits.hpp"
#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::estimation {

enum class ContactType : std::uint8_t { wrench, force, force_module };

struct ContactPoint {
  Vector3 p = Vector3::Zero();         // application point, sensor frame
  Vector3 inward = -Vector3::UnitZ();  // force_module: the force direction; cone: the cone's axis (into the surface)
  ContactType type = ContactType::force;
  Vector3 known_moment = Vector3::Zero();  // force / force_module: the moment applied there (mu_eKnown)
};

struct ContactWrench {
  Vector3 force = Vector3::Zero(), moment = Vector3::Zero();  // at the contact point, sensor frame
};

enum class WrenchSolver { pseudoinverse, cone };

struct WrenchEstimatorOptions {
  double cone_half_angle = 0.6;  // rad (about 34 degrees)
  int cone_edges = 8;
  double cone_regularisation = 1e-6;  // on the edge weights: picks the smallest of equal fits
  double rank_tolerance = 1e-9;       // relative, on the eigenvalues of A A^T
};

// iCub's rule: one contact on a part is a full wrench; several make each a pure force.
void pick_contact_types(std::span<ContactPoint> contacts);

class ContactWrenchEstimator {
 public:
  static constexpr int kMaxContacts = proto::kContactsPerSubchain, kMaxUnknowns = 6 * kMaxContacts, kMaxConeColumns = 64;

  explicit ContactWrenchEstimator(WrenchEstimatorOptions o = {}) : o_(o) {}

  // w_ext: the external wrench at the sensor, sensor frame. false (and out untouched) when there
  // are no contacts, too many, or a non-finite input.
  bool estimate(const Vector6& w_ext, std::span<const ContactPoint> contacts, std::span<ContactWrench> out,
                WrenchSolver solver = WrenchSolver::pseudoinverse);

  int rank() const { return rank_; }  // of A, last call
  int unknowns() const { return unknowns_; }
  double residual() const { return residual_; }  // |A x - b|, last call

 private:
  bool pseudoinverse(const Vector6& b, int n);
  bool cone(const Vector6& b, std::span<const ContactPoint> contacts);

  WrenchEstimatorOptions o_;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxConeColumns> A_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConeColumns, 1> x_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConeColumns, kMaxConeColumns> H_, Hp_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConeColumns, 1> g_, z_, w_, gp_;
  Eigen::LLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConeColumns, kMaxConeColumns>> llt_{kMaxConeColumns};
  std::array<Vector3, kMaxConeColumns> edge_{};
  std::array<int, kMaxConeColumns> owner_{};
  std::array<bool, kMaxConeColumns> passive_{};
  int rank_ = 0, unknowns_ = 0;
  double residual_ = 0;
};

// Joint torques and internal wrenches with the estimated contacts applied (ch. 3's last step):
// rnea(q, v, a) with the contact wrenches on `body` as external wrenches. d.tau and d.f (each
// joint's transmitted wrench) hold the result. `sensor_in_body` is the sensor frame's placement
// in that body's frame. fext must have nbodies + 1 entries (preallocated).
const model::VectorX& joint_torques_with_contacts(const model::Model& m, model::Data& d, model::ConstRefVector q, model::ConstRefVector v,
                                                  model::ConstRefVector a, int body, const model::SE3& sensor_in_body,
                                                  std::span<const ContactPoint> contacts, std::span<const ContactWrench> wrenches,
                                                  std::vector<Vector6>& fext);

}  // namespace skinwbc::estimation
