// Rigid-body algorithms as free functions on (model, data, ...). None allocates.
#pragma once
#include "skinwbc/model/model.hpp"

namespace skinwbc::model {

using ConstRefVector = const Eigen::Ref<const VectorX>&;

// Placements (and velocities, accelerations) of every body. Accelerations exclude gravity.
void forward_kinematics(const Model& m, Data& d, ConstRefVector q);
void forward_kinematics(const Model& m, Data& d, ConstRefVector q, ConstRefVector v);
void forward_kinematics(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a);

// Inverse dynamics: d.tau = M(q) a + h(q, v) - sum_i J_i^T fext_i. fext[i] is the wrench applied on
// body i, in body i's frame (size nbodies + 1, index 0 ignored). Also fills d.f: the wrench that
// joint i transmits from body parent(i) to body i, in body i's frame. rnea updates d.liMi but not
// the world placements d.oMi; after rnea, d.a includes the gravity base acceleration.
const VectorX& rnea(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a);
const VectorX& rnea(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a, const std::vector<Vector6>& fext);
// rnea at the q and v of the forward_kinematics(m, d, q, v[, a]) last run on d: its placements
// (d.liMi) and velocities (d.v) are reused, so only the accelerations and the forces are computed.
// The same result as rnea to rounding (1 ulp: the compiler contracts each pass into FMAs its own
// way), when nothing in between moved d to another q or v.
const VectorX& rnea_at_kinematics(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a);

const VectorX& nonlinear_effects(const Model& m, Data& d, ConstRefVector q, ConstRefVector v);  // h(q, v)
const VectorX& gravity_torques(const Model& m, Data& d, ConstRefVector q);                      // g(q)

// Joint-space inertia matrix (both triangles filled). Also updates d.oMi and leaves the world-axes
// motion subspaces in d.J (d.J is a scratch buffer: frame_jacobian overwrites it).
const MatrixX& crba(const Model& m, Data& d, ConstRefVector q);

// Floating-base blocks of M (§6.1.1): M_b (6x6) and M_bj (6 x n). crba must have run.
inline auto mass_matrix_base(const Data& d) { return d.M.topLeftCorner<6, 6>(); }
inline auto mass_matrix_base_joints(const Data& d) { return d.M.topRightCorner(6, d.M.cols() - 6); }

enum class ReferenceFrame {
  local,                // frame velocity expressed in the frame
  world,                // spatial velocity at the world origin, world axes
  local_world_aligned,  // linear velocity of the frame origin and angular velocity, world axes (mixed)
};

SE3 frame_placement(const Model& m, const Data& d, int frame);  // after forward_kinematics
// Frame Jacobian into d.J (6 x nv), after forward_kinematics(q).
const Matrix6X& frame_jacobian(const Model& m, Data& d, int frame, ReferenceFrame rf);
// Classical acceleration of the frame [linear; angular] from d.v and d.a. After
// forward_kinematics(q, v, 0) this is J̇ q̇ of the frame.
Vector6 frame_classical_acceleration(const Model& m, const Data& d, int frame, ReferenceFrame rf);

// Wrench [force; torque] that the side of `frame` towards the root exerts on the side beyond it,
// in the frame's axes at its origin: what an F/T sensor at that frame measures (ch. 3, w_0). For a
// body frame it is the wrench its joint transmits. Reads d.v, d.a, d.f: call rnea (with any
// external wrenches) first. External wrenches on a merged link beyond the cut are not seen.
// A massless leaf welded to a cut's child link (iCub's l_leg_ft) gives that cut's wrench, in its
// own frame. A frame that no wrench crosses (Frame::cut < 0) throws ModelError: check it once
// with require_transmitted_wrench where the frame is configured.
Vector6 frame_transmitted_wrench(const Model& m, const Data& d, int frame);
void require_transmitted_wrench(const Model& m, int frame);  // throws ModelError, with the reason

// Centre of mass (world) and its Jacobian (3 x nv, world axes), after forward_kinematics(q).
const Vector3& center_of_mass(const Model& m, Data& d);
const Matrix3X& com_jacobian(const Model& m, Data& d);

}  // namespace skinwbc::model
