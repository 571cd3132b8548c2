// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Spatial motion/force operations on [linear; angular] 6-vectors split into 3-vector halves.
// Conventions (Featherstone, "Rigid Body Dynamics Algorithms", ch. 2, reordered to [lin; ang]):
//  - motion vector m = (v, w): v = velocity of the frame origin, w = angular velocity;
//  - force vector  f = (f, n): f = force, n = moment about the frame origin;
//  - X = (R, p) = pose of child frame C in parent frame P.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/spatial/pose.hpp"

namespace orbitank::spatial {

/// Motion vector of the parent expressed in the child frame: ^C m = ^C X_P ^P m.
/// w_C = R^T w_P, v_C = R^T (v_P + w_P x p).
inline void MotionToChild(const Pose& X_PC, const Vector3& v_P, const Vector3& w_P, Vector3& v_C,
                          Vector3& w_C) {
  w_C.noalias() = X_PC.R.transpose() * w_P;
  const Vector3 t = v_P + w_P.cross(X_PC.p);
  v_C.noalias() = X_PC.R.transpose() * t;
}

/// Force vector of the child expressed in the parent frame, accumulated: ^P f += ^P X_C^* ^C f.
/// f_P += R f_C, n_P += R n_C + p x (R f_C).
inline void AddForceToParent(const Pose& X_PC, const Vector3& f_C, const Vector3& n_C, Vector3& f_P,
                             Vector3& n_P) {
  const Vector3 Rf = X_PC.R * f_C;
  f_P += Rf;
  n_P.noalias() += X_PC.R * n_C;
  n_P += X_PC.p.cross(Rf);
}

/// Force vector of the child expressed in the parent frame (no accumulation).
inline void ForceToParent(const Pose& X_PC, const Vector3& f_C, const Vector3& n_C, Vector3& f_P,
                          Vector3& n_P) {
  f_P.noalias() = X_PC.R * f_C;
  n_P.noalias() = X_PC.R * n_C;
  n_P += X_PC.p.cross(f_P);
}

}  // namespace orbitank::spatial
