#include "skinwbc/model/algorithms.hpp"

#include <cmath>

#include "skinwbc/model/sin_cos.hpp"

namespace skinwbc::model {
namespace {

inline std::size_t u(int i) { return static_cast<std::size_t>(i); }

// Every revolute joint's sine and cosine at q, in one pass (sin_cos).
void joint_sin_cos(const Model& m, Data& d, ConstRefVector q) {
  const std::size_t n = m.sc_q.size();
  for (std::size_t k = 0; k < n; ++k) d.angle[k] = m.sc_sign[k] * q[m.sc_q[k]];
  sin_cos(d.angle.data(), d.sin_q.data(), d.cos_q.data(), n);
}

// Placement of joint i's body in its parent, at configuration q, into `out` (after joint_sin_cos).
inline void joint_placement(const Joint& j, const Data& d, ConstRefVector q, SE3& out) {
  switch (j.type) {
    case JointType::revolute: {
      const double s = d.sin_q[u(j.idx_sc)], c = d.cos_q[u(j.idx_sc)];
      if (j.principal_axis >= 0) {  // placement * rotation about a principal axis: two columns change
        const int k = j.principal_axis, a = (k + 1) % 3, b = (k + 2) % 3;
        out.p = j.placement.p;
        out.R.col(k) = j.placement.R.col(k);
        out.R.col(a) = c * j.placement.R.col(a) + s * j.placement.R.col(b);
        out.R.col(b) = c * j.placement.R.col(b) - s * j.placement.R.col(a);
        return;
      }
      out.R = j.placement.R + s * j.R_axis + (1 - c) * j.R_axis2;
      out.p = j.placement.p;
      return;
    }
    case JointType::prismatic:
      out.R = j.placement.R;
      out.p = j.placement.p + j.placement.R * (j.axis * q[j.idx_q]);
      return;
    case JointType::free_flyer: {
      const Eigen::Quaterniond quat(q[j.idx_q + 6], q[j.idx_q + 3], q[j.idx_q + 4], q[j.idx_q + 5]);
      const Matrix3 R = quat.normalized().toRotationMatrix();
      out.R.noalias() = j.placement.R * R;
      out.p = j.placement.p + j.placement.R * q.segment<3>(j.idx_q);
      return;
    }
  }
}

// A revolute joint's axis in world axes (X: its body's world placement).
inline Vector3 world_axis(const Joint& j, const SE3& X) {
  return j.principal_axis >= 0 ? Vector3(j.axis_sign * X.R.col(j.principal_axis)) : Vector3(X.R * j.axis);
}

// Column c of body i's motion subspace in world axes at the world origin (oMi S_i), after the
// world placements; written into `out` by halves (see fk).
template <class Out>
inline void world_subspace(const Joint& j, const Data& d, int i, int c, Out&& out) {
  const SE3& X = d.oMi[u(i)];
  if (j.type == JointType::revolute) {  // S = [0; axis]: w = R axis, v = p x w
    const Vector3 w = world_axis(j, X);
    out.template head<3>() = X.p.cross(w);
    out.template tail<3>() = w;
    return;
  }
  const Vector6 s = X.act_motion(d.S[u(i)].col(c));
  out.template head<3>() = s.head<3>();
  out.template tail<3>() = s.tail<3>();
}

// S_i * x for the joint's nv columns.
inline Vector6 motion(const Joint& j, const Matrix6& S, ConstRefVector x) {
  if (j.nv == 1) return S.col(0) * x[j.idx_v];
  return x.segment<6>(j.idx_v);
}

// Level 0: placements; 1: + velocities; 2: + accelerations. World placements only when asked.
// Moved = false: the placements and velocities are d's already (a forward pass at the same q and
// v), only the accelerations are computed.
// The hot loops read and write spatial vectors by halves (head<3>, tail<3>), never whole: Eigen
// writes a half as 16 + 8 bytes and reads a Vector6 whole as three 16-byte packets, and a load that
// spans two pending stores waits for both to retire (no store forwarding). Whole-vector code here
// cost rnea 2.7 us on iCub, halves 1.7 us (docs/benchmarks.md). Flattened: GCC 12's inliner left
// Eigen's 3-vector operations as calls in this loop.
template <int Level, bool World = true, bool Moved = true>
[[gnu::flatten]] void fk(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a, const Vector6& a0 = Vector6::Zero()) {
  static_assert(Moved || (Level == 2 && !World), "only the accelerations can reuse a forward pass");
  d.oMi[0] = SE3::identity();
  d.v[0].setZero();
  d.a[0] = a0;
  if constexpr (Moved) joint_sin_cos(m, d, q);
  for (int i = 1; i <= m.nbodies(); ++i) {
    const Joint& j = m.joints[u(i)];
    const int p = j.parent;
    if constexpr (Moved) joint_placement(j, d, q, d.liMi[u(i)]);
    if constexpr (World) d.oMi[u(i)] = d.oMi[u(p)] * d.liMi[u(i)];
    if constexpr (Level >= 1) {
      if (j.type == JointType::revolute) {  // S = [0; axis]
        const Matrix3& R = d.liMi[u(i)].R;
        const Vector3& r = d.liMi[u(i)].p;
        const Vector3 w = j.axis * v[j.idx_v];
        Vector3 vl, va;  // v_i = X v_p + S qd, by halves
        if constexpr (Moved) {
          const Vector3 pl = d.v[u(p)].head<3>(), pa = d.v[u(p)].tail<3>();
          vl.noalias() = R.transpose() * (pl - r.cross(pa));
          va.noalias() = R.transpose() * pa + w;
          d.v[u(i)].head<3>() = vl;
          d.v[u(i)].tail<3>() = va;
        } else {
          vl = d.v[u(i)].head<3>();
          va = d.v[u(i)].tail<3>();
        }
        if constexpr (Level >= 2) {  // a_i = X a_p + S qdd + v_i x S qd
          const Vector3 pl = d.a[u(p)].head<3>(), pa = d.a[u(p)].tail<3>();
          d.a[u(i)].head<3>() = R.transpose() * (pl - r.cross(pa)) + vl.cross(w);
          d.a[u(i)].tail<3>() = R.transpose() * pa + j.axis * a[j.idx_v] + va.cross(w);
        }
        continue;
      }
      const Vector6 vj = motion(j, d.S[u(i)], v);
      if constexpr (Moved) d.v[u(i)] = d.liMi[u(i)].act_inv_motion(d.v[u(p)]) + vj;
      if constexpr (Level >= 2) d.a[u(i)] = d.liMi[u(i)].act_inv_motion(d.a[u(p)]) + motion(j, d.S[u(i)], a) + cross_motion(d.v[u(i)], vj);
    }
  }
}

template <bool Moved = true>
[[gnu::flatten]] const VectorX& rnea_impl(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a,
                                          const std::vector<Vector6>* fext) {
  // Gravity as a base acceleration a_0 = -g, carried through the transforms (so d.a includes it).
  Vector6 a0 = Vector6::Zero();
  a0.head<3>() = -m.gravity;
  fk<2, false, Moved>(m, d, q, v, a, a0);
  for (int i = 1; i <= m.nbodies(); ++i) {  // f_i = I a_i + v_i x* I v_i - fext_i, by halves
    const Inertia& I = m.inertias[u(i)];
    const Vector3 al = d.a[u(i)].head<3>(), aa = d.a[u(i)].tail<3>(), vl = d.v[u(i)].head<3>(), va = d.v[u(i)].tail<3>();
    const Vector3 hl = I.mass * (vl - I.com.cross(va)), ha = I.I * va + I.com.cross(hl);
    Vector3 fl = I.mass * (al - I.com.cross(aa));
    Vector3 fa = I.I * aa + I.com.cross(fl) + va.cross(ha) + vl.cross(hl);
    fl += va.cross(hl);
    if (fext) {
      fl -= (*fext)[u(i)].head<3>();
      fa -= (*fext)[u(i)].tail<3>();
    }
    d.f[u(i)].head<3>() = fl;
    d.f[u(i)].tail<3>() = fa;
  }
  for (int i = m.nbodies(); i >= 1; --i) {
    const Joint& j = m.joints[u(i)];
    if (j.principal_axis >= 0 && j.type == JointType::revolute) d.tau[j.idx_v] = j.axis_sign * d.f[u(i)][3 + j.principal_axis];
    else if (j.type == JointType::revolute) d.tau[j.idx_v] = j.axis.dot(d.f[u(i)].tail<3>());
    else if (j.nv == 1) d.tau[j.idx_v] = d.S[u(i)].col(0).dot(d.f[u(i)]);
    else d.tau.segment<6>(j.idx_v) = d.f[u(i)];
    if (j.parent > 0) {  // f_parent += X f_i, by halves
      const SE3& X = d.liMi[u(i)];
      const Vector3 fl = X.R * d.f[u(i)].head<3>();
      const Vector3 fa = X.R * d.f[u(i)].tail<3>() + X.p.cross(fl);
      d.f[u(j.parent)].head<3>() += fl;
      d.f[u(j.parent)].tail<3>() += fa;
    }
  }
  return d.tau;
}

}  // namespace

void forward_kinematics(const Model& m, Data& d, ConstRefVector q) { fk<0>(m, d, q, q, q); }
void forward_kinematics(const Model& m, Data& d, ConstRefVector q, ConstRefVector v) { fk<1>(m, d, q, v, v); }
void forward_kinematics(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a) { fk<2>(m, d, q, v, a); }

const VectorX& rnea(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a) { return rnea_impl(m, d, q, v, a, nullptr); }
const VectorX& rnea_at_kinematics(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a) {
  return rnea_impl<false>(m, d, q, v, a, nullptr);
}
const VectorX& rnea(const Model& m, Data& d, ConstRefVector q, ConstRefVector v, ConstRefVector a, const std::vector<Vector6>& fext) {
  return rnea_impl(m, d, q, v, a, &fext);
}

const VectorX& nonlinear_effects(const Model& m, Data& d, ConstRefVector q, ConstRefVector v) {
  d.nle = rnea(m, d, q, v, d.zero);
  return d.nle;
}

const VectorX& gravity_torques(const Model& m, Data& d, ConstRefVector q) {
  d.g = rnea(m, d, q, d.zero, d.zero);
  return d.g;
}

// Composite inertias and motion subspaces in world axes, so that each entry M(j, i) for an ancestor
// j of i is one dot product S_j . (Ycrb_i S_i).
const MatrixX& crba(const Model& m, Data& d, ConstRefVector q) {
  fk<0>(m, d, q, q, q);
  for (int i = 1; i <= m.nbodies(); ++i) {
    d.Ycrb[u(i)].assign(m.inertias[u(i)], d.oMi[u(i)]);
    const Joint& j = m.joints[u(i)];
    for (int c = 0; c < j.nv; ++c) world_subspace(j, d, i, c, d.J.col(j.idx_v + c));
  }
  for (int i = m.nbodies(); i >= 1; --i)
    if (m.parents[u(i)] > 0) d.Ycrb[u(m.parents[u(i)])] += d.Ycrb[u(i)];
  const int n = m.nv;
  double* M = d.M.data();
  const double* S = d.J.data();  // world-axes motion subspaces, 6 per column
  const int* parent = m.parents.data();
  const int* idx = m.idx_vs.data();
  const int* nv = m.nvs.data();
  for (int i = 1; i <= m.nbodies(); ++i) {
    for (int c = 0; c < nv[i]; ++c) {
      const int col = idx[i] + c;
      // F = Ycrb_i S_col, and each entry a dot product, by halves (see fk)
      const InertiaO& Y = d.Ycrb[u(i)];
      const Eigen::Map<const Vector3> sl(S + 6 * col), sa(S + 6 * col + 3);
      const Vector3 Fl = Y.mass * sl - Y.h.cross(sa), Fa = Y.Io * sa + Y.h.cross(sl);
      for (int k = i; k > 0; k = parent[k]) {  // this body's own columns up to c, then every ancestor's
        const int last = idx[k] + (k == i ? c : nv[k] - 1);
        for (int r = idx[k]; r <= last; ++r) {
          const double x = Eigen::Map<const Vector3>(S + 6 * r).dot(Fl) + Eigen::Map<const Vector3>(S + 6 * r + 3).dot(Fa);
          M[r + col * n] = x;
          M[col + r * n] = x;
        }
      }
    }
  }
  return d.M;
}

SE3 frame_placement(const Model& m, const Data& d, int frame) {
  const Frame& f = m.frames[u(frame)];
  return d.oMi[u(f.body)] * f.placement;
}

const Matrix6X& frame_jacobian(const Model& m, Data& d, int frame, ReferenceFrame rf) {
  const Frame& fr = m.frames[u(frame)];
  const SE3 oMf = d.oMi[u(fr.body)] * fr.placement;
  d.J.setZero();
  for (int k = fr.body; k > 0; k = m.joints[u(k)].parent) {
    const Joint& j = m.joints[u(k)];
    for (int c = 0; c < j.nv; ++c) {
      Vector6 s0;  // world axes, at the world origin
      world_subspace(j, d, k, c, s0);
      auto col = d.J.col(j.idx_v + c);
      switch (rf) {
        case ReferenceFrame::world:  // by halves (see fk)
          col.head<3>() = s0.head<3>();
          col.tail<3>() = s0.tail<3>();
          break;
        case ReferenceFrame::local_world_aligned:
          col.head<3>() = s0.head<3>() + s0.tail<3>().cross(oMf.p);
          col.tail<3>() = s0.tail<3>();
          break;
        case ReferenceFrame::local: col = oMf.act_inv_motion(s0); break;
      }
    }
  }
  return d.J;
}

Vector6 frame_classical_acceleration(const Model& m, const Data& d, int frame, ReferenceFrame rf) {
  const Frame& fr = m.frames[u(frame)];
  const Vector6 vf = fr.placement.act_inv_motion(d.v[u(fr.body)]);
  const Vector6 af = fr.placement.act_inv_motion(d.a[u(fr.body)]);
  Vector6 r;
  r.head<3>() = af.head<3>() + vf.tail<3>().cross(vf.head<3>());
  r.tail<3>() = af.tail<3>();
  if (rf == ReferenceFrame::local) return r;
  const Matrix3 R = (d.oMi[u(fr.body)] * fr.placement).R;
  if (rf == ReferenceFrame::local_world_aligned) {
    r.head<3>() = R * r.head<3>();
    r.tail<3>() = R * r.tail<3>();
    return r;
  }
  return d.oMi[u(fr.body)].act_motion(d.a[u(fr.body)]);  // world: spatial acceleration
}

void require_transmitted_wrench(const Model& m, int frame) {
  const Frame& fr = m.frames[u(frame)];
  if (fr.cut >= 0) return;
  throw ModelError("frame '" + fr.name + "': no wrench crosses it (" +
                   (fr.body == 0 ? "it is welded to the world" : "a massless leaf on the moving link '" + m.body_names[u(fr.body)] + "'") +
                   "); name an F/T sensor's cut, a frame welded to it, or a moving link");
}

Vector6 frame_transmitted_wrench(const Model& m, const Data& d, int frame) {
  const Frame& fr = m.frames[u(frame)];
  if (fr.cut < 0) require_transmitted_wrench(m, frame);  // throws
  if (fr.kind == FrameKind::body) return d.f[u(fr.body)];
  // Newton-Euler of the distal part of the body beyond the cut (d.a includes gravity), plus what
  // its child bodies draw through their joints, all in the body frame; then in this frame.
  const Frame& cut = m.frames[u(fr.cut)];
  const Vector6& v = d.v[u(fr.body)];
  Vector6 w = cut.distal.apply(d.a[u(fr.body)]) + cross_force(v, cut.distal.apply(v));
  for (int c : cut.distal_bodies) w += d.liMi[u(c)].act_force(d.f[u(c)]);
  return fr.placement.act_inv_force(w);
}

const Vector3& center_of_mass(const Model& m, Data& d) {
  d.oMi[0] = SE3::identity();
  for (int i = m.nbodies(); i >= 0; --i) {
    d.subtree_mass[u(i)] = m.inertias[u(i)].mass;
    d.subtree_moment[u(i)] = m.inertias[u(i)].mass * d.oMi[u(i)].act(m.inertias[u(i)].com);
  }
  for (int i = m.nbodies(); i >= 1; --i) {
    const int p = m.joints[u(i)].parent;
    d.subtree_mass[u(p)] += d.subtree_mass[u(i)];
    d.subtree_moment[u(p)] += d.subtree_moment[u(i)];
  }
  d.com = d.subtree_mass[0] > 0 ? Vector3(d.subtree_moment[0] / d.subtree_mass[0]) : Vector3::Zero();
  return d.com;
}

const Matrix3X& com_jacobian(const Model& m, Data& d) {
  center_of_mass(m, d);
  const double inv_total = 1.0 / d.subtree_mass[0];
  for (int k = 1; k <= m.nbodies(); ++k) {
    const Joint& j = m.joints[u(k)];
    if (j.type == JointType::revolute) {  // S = [p x w; w]: (m_k p x w + w x h_k) / m = w x (h_k - m_k p) / m
      const SE3& X = d.oMi[u(k)];
      d.Jcom.col(j.idx_v) = world_axis(j, X).cross(d.subtree_moment[u(k)] - d.subtree_mass[u(k)] * X.p) * inv_total;
      continue;
    }
    for (int c = 0; c < j.nv; ++c) {
      Vector6 s0;
      world_subspace(j, d, k, c, s0);
      d.Jcom.col(j.idx_v + c) = (d.subtree_mass[u(k)] * s0.head<3>() + s0.tail<3>().cross(d.subtree_moment[u(k)])) * inv_total;
    }
  }
  return d.Jcom;
}

}  // namespace skinwbc::model
