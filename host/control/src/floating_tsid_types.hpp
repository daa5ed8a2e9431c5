// FloatingTsid's fixed-capacity matrix types, shared by floating_tsid.cpp (q̈* and the ramps) and
// floating_tsid_torques.cpp (τ and the supports' forces, (6.29) and the QP). Private to the library.
#pragma once
#include "skinwbc/control/floating_tsid.hpp"

namespace skinwbc::control::floating_detail {
using Eigen::Dynamic;
using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr int kMaxLevelRows = 12;  // the rows of one priority level
constexpr int kMaxKkt = kMaxContactRows + 6;
using RowsMatrix = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxContactRows, kMaxDofs>;  // stacked contact rows
using RowsVector = Eigen::Matrix<double, Dynamic, 1, 0, kMaxContactRows, 1>;
using RowsSquare = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxContactRows, kMaxContactRows>;
using LevelMatrix = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxLevelRows, kMaxDofs>;
using LevelVector = Eigen::Matrix<double, Dynamic, 1, 0, kMaxLevelRows, 1>;
using LevelSquare = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxLevelRows, kMaxLevelRows>;
using JointRows = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxDofs, kMaxContactRows>;  // (n or 6) x k
using KktMatrix = Eigen::Matrix<double, Dynamic, Dynamic, 0, kMaxKkt, kMaxKkt>;
using KktVector = Eigen::Matrix<double, Dynamic, 1, 0, kMaxKkt, 1>;

}  // namespace skinwbc::control::floating_detail
