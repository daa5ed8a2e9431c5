// Fixed maximum sizes for the controllers: nothing allocates once built.
#pragma once
#include <Eigen/Core>

#include "skinwbc/model/model.hpp"

namespace skinwbc::control {

inline constexpr int kMaxDofs = 32;    // nv
inline constexpr int kMaxTaskDim = 6;  // rows of one priority level (posture aside)

using model::Matrix3;
using model::Vector3;
using model::Vector6;
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDofs, 1>;
using DofMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDofs, kMaxDofs>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskDim, 1>;
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxTaskDim>;
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxDofs>;

// The damping of the pseudoinverses (§5.6.2); none on the projectors.
inline constexpr double kDamping = 5e-3;

}  // namespace skinwbc::control
