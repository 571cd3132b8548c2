// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The complete state of the plant simulator: everything Plant::Reset needs to restart a run
// exactly. Conventions as in model/model.hpp (q = [p_WB, quat xyzw, joints], v = [v_B, omega_B,
// joint rates] for a floating base; q = joints for a fixed base).
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

struct PlantState {
  double t = 0.0;      ///< simulated time [s]
  VectorX q;           ///< link-side configuration (nq)
  VectorX v;           ///< link-side velocity (nv)
  VectorX theta;       ///< motor positions, link side (n), eq. (1)
  VectorX dtheta;      ///< motor rates (n)
  VectorX friction_z;  ///< LuGre bristle deflection (n) [rad]; 0 for the other models
  VectorX slip;  ///< stick/slip mode per motor (n): 0 stuck, +1 / -1 slipping in that direction
  VectorX u;     ///< motor torque applied in the last control period (after saturation) (n)

  // Free-floating target body (PlantOptions::target); unused if it is disabled.
  Vector3 target_position_W = Vector3::Zero();          ///< COM position [m]
  Quaternion target_attitude = Quaternion::Identity();  ///< R_WT
  Vector6 target_twist = Vector6::Zero();               ///< [v_T; omega_T] in target body axes
};

}  // namespace orbitank
