// Spatial algebra on Eigen fixed-size types. Motion vectors are [linear; angular], force vectors
// [force; torque], both expressed in some frame at its origin (Featherstone, Pinocchio order).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace skinwbc::model {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

inline Matrix3 skew(const Vector3& v) {
  Matrix3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// SO(3)'s log and exp: the rotation vector (angle times axis) of R, and back.
inline Vector3 log3(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
inline Matrix3 exp3(const Vector3& w) {
  const double th = w.norm();
  return th > 0 ? Eigen::AngleAxisd(th, w / th).toRotationMatrix() : Matrix3::Identity();
}

// Placement of a frame B in a frame A: x_A = R x_B + p.
struct SE3 {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();

  static SE3 identity() { return {}; }
  SE3 operator*(const SE3& o) const { return {R * o.R, R * o.p + p}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  Vector3 act(const Vector3& x) const { return R * x + p; }

  // Motion in B -> motion in A.
  Vector6 act_motion(const Vector6& m) const {
    Vector6 r;
    const Vector3 w = R * m.tail<3>();
    r.head<3>() = R * m.head<3>() + p.cross(w);
    r.tail<3>() = w;
    return r;
  }
  // Motion in A -> motion in B.
  Vector6 act_inv_motion(const Vector6& m) const {
    Vector6 r;
    r.head<3>() = R.transpose() * (m.head<3>() - p.cross(m.tail<3>()));
    r.tail<3>() = R.transpose() * m.tail<3>();
    return r;
  }
  // Force in B -> force in A.
  Vector6 act_force(const Vector6& f) const {
    Vector6 r;
    const Vector3 fl = R * f.head<3>();
    r.head<3>() = fl;
    r.tail<3>() = R * f.tail<3>() + p.cross(fl);
    return r;
  }
  // Force in A -> force in B.
  Vector6 act_inv_force(const Vector6& f) const {
    Vector6 r;
    r.head<3>() = R.transpose() * f.head<3>();
    r.tail<3>() = R.transpose() * (f.tail<3>() - p.cross(f.head<3>()));
    return r;
  }
  bool is_approx(const SE3& o, double tol = 1e-12) const { return (R - o.R).cwiseAbs().maxCoeff() <= tol && (p - o.p).cwiseAbs().maxCoeff() <= tol; }
};

// m x n (motion cross motion).
inline Vector6 cross_motion(const Vector6& v, const Vector6& m) {
  Vector6 r;
  r.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  r.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return r;
}
// v x* f (motion cross force).
inline Vector6 cross_force(const Vector6& v, const Vector6& f) {
  Vector6 r;
  r.head<3>() = v.tail<3>().cross(f.head<3>());
  r.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return r;
}

// Rigid-body inertia: mass, centre of mass and rotational inertia about the centre of mass, in the
// body frame.
struct Inertia {
  double mass = 0;
  Vector3 com = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();

  // Momentum of a body moving with v: f = I v.
  Vector6 apply(const Vector6& v) const {
    Vector6 f;
    f.head<3>() = mass * (v.head<3>() - com.cross(v.tail<3>()));
    f.tail<3>() = I * v.tail<3>() + com.cross(f.head<3>());
    return f;
  }
  // The same inertia expressed in the frame in which M places this body's frame.
  Inertia transformed(const SE3& M) const { return {mass, M.act(com), M.R * I * M.R.transpose()}; }
  Inertia operator+(const Inertia& o) const {
    const double m = mass + o.mass;
    if (m <= 0) return {0, Vector3::Zero(), I + o.I};
    const Vector3 c = (mass * com + o.mass * o.com) / m;
    auto shift = [](double mk, const Vector3& d) { return Matrix3(mk * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose())); };
    return {m, c, I + shift(mass, com - c) + o.I + shift(o.mass, o.com - c)};
  }
  Matrix6 matrix() const {
    Matrix6 M;
    const Matrix3 C = skew(com);
    M.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
    M.topRightCorner<3, 3>() = -mass * C;
    M.bottomLeftCorner<3, 3>() = mass * C;
    M.bottomRightCorner<3, 3>() = I - mass * C * C;
    return M;
  }
};

// An inertia about a frame's origin: mass, first moment h = m c, rotational inertia about the
// origin. Composite inertias (crba) add in this form without any shift.
struct InertiaO {
  double mass = 0;
  Vector3 h = Vector3::Zero();
  Matrix3 Io = Matrix3::Zero();

  // `in` (body frame) expressed about the origin of the frame in which M places the body:
  // Io = R I R^T - m [c]x[c]x = R I R^T + m (|c|^2 I - c c^T). Entry by entry, in scalars (crba's
  // hot loop: Eigen's temporaries for R I R^T defeated the store forwarding).
  void assign(const Inertia& in, const SE3& M) {
    const Matrix3& R = M.R;
    const Matrix3& I = in.I;
    double c[3], A[3][3];  // c: the centre of mass in the frame; A = R I
    for (int i = 0; i < 3; ++i) {
      c[i] = R(i, 0) * in.com[0] + R(i, 1) * in.com[1] + R(i, 2) * in.com[2] + M.p[i];
      for (int k = 0; k < 3; ++k) A[i][k] = R(i, 0) * I(0, k) + R(i, 1) * I(1, k) + R(i, 2) * I(2, k);
    }
    const double m = in.mass, mc2 = m * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    mass = m;
    for (int i = 0; i < 3; ++i) {
      h[i] = m * c[i];
      for (int k = i; k < 3; ++k) {
        const double x = A[i][0] * R(k, 0) + A[i][1] * R(k, 1) + A[i][2] * R(k, 2) - m * c[i] * c[k] + (i == k ? mc2 : 0.0);
        Io(i, k) = x;
        Io(k, i) = x;
      }
    }
  }
  Vector6 apply(const Vector6& v) const {
    Vector6 f;
    f.head<3>() = mass * v.head<3>() - h.cross(v.tail<3>());
    f.tail<3>() = Io * v.tail<3>() + h.cross(v.head<3>());
    return f;
  }
  InertiaO& operator+=(const InertiaO& o) {
    mass += o.mass;
    h += o.h;
    Io += o.Io;
    return *this;
  }
};

}  // namespace skinwbc::model
