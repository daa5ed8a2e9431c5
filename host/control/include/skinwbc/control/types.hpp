// Fixed maximum sizes for the controllers: nothing allocates once built.
#pragma once
#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "skinwbc/model/model.hpp"

namespace skinwbc::control {

inline constexpr int kMaxDofs = 96;    // nv: a humanoid with hands and eyes
inline constexpr int kMaxTaskDim = 6;  // rows of one priority level (posture aside)

using model::Matrix3;
using model::Vector3;
using model::Vector6;
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDofs, 1>;
using DofMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDofs, kMaxDofs>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskDim, 1>;
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxTaskDim>;
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxDofs>;

// Every task and controller refuses a model beyond the caps above.
inline void require_dofs(const model::Model& m, const char* who) {
  if (m.nv > kMaxDofs)
    throw std::invalid_argument(m.name + ": " + who + ": " + std::to_string(m.nv) + " DoFs, more than the controllers' " + std::to_string(kMaxDofs));
}

// The damping of the pseudoinverses (§5.6.2); none on the projectors.
inline constexpr double kDamping = 5e-3;

}  // namespace skinwbc::control
