// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The boundary between plant and controller: what the sensors report (interpretation.md#sensors)
// and what the controller commands. Controllers never see the plant's ground truth.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

/// Everything a controller may see at one control tick. Sized once by Resize(n).
struct Measurement {
  double t = 0.0;                          ///< time of the sample [s]
  VectorX theta;                           ///< motor positions, link side (encoder / gear) [rad]
  VectorX dtheta;                          ///< motor rates [rad/s]
  VectorX tau;                             ///< link-side joint torques (strain gauges) [Nm]
  VectorX dtau;                            ///< torque rates [Nm/s]
  Isometry3 X_WB = Isometry3::Identity();  ///< base pose from navigation (world)
  Vector6 V_B = Vector6::Zero();           ///< base twist [v_B; omega_B] in base axes
  bool has_wrench = false;                 ///< wrist force/torque sensor present
  Vector6 F_sensor =
      Vector6::Zero();  ///< wrist wrench [force; torque] in the sensor frame, acting on the robot

  void Resize(int n) {
    theta.setZero(n);
    dtheta.setZero(n);
    tau.setZero(n);
    dtau.setZero(n);
  }
};

/// What a controller outputs: motor torques u of eq. (1), link-side units [Nm].
struct Command {
  VectorX u;
  void Resize(int n) { u.setZero(n); }
};

}  // namespace orbitank
