// The approximately minimum-jerk reference generator of Pattacini et al. 2010 (§5.6.2): a 3rd-order
// linear system from the desired x_d(t) to x_r, ẋ_r, ẍ_r. We place a triple real pole at
// p = 5.35 / T, so that a step reaches half-way at T/2 as the minimum-jerk profile of duration T
// does; integrated exactly (zero-order hold on x_d) per step.
#pragma once
#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

namespace skinwbc::control {

template <int N>
class MinJerkFilter {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  MinJerkFilter(double trajectory_time, double dt) { configure(trajectory_time, dt); }

  void configure(double T, double dt) {
    const double p = 5.35 / T;
    Eigen::Matrix<double, 4, 4> F = Eigen::Matrix<double, 4, 4>::Zero();  // [x, ẋ, ẍ, u]
    F(0, 1) = 1;
    F(1, 2) = 1;
    F(2, 0) = -p * p * p;
    F(2, 1) = -3 * p * p;
    F(2, 2) = -3 * p;
    F(2, 3) = p * p * p;
    Phi_ = (F * dt).exp();
  }
  void reset(const Vec& x) { x_ = x, v_.setZero(), a_.setZero(); }
  // One step towards the desired x_d.
  void step(const Vec& xd) {
    for (int i = 0; i < N; ++i) {
      const Eigen::Vector4d s(x_[i], v_[i], a_[i], xd[i]);
      const Eigen::Vector4d n = Phi_ * s;
      x_[i] = n[0], v_[i] = n[1], a_[i] = n[2];
    }
  }
  const Vec& x() const { return x_; }
  const Vec& v() const { return v_; }
  const Vec& a() const { return a_; }

 private:
  Eigen::Matrix<double, 4, 4> Phi_;
  Vec x_ = Vec::Zero(), v_ = Vec::Zero(), a_ = Vec::Zero();
};

}  // namespace skinwbc::control
