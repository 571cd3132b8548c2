// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Short names for the Eigen types used across orbitank.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace orbitank {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Quaternion = Eigen::Quaterniond;
using Isometry3 = Eigen::Isometry3d;

using RefVectorX = Eigen::Ref<VectorX>;
using ConstRefVectorX = const Eigen::Ref<const VectorX>&;
using RefMatrix6X = Eigen::Ref<Matrix6X>;

}  // namespace orbitank
