// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A rigid transform X_AB = (R_AB, p_AB): the pose of frame B in frame A, stored as a 3x3 rotation
// and a 3-vector (12 doubles, contiguous). Cheaper than Eigen::Isometry3d in the inner loops.
// Spatial motion and force vectors are [linear; angular] (docs/notation.md).
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

struct Pose {
  Matrix3 R = Matrix3::Identity();  ///< R_AB: rotation of B's axes in A
  Vector3 p = Vector3::Zero();      ///< p_AB: origin of B in A

  /// X_AC = X_AB * X_BC.
  Pose operator*(const Pose& X_BC) const {
    Pose X_AC;
    X_AC.R.noalias() = R * X_BC.R;
    X_AC.p.noalias() = R * X_BC.p;
    X_AC.p += p;
    return X_AC;
  }
  /// Writes this pose into an Isometry3 (the bottom row of `out` is assumed to be 0 0 0 1).
  void ToIsometry(Isometry3& out) const {
    out.linear() = R;
    out.translation() = p;
  }
  static Pose FromIsometry(const Isometry3& X) {
    Pose out;
    out.R = X.linear();
    out.p = X.translation();
    return out;
  }
};

}  // namespace orbitank
