// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The desired motion of the TCP a task-space controller follows (world frame).
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

/// Desired TCP motion, world axes: pose X_WD, twist [v; omega], acceleration [a; alpha].
struct CartesianReference {
  Isometry3 X_WD = Isometry3::Identity();
  Vector6 V_D = Vector6::Zero();
  Vector6 A_D = Vector6::Zero();
};

}  // namespace orbitank
