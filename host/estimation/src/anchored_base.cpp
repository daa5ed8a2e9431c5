#include "skinwbc/estimation/anchored_base.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

namespace skinwbc::estimation {

AnchoredBase::AnchoredBase(const model::Model& m, int anchor, const model::SE3& oMa) : m_(m), d_(m), anchor_(anchor), oMa_(oMa) {
  if (!m.floating()) throw std::invalid_argument(m.name + ": AnchoredBase needs a floating-base model");
  if (anchor < 0 || anchor >= static_cast<int>(m.frames.size())) throw std::invalid_argument("AnchoredBase: no such frame");
}

void AnchoredBase::estimate(model::ConstRefVector qj, model::ConstRefVector vj, model::VectorX& q, model::VectorX& v) {
  const int n = m_.nv - 6;
  if (qj.size() != n || vj.size() != n || q.size() != m_.nq || v.size() != m_.nv) throw std::invalid_argument("AnchoredBase::estimate: wrong sizes");
  // The base at the origin: the anchor's placement in the base.
  q.head<7>() << 0, 0, 0, 0, 0, 0, 1;
  q.tail(n) = qj;
  model::forward_kinematics(m_, d_, q);
  const model::SE3 oMb = oMa_ * model::frame_placement(m_, d_, anchor_).inverse();
  const Eigen::Quaterniond o(oMb.R);
  q.head<3>() = oMb.p;
  q.segment<4>(3) << o.x(), o.y(), o.z(), o.w();
  // The twist that holds the anchor at rest.
  model::forward_kinematics(m_, d_, q);
  const model::Matrix6X& J = model::frame_jacobian(m_, d_, anchor_, model::ReferenceFrame::local_world_aligned);
  lu_.compute(J.leftCols<6>());
  v.tail(n) = vj;
  model::Vector6 rhs;
  rhs.noalias() = -J.rightCols(n) * vj;
  v.head<6>() = lu_.solve(rhs);
}

}  // namespace skinwbc::estimation
