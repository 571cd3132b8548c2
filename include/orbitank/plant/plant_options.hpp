// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Configuration of the plant simulator (plant/plant.hpp). Every field has a default, so
// `PlantOptions{}` is the nominal plant: 4 kHz control, RK4 at 8 kHz, friction from the robot's
// YAML, ideal sensors, no contact, no attitude control. Plant's constructor validates the options
// against the robot and throws ConfigError naming the offending field.
// Frames: W world; wrenches are [force; torque] (torque about the frame origin), world axes.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"

namespace orbitank {

/// Which motor friction law tau_f of eq. (1) the plant uses (docs/plant.md, "Friction").
enum class FrictionModel {
  kFromRobot,  ///< each drive's FrictionParams::kind (kStribeck -> kStickSlip, kLuGre -> kLuGre)
  kStickSlip,  ///< Coulomb + viscous + Stribeck with a stick/slip switch: holds at rest below breakaway
  kLuGre,      ///< LuGre bristle model (state friction_z), parameters from FrictionParams
  kSmooth,     ///< tanh-regularized Coulomb + viscous + Stribeck; creeps under load (comparison only)
};
constexpr EnumTable<FrictionModel, 4> EnumNamesOf(FrictionModel) {
  return {{{"from_robot", FrictionModel::kFromRobot},
           {"stick_slip", FrictionModel::kStickSlip},
           {"lugre", FrictionModel::kLuGre},
           {"smooth", FrictionModel::kSmooth}}};
}

/// Time profile of a scripted external wrench.
enum class WrenchProfile {
  kStep,   ///< wrench for t >= start (duration ignored)
  kPulse,  ///< wrench for start <= t < start + duration, zero otherwise
  kRamp,   ///< rises linearly from 0 at start to the full wrench at start + duration, then held
};
constexpr EnumTable<WrenchProfile, 3> EnumNamesOf(WrenchProfile) {
  return {{{"step", WrenchProfile::kStep}, {"pulse", WrenchProfile::kPulse},
           {"ramp", WrenchProfile::kRamp}}};
}

/// A scripted external wrench acting on a named frame of the robot (the F_ext of eq. (2)).
struct ExternalWrenchScript {
  std::string frame;                  ///< frame name (Model::frames), e.g. the TCP
  WrenchProfile kind = WrenchProfile::kPulse;
  double start = 0.0;                 ///< [s]
  double duration = 0.0;              ///< [s] (pulse length / ramp rise time)
  Vector6 wrench = Vector6::Zero();   ///< [force; torque about the frame origin], world axes [N, Nm]
};

/// A compliant wall (half space) touched by one point of the robot: the origin of `frame`.
/// Penetration d = (point - p_W) . (-n_W) > 0 gives the normal force max(0, k d + c s(d) d_dot)
/// along n_W, s(d) = min(1, d / damping_depth), plus regularized Coulomb friction mu * F_n
/// opposing the tangential slip velocity.
struct WallContact {
  std::string frame;                      ///< robot frame whose origin touches the wall (usually the TCP)
  Vector3 point_W = Vector3::Zero();      ///< a point on the wall surface [m]
  Vector3 normal_W = Vector3::UnitX();    ///< outward unit normal (points from the wall into free space)
  double stiffness = 1e4;                 ///< k [N/m]
  double damping = 100.0;                 ///< c [N s/m]
  double friction = 0.0;                  ///< mu [-]
  double slip_velocity = 1e-3;            ///< regularization of the friction direction [m/s]
  double damping_depth = 1e-3;            ///< damping ramps in over this penetration [m] (continuous force)
};

/// A free-floating rigid target (e.g. a client satellite) with a spherical contact surface centred
/// at its centre of mass, integrated together with the robot. The robot touches it with the origin
/// of `frame` (a sphere of radius tool_radius around that point).
struct TargetBody {
  bool enabled = false;
  std::string frame;                      ///< robot frame that touches the target (usually the TCP)
  double mass = 50.0;                     ///< [kg]
  Matrix3 inertia = Matrix3::Identity() * 5.0;  ///< about the COM, body axes [kg m^2]
  Vector3 position_W = Vector3(2.0, 0.0, 1.0);  ///< initial COM position [m]
  Quaternion attitude = Quaternion::Identity();  ///< initial attitude R_WT
  Vector6 twist = Vector6::Zero();        ///< initial [v_T; omega_T] in target body axes
  double radius = 0.3;                    ///< contact sphere radius [m]
  double tool_radius = 0.0;               ///< radius of the robot's contact point [m]
  double stiffness = 1e4;                 ///< [N/m]
  double damping = 100.0;                 ///< [N s/m]
  double friction = 0.0;                  ///< mu [-]
  double slip_velocity = 1e-3;            ///< [m/s]
  double damping_depth = 1e-3;            ///< [m], as WallContact::damping_depth
};

/// Optional base attitude control ("actively compensated by satellite", assumption P.4):
/// reaction-wheel-like body torque tau_B = sat(-kp * log(R_ref^T R_WB) - kd * omega_B),
/// evaluated once per control tick and held (zero-order hold). Wheels are not modelled: the torque
/// changes the momentum of robot + base, and its work is logged as base_control_work.
struct BaseAttitudeControlOptions {
  bool enabled = false;
  double kp = 2000.0;                          ///< [Nm/rad]
  double kd = 4000.0;                          ///< [Nm s/rad]
  Vector3 max_torque = Vector3::Constant(0.5); ///< per body axis [Nm] (wheel torque limit)
  bool use_initial_attitude = true;            ///< reference = base attitude at Reset
  Quaternion reference = Quaternion::Identity();  ///< used when use_initial_attitude is false
};

/// Noise / quantization of one sensor channel (applied per component).
struct SensorChannel {
  double noise_stddev = 0.0;  ///< white Gaussian noise, standard deviation
  double quantum = 0.0;       ///< quantization step (0 = none): round(x / quantum) * quantum
};

/// What the controller sees (control/measurement.hpp). Ideal by default.
struct SensorOptions {
  std::uint64_t seed = 42;          ///< seed of the noise generator (reproducible runs)
  int delay_ticks = 0;              ///< every channel is delayed by this many control ticks
  SensorChannel theta;              ///< motor encoder [rad]
  SensorChannel dtheta;             ///< motor rate [rad/s]
  SensorChannel tau;                ///< joint torque sensor [Nm]
  SensorChannel dtau;               ///< torque rate [Nm/s]
  SensorChannel base_position;      ///< navigation position [m]
  SensorChannel base_attitude;      ///< navigation attitude: small rotation noise [rad]
  SensorChannel base_linear_velocity;   ///< [m/s], base axes
  SensorChannel base_angular_velocity;  ///< [rad/s], base axes
  bool wrist_ft = true;             ///< report the F/T sensor if the robot has one (Robot::ft_sensor_frame)
  SensorChannel ft_force;           ///< [N]
  SensorChannel ft_torque;          ///< [Nm]
};

/// Multiplicative perturbation of the plant's parameters relative to the robot description, for
/// robustness studies (the controller keeps the nominal robot). 1 = nominal.
struct PlantPerturbation {
  double link_mass_scale = 1.0;      ///< masses and inertias of the arm links (bodies 1..)
  double base_mass_scale = 1.0;      ///< mass and inertia of the base body
  double stiffness_scale = 1.0;      ///< joint stiffness K
  double motor_inertia_scale = 1.0;  ///< motor inertia B
  double friction_scale = 1.0;       ///< Coulomb, stiction and viscous friction
  double damping_scale = 1.0;        ///< joint damping D_j
};

struct PlantOptions {
  // --- timing --------------------------------------------------------------------------------
  double control_rate = 4000.0;  ///< [Hz]; Step advances 1 / control_rate
  int substeps = 2;              ///< RK4 steps per control period (2 -> 8 kHz)

  // --- drive physics ---------------------------------------------------------------------------
  bool friction = true;                          ///< motor friction tau_f of eq. (1)
  FrictionModel friction_model = FrictionModel::kFromRobot;
  double smooth_friction_velocity = 1e-3;        ///< v_eps of tanh(v / v_eps) for kSmooth [rad/s]
  bool joint_damping = true;                     ///< D_j (dtheta - dq) in eq. (3), from the drives
  bool torque_saturation = true;                 ///< |u| <= JointDrive::max_motor_torque
  bool torque_rate_limit = true;                 ///< |du/dt| <= JointDrive::max_torque_rate

  // --- base ----------------------------------------------------------------------------------
  BaseAttitudeControlOptions base_attitude_control;

  // --- environment ---------------------------------------------------------------------------
  std::vector<ExternalWrenchScript> wrenches;
  std::vector<WallContact> walls;
  TargetBody target;

  // --- sensors -------------------------------------------------------------------------------
  SensorOptions sensors;

  // --- robustness ----------------------------------------------------------------------------
  PlantPerturbation perturbation;

  // --- divergence detection ------------------------------------------------------------------
  double max_speed = 1e3;        ///< any |v|, |dtheta| above this [rad/s or m/s] = diverged
  double max_deflection = 1.0;   ///< any |theta - q| above this [rad] = diverged
};

}  // namespace orbitank
