// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The boundary between plant and controller: what the sensors report (interpretation.md#sensors)
// and what the controller commands. Controllers never see the plant's ground truth.
#include <cstdint>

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
  // Validity flags of a sensor bus that knows a sample is missing (the value is then the last
  // one held); 0 / false = fresh. Bit kStaleBitsPerJoint * j + c for joint j, channel c
  // (StaleChannel).
  std::uint64_t stale_joints = 0;
  bool stale_navigation = false;  ///< X_WB and V_B are held, not new
  bool stale_wrench = false;      ///< F_sensor is held, not new

  enum StaleChannel { kStaleTheta = 0, kStaleDtheta = 1, kStaleTau = 2, kStaleDtau = 3 };
  static constexpr int kStaleBitsPerJoint = 4;
  static constexpr int kMaxFlaggedJoints = 16;  ///< joints the stale bits can name
  static constexpr std::uint64_t StaleBit(int joint, int channel) {
    return std::uint64_t{1} << (kStaleBitsPerJoint * joint + channel);
  }
  bool Stale(int joint, int channel) const {
    return (stale_joints & StaleBit(joint, channel)) != 0;
  }
  /// Any joint channel of joint j flagged stale.
  bool StaleJoint(int joint) const {
    return ((stale_joints >> (kStaleBitsPerJoint * joint)) & 0xF) != 0;
  }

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
