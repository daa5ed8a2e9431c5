// The floating base from the joints alone (leg odometry): a support frame (a sole flat on the
// ground) is held fixed in the world at a known placement, so the base's placement is that
// placement times the inverse of the frame's placement in the base, and its twist the one that
// keeps the frame at rest: J_a v = 0, v_b = -J_a,b⁻¹ J_a,j q̇_j. Exact while the frame neither
// slips nor tilts; no IMU. Nothing allocates after construction.
#pragma once
#include <Eigen/LU>

#include "skinwbc/model/algorithms.hpp"

namespace skinwbc::estimation {

class AnchoredBase {
 public:
  // `anchor`: a frame of the floating model m; `oMa`: its placement in the world.
  AnchoredBase(const model::Model& m, int anchor, const model::SE3& oMa);
  // Joint positions and velocities (n = nv - 6, model order) -> q (nq) and v (nv) of the model.
  void estimate(model::ConstRefVector qj, model::ConstRefVector vj, model::VectorX& q, model::VectorX& v);
  int anchor() const { return anchor_; }

 private:
  const model::Model& m_;
  model::Data d_;
  int anchor_;
  model::SE3 oMa_;
  Eigen::PartialPivLU<model::Matrix6> lu_;
};

}  // namespace skinwbc::estimation
