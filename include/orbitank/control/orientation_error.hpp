// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one pose-error definition used everywhere in orbitank (controllers, tank, IK, metrics).
//
//   e_x = [ p - p_d ; e_o ] in R^6 (world axes), e_o = 2 eps,
//   where (eta, eps) is the unit quaternion of the error rotation R_e = R R_d^T (world axes),
//   taken in the hemisphere eta >= 0 (q and -q are the same rotation; the shorter way round).
//
// Its time derivative is exact:  de_x/dt = A(e) (V - V_d),  A = blockdiag(I_3, T),
//   T(eta, eps) = eta I - [eps x]             (because d eps/dt = 1/2 (eta I - [eps x]) omega_e)
// with V = [p_dot; omega] the TCP twist in world axes and omega_e = omega - omega_d.
//
// A spring on these coordinates, potential U = 1/2 e_x^T K e_x, is applied as the twist-space
// wrench  F = -A^T K e_x  (power F^T (V - V_d) = -dU/dt exactly), which is what the energy tank
// accounts for. For isotropic rotational stiffness k the torque is -2 k eta eps: magnitude
// k sin(angle), stiffness k at small angles ("200 Nm/rad in the small-angle sense", Table 2),
// zero and continuous at 180 deg (no torque flip). The torque A^T K e_x is invariant under the
// sign flip (eta, eps) -> (-eta, -eps), so the hemisphere choice only matters for the potential
// when K couples translation and rotation.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

/// Error of an actual pose X against a desired pose X_d, both in world.
struct PoseError {
  Vector6 e = Vector6::Zero();      ///< e_x = [p - p_d; 2 eps] (5), world axes
  Matrix3 T = Matrix3::Identity();  ///< orientation-rate map T(eta, eps): d(2 eps)/dt = T omega_e
  double eta = 1.0;                 ///< scalar part of the error quaternion, >= 0
  double angle = 0.0;               ///< rotation angle of R_e in [0, pi] [rad]
};

/// Computes e_x (5) and its rate map for X (actual) and X_d (desired).
PoseError ComputePoseError(const Isometry3& X, const Isometry3& X_d);

/// Error quaternion R R_d^T in the hemisphere w >= 0.
Quaternion OrientationErrorQuaternion(const Matrix3& R, const Matrix3& R_d);

/// de_x/dt = A (V - V_d) with A = blockdiag(I, T): applies A to a twist.
Vector6 PoseErrorRate(const PoseError& err, const Vector6& twist_error);

/// Twist-space wrench of a generalized force f on the e_x coordinates: A^T f.
Vector6 PoseErrorWrench(const PoseError& err, const Vector6& f);

}  // namespace orbitank
