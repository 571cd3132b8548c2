// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A robot = rigid multibody Model + what URDF cannot hold: the elastic drives (motor inertia B,
// joint stiffness K, gear, friction), software limits, the base body, TCP and sensor frames.
// Loaded from URDF + YAML sidecar (robot/robot_loader.hpp) or the built-in default.
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

/// Motor friction parameters of one drive, link-side units (eq. (1) tau_f).
struct FrictionParams {
  enum class Kind { kStribeck, kLuGre };
  Kind kind = Kind::kStribeck;
  double coulomb = 0.0;            ///< tau_c [Nm]
  double stiction = 0.0;           ///< tau_s >= tau_c [Nm] (breakaway)
  double viscous = 0.0;            ///< d_v [Nm s/rad]
  double stribeck_velocity = 0.02; ///< v_s [rad/s]
  // LuGre bristle parameters (used when kind == kLuGre).
  double lugre_sigma0 = 1e5;       ///< bristle stiffness [Nm/rad]
  double lugre_sigma1 = 300.0;     ///< bristle damping [Nm s/rad]
};

/// One elastic drive (motor + harmonic drive + torque sensor), all reflected to the link side.
struct JointDrive {
  double gear_ratio = 160.0;        ///< N (informative: theta is already divided by N)
  double stiffness = 1e4;           ///< K [Nm/rad], eq. (3)
  double motor_inertia = 1.0;       ///< B = N^2 J_m [kg m^2], eq. (1)
  double joint_damping = 0.0;       ///< optional physical damping D_j in tau = K(theta-q) + D_j(dtheta-dq)
  FrictionParams friction;
  double max_motor_torque = 1e9;    ///< |u| limit [Nm] (link side)
  double max_torque_rate = 1e12;    ///< |du/dt| limit [Nm/s]
  double soft_velocity_limit = 0.349065850398866;  ///< software limit for trajectories [rad/s] (20 deg/s)
};

/// Everything the plant and controllers need to know about a robot.
struct Robot {
  std::string name;
  std::string source;                ///< where it was loaded from (for messages)
  Model model;
  std::vector<JointDrive> drives;    ///< size model.njoints
  int ft_sensor_frame = -1;          ///< frame of an optional wrist force/torque sensor, -1 if none
  VectorX q_home;                    ///< default initial joint configuration (size njoints)

  // Convenience views of the drive parameters as vectors (size njoints).
  VectorX Stiffness() const;
  VectorX MotorInertia() const;
  VectorX JointDamping() const;
  VectorX GearRatio() const;
  VectorX MaxMotorTorque() const;
  VectorX SoftVelocityLimit() const;
  /// The full configuration (size model.nq) at q_home: base at the origin with identity attitude
  /// (floating base), joints at q_home.
  VectorX HomeConfiguration() const;
};

}  // namespace orbitank
