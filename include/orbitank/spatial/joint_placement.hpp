// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pose of a body in its parent for a 1-DOF joint at position q:
//   revolute:  X_PC = X_PJ * (Rot(axis, q), 0)
//   prismatic: X_PC = X_PJ * (1, axis q)
// The axis is given in the child frame. Axes that are exactly +-x, +-y or +-z (the common case,
// e.g. every iiwa joint turns about z) take a short path: R_PJ * Rz(q) only mixes two columns.
#include <cmath>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/spatial/body_inertia.hpp"
#include "orbitank/spatial/pose.hpp"

namespace orbitank::spatial {

/// Classification of a unit joint axis: 0, 1, 2 = +x, +y, +z; 3, 4, 5 = -x, -y, -z; -1 general.
inline int ClassifyAxis(const Vector3& a) {
  for (int k = 0; k < 3; ++k) {
    if (a[k] == 1.0 && a[(k + 1) % 3] == 0.0 && a[(k + 2) % 3] == 0.0) return k;
    if (a[k] == -1.0 && a[(k + 1) % 3] == 0.0 && a[(k + 2) % 3] == 0.0) return k + 3;
  }
  return -1;
}

/// out = X_PJ * joint motion (see file comment).
inline void JointPlacement(const Pose& X_PJ, JointType type, const Vector3& axis, int axis_kind,
                           double q, Pose& out) {
  if (type == JointType::kPrismatic) {
    out.R = X_PJ.R;
    out.p.noalias() = X_PJ.R * (axis * q);
    out.p += X_PJ.p;
    return;
  }
  out.p = X_PJ.p;
  if (axis_kind >= 0) {
    const int k = axis_kind % 3;
    const double angle = axis_kind >= 3 ? -q : q;
    const double s = std::sin(angle);
    const double c = std::cos(angle);
    // Rot(e_k, angle) maps e_i -> c e_i + s e_j and e_j -> -s e_i + c e_j, (i, j) cyclic after k.
    const int i = (k + 1) % 3;
    const int j = (k + 2) % 3;
    out.R.col(k) = X_PJ.R.col(k);
    out.R.col(i) = c * X_PJ.R.col(i) + s * X_PJ.R.col(j);
    out.R.col(j) = c * X_PJ.R.col(j) - s * X_PJ.R.col(i);
    return;
  }
  // Rodrigues: Rot(a, q) = c 1 + s [a]x + (1 - c) a a^T.
  const double s = std::sin(q);
  const double c = std::cos(q);
  const double t = 1.0 - c;
  Matrix3 Rj;
  Rj << c + t * axis.x() * axis.x(), t * axis.x() * axis.y() - s * axis.z(),
      t * axis.x() * axis.z() + s * axis.y(),  //
      t * axis.x() * axis.y() + s * axis.z(), c + t * axis.y() * axis.y(),
      t * axis.y() * axis.z() - s * axis.x(),  //
      t * axis.x() * axis.z() - s * axis.y(), t * axis.y() * axis.z() + s * axis.x(),
      c + t * axis.z() * axis.z();
  out.R.noalias() = X_PJ.R * Rj;
}

}  // namespace orbitank::spatial
