// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Configuration of the plant simulator (plant/plant.hpp). Every field has a default, so
// `PlantOptions{}` is the nominal plant: 4 kHz control, the multirate step with 7 substeps
// (28 kHz for the stiff part, docs/plant.md "Integrator"), friction from the robot's
// YAML, ideal sensors, no contact, no attitude control. Each struct lists its keys once in Visit
// and checks its values once in Validate (common/param_visitor.hpp); Plant's constructor calls
// PlantOptions::Validate against the robot and throws ConfigError naming the key path.
// Frames: W world; wrenches are [force; torque] (torque about the frame origin), world axes.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

/// Which motor friction law tau_f of eq. (1) the plant uses (docs/plant.md, "Friction").
enum class FrictionModel {
  kFromRobot,  ///< each drive's FrictionParams::kind (kStribeck -> kStickSlip, kLuGre -> kLuGre)
  kStickSlip,  ///< Coulomb + viscous + Stribeck with a stick/slip switch: holds at rest below
               ///< breakaway
  kLuGre,      ///< LuGre bristle model (state friction_z), parameters from FrictionParams
  kSmooth,  ///< tanh-regularized Coulomb + viscous + Stribeck; creeps under load (comparison only)
};
constexpr EnumTable<FrictionModel, 4> EnumNamesOf(FrictionModel) {
  return {{{"from_robot", FrictionModel::kFromRobot},
           {"stick_slip", FrictionModel::kStickSlip},
           {"lugre", FrictionModel::kLuGre},
           {"smooth", FrictionModel::kSmooth}}};
}

/// How the plant integrates a control period (docs/plant.md, "Integrator").
enum class PlantIntegrator {
  kMultirate,  ///< RK4 substeps of the cheap stiff part; M_s^-1 and the bias at 3 nodes per period
  kRk4,        ///< RK4 substeps of the whole system (a full forward dynamics per stage)
};
constexpr EnumTable<PlantIntegrator, 2> EnumNamesOf(PlantIntegrator) {
  return {{{"multirate", PlantIntegrator::kMultirate}, {"rk4", PlantIntegrator::kRk4}}};
}

/// Time profile of a scripted external wrench.
enum class WrenchProfile {
  kStep,   ///< wrench for t >= start (duration ignored)
  kPulse,  ///< wrench for start <= t < start + duration, zero otherwise
  kRamp,   ///< rises linearly from 0 at start to the full wrench at start + duration, then held
};
constexpr EnumTable<WrenchProfile, 3> EnumNamesOf(WrenchProfile) {
  return {{{"step", WrenchProfile::kStep},
           {"pulse", WrenchProfile::kPulse},
           {"ramp", WrenchProfile::kRamp}}};
}

/// Where the point of a wall and the position of the target are given: in world coordinates, or
/// as offsets (world axes) from the origin of the contact frame with the robot at rest in its home
/// pose (Robot::q_home, base at the origin), so a contact can be placed without knowing where the
/// robot's tool starts.
enum class ContactAnchor { kWorld, kFrameStart };
constexpr EnumTable<ContactAnchor, 2> EnumNamesOf(ContactAnchor) {
  return {{{"world", ContactAnchor::kWorld}, {"frame_start", ContactAnchor::kFrameStart}}};
}

/// A scripted external wrench acting on a named frame of the robot (the F_ext of eq. (2)).
struct ExternalWrenchScript {
  std::string frame;  ///< frame name (Model::frames); empty: the robot's TCP
  WrenchProfile kind = WrenchProfile::kPulse;
  double start = 0.0;                ///< [s]
  double duration = 0.0;             ///< [s] (pulse length / ramp rise time)
  Vector6 wrench = Vector6::Zero();  ///< [force; torque about the frame origin], world axes [N, Nm]

  void Visit(ParamVisitor& v) {
    v("frame", frame, "", "robot frame the wrench acts on; empty = the TCP");
    v("kind", kind, "", "step, pulse or ramp");
    v("start", start, "s", "time the wrench starts");
    v("duration", duration, "s", "pulse length / ramp rise time");
    v("wrench", wrench, "N, Nm", "[force; torque about the frame origin], world axes");
  }
  /// ctx.has_frame (if set) must know frame.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// The one default of the contact law of walls and the target (k [N/m], c [N s/m]).
inline constexpr double kDefaultContactStiffness = 2000.0;
inline constexpr double kDefaultContactDamping = 50.0;

/// The compliant contact law of walls and the target (docs/plant.md, "Contact"; the force in
/// plant/contact.hpp): normal force max(0, k d + c s(d) d_dot), s(d) = min(1, d / damping_depth),
/// plus regularized Coulomb friction mu F_n opposing the tangential slip velocity. Visited inline:
/// its keys stand beside the wall's and the target's own.
struct ContactLaw {
  double stiffness = kDefaultContactStiffness;  ///< k [N/m]
  double damping = kDefaultContactDamping;      ///< c [N s/m]
  double friction = 0.0;                        ///< mu [-]
  double slip_velocity = 1e-3;                  ///< regularization of the friction direction [m/s]
  double damping_depth = 1e-3;  ///< damping ramps in over this penetration [m] (continuous force)

  void Visit(ParamVisitor& v) {
    v("stiffness", stiffness, "N/m", "contact stiffness k");
    v("damping", damping, "N s/m", "contact damping c");
    v("friction", friction, "", "Coulomb friction coefficient mu");
    v("slip_velocity", slip_velocity, "m/s", "regularization of the friction direction");
    v("damping_depth", damping_depth, "m", "damping ramps in over this penetration");
  }
  /// k, c, mu >= 0, slip_velocity > 0, damping_depth >= 0.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// A compliant wall (half space) touched by one point of the robot: the origin of `frame`.
/// Penetration d = (point - p_W) . (-n_W) > 0 gives the force of the contact law along n_W.
struct WallContact {
  std::string frame;  ///< robot frame whose origin touches the wall; empty: the TCP
  ContactAnchor anchor = ContactAnchor::kWorld;  ///< how point_W is given
  Vector3 point_W = Vector3::Zero();  ///< a point on the wall surface [m] (world after Plant)
  Vector3 normal_W =
      Vector3::UnitX();  ///< outward unit normal (points from the wall into free space)
  ContactLaw law;

  void Visit(ParamVisitor& v) {
    v("frame", frame, "", "robot frame whose origin touches the wall; empty = the TCP");
    v("anchor", anchor, "",
      "point in world coordinates, or frame_start: offset from the frame's start position");
    v("point", point_W, "m", "a point on the wall surface (world axes, see anchor)");
    v("normal", normal_W, "", "outward unit normal, world (normalized by the plant)");
    law.Visit(v);
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// A free-floating rigid target (e.g. a client satellite) with a spherical contact surface centred
/// at its centre of mass, integrated together with the robot. The robot touches it with the origin
/// of `frame` (a sphere of radius tool_radius around that point).
struct TargetBody {
  bool enabled = false;
  std::string frame;  ///< robot frame that touches the target; empty: the TCP
  ContactAnchor anchor = ContactAnchor::kWorld;  ///< how position_W is given
  double mass = 50.0;                            ///< [kg]
  Matrix3 inertia = Matrix3::Identity() * 5.0;   ///< about the COM, body axes [kg m^2]
  Vector3 position_W = Vector3(2.0, 0.0, 1.0);   ///< initial COM position [m] (see anchor)
  Quaternion attitude = Quaternion::Identity();  ///< initial attitude R_WT
  Vector6 twist = Vector6::Zero();               ///< initial [v_T; omega_T] in target body axes
  double radius = 0.3;                           ///< contact sphere radius [m]
  double tool_radius = 0.0;                      ///< radius of the robot's contact point [m]
  ContactLaw law;                                ///< as a wall's

  void Visit(ParamVisitor& v) {
    v("enabled", enabled, "", "simulate the floating target");
    v("frame", frame, "", "robot frame that touches the target; empty = the TCP");
    v("anchor", anchor, "",
      "position in world coordinates, or frame_start: offset from the frame's start position");
    v("mass", mass, "kg", "target mass");
    v.Fixed({"inertia", "kg m^2", "inertia about the COM, body axes (column-major 3x3)"},
            inertia.data(), 9);
    v("position", position_W, "m", "initial COM position (world axes, see anchor)");
    v.Fixed({"attitude", "", "initial attitude R_WT as quaternion [x, y, z, w]"},
            attitude.coeffs().data(), 4);
    v("twist", twist, "m/s, rad/s", "initial [v_T; omega_T], target body axes");
    v("radius", radius, "m", "contact sphere radius");
    v("tool_radius", tool_radius, "m", "radius of the robot's contact point");
    law.Visit(v);
  }
  /// Checked only when enabled.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// Optional base attitude control ("actively compensated by satellite", assumption P.4):
/// reaction-wheel-like body torque tau_B = sat(-kp * log(R_ref^T R_WB) - kd * omega_B),
/// evaluated once per control tick and held (zero-order hold). Wheels are not modelled: the torque
/// changes the momentum of robot + base, and its work is logged as base_control_work.
struct BaseAttitudeControlOptions {
  bool enabled = false;
  double kp = 2000.0;                             ///< [Nm/rad]
  double kd = 4000.0;                             ///< [Nm s/rad]
  Vector3 max_torque = Vector3::Constant(0.5);    ///< per body axis [Nm] (wheel torque limit)
  bool use_initial_attitude = true;               ///< reference = base attitude at Reset
  Quaternion reference = Quaternion::Identity();  ///< used when use_initial_attitude is false

  void Visit(ParamVisitor& v) {
    v("enabled", enabled, "", "the satellite actively holds its attitude (P.4)");
    v("kp", kp, "Nm/rad", "attitude control stiffness");
    v("kd", kd, "Nm s/rad", "attitude control damping");
    v("max_torque", max_torque, "Nm", "attitude torque limit per body axis");
    v("use_initial_attitude", use_initial_attitude, "", "reference = base attitude at reset");
    v.Fixed({"reference", "", "reference attitude as quaternion [x, y, z, w]"},
            reference.coeffs().data(), 4);
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// Noise / quantization of one sensor channel (applied per component).
struct SensorChannel {
  double noise_stddev = 0.0;  ///< white Gaussian noise, standard deviation
  double quantum = 0.0;       ///< quantization step (0 = none): round(x / quantum) * quantum

  void Visit(ParamVisitor& v) {
    v("noise_stddev", noise_stddev, "", "white Gaussian noise (std), unit of the channel");
    v("quantum", quantum, "", "quantization step, 0 = none");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// What the controller sees (control/measurement.hpp). Ideal by default.
struct SensorOptions {
  int delay_ticks = 0;                  ///< every channel is delayed by this many control ticks
  SensorChannel theta;                  ///< motor encoder [rad]
  SensorChannel dtheta;                 ///< motor rate [rad/s]
  SensorChannel tau;                    ///< joint torque sensor [Nm]
  SensorChannel dtau;                   ///< torque rate [Nm/s]
  SensorChannel base_position;          ///< navigation position [m]
  SensorChannel base_attitude;          ///< navigation attitude: small rotation noise [rad]
  SensorChannel base_linear_velocity;   ///< [m/s], base axes
  SensorChannel base_angular_velocity;  ///< [rad/s], base axes
  bool wrist_ft = true;     ///< report the F/T sensor if the robot has one (Robot::ft_sensor_frame)
  SensorChannel ft_force;   ///< [N]
  SensorChannel ft_torque;  ///< [Nm]

  void Visit(ParamVisitor& v) {
    v("delay_ticks", delay_ticks, "ticks", "measurement delay in control ticks");
    v("theta", theta, "rad", "motor encoder");
    v("dtheta", dtheta, "rad/s", "motor rate");
    v("tau", tau, "Nm", "joint torque sensor");
    v("dtau", dtau, "Nm/s", "joint torque rate");
    v("base_position", base_position, "m", "navigation position");
    v("base_attitude", base_attitude, "rad", "navigation attitude (small rotation)");
    v("base_linear_velocity", base_linear_velocity, "m/s", "navigation velocity, base axes");
    v("base_angular_velocity", base_angular_velocity, "rad/s", "navigation rate, base axes");
    v("wrist_ft", wrist_ft, "", "report the wrist F/T sensor if the robot has one");
    v("ft_force", ft_force, "N", "F/T sensor force");
    v("ft_torque", ft_torque, "Nm", "F/T sensor torque");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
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
  /// Before the scales: every link's mass and inertia, and every drive's stiffness, motor inertia
  /// and friction, times its own factor drawn uniformly from [1 - r, 1 + r] (PlantOptions::seed).
  double random_range = 0.0;

  void Visit(ParamVisitor& v) {
    v("link_mass_scale", link_mass_scale, "", "scale of the arm links' masses and inertias");
    v("base_mass_scale", base_mass_scale, "", "scale of the base's mass and inertia");
    v("stiffness_scale", stiffness_scale, "", "scale of the joint stiffness K");
    v("motor_inertia_scale", motor_inertia_scale, "", "scale of the motor inertia B");
    v("friction_scale", friction_scale, "", "scale of Coulomb, stiction and viscous friction");
    v("damping_scale", damping_scale, "", "scale of the joint damping D_j");
    v("random_range", random_range, "",
      "extra per-link/per-joint factor, uniform in [1-r, 1+r], drawn from the seed");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

struct PlantOptions {
  // --- timing --------------------------------------------------------------------------------
  double control_rate = 4000.0;  ///< [Hz]; Step advances 1 / control_rate
  int substeps = 7;              ///< RK4 steps per control period (7 -> 28 kHz)
  std::uint64_t seed = 42;       ///< seed of the sensor noise and the random perturbation
  /// What the substeps integrate: the stiff part with the rigid-body terms interpolated over the
  /// period (kMultirate, the default) or the whole system (kRk4, the former default with 2
  /// substeps), docs/plant.md "Integrator"
  PlantIntegrator integrator = PlantIntegrator::kMultirate;

  // --- drive physics ---------------------------------------------------------------------------
  bool friction = true;  ///< motor friction tau_f of eq. (1)
  FrictionModel friction_model = FrictionModel::kFromRobot;
  double smooth_friction_velocity = 1e-3;  ///< v_eps of tanh(v / v_eps) for kSmooth [rad/s]
  bool joint_damping = true;               ///< D_j (dtheta - dq) in eq. (3), from the drives
  bool torque_saturation = true;           ///< |u| <= JointDrive::max_motor_torque
  bool torque_rate_limit = true;           ///< |du/dt| <= JointDrive::max_torque_rate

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
  double max_speed = 1e3;       ///< any |v|, |dtheta| above this [rad/s or m/s] = diverged
  double max_deflection = 1.0;  ///< any |theta - q| above this [rad] = diverged

  /// Every key: the timing and the seed (a scenario sets them from its own keys), then the rest.
  void Visit(ParamVisitor& v) {
    v("control_rate", control_rate, "Hz", "control rate; a step advances 1 / control_rate");
    v("substeps", substeps, "", "RK4 steps per control period");
    v("seed", seed, "", "seed of the sensor noise and the random perturbation");
    VisitPhysics(v);
  }
  /// The keys besides timing and seed: what is simulated (the scenario's plant section).
  void VisitPhysics(ParamVisitor& v) {
    v("integrator", integrator, "", "multirate (default) or rk4: whole system per substep");
    v("friction", friction, "", "simulate motor friction (parameters of the robot file)");
    v("friction_model", friction_model, "", "from_robot, stick_slip, lugre or smooth");
    v("smooth_friction_velocity", smooth_friction_velocity, "rad/s", "v_eps of the smooth law");
    v("joint_damping", joint_damping, "", "physical joint damping D_j of the robot file");
    v("torque_saturation", torque_saturation, "", "clip |u| at the drive's max motor torque");
    v("torque_rate_limit", torque_rate_limit, "", "clip du/dt at the drive's max torque rate");
    v("base_attitude_control", base_attitude_control, "", "attitude control of the satellite");
    v("wrenches", wrenches, "", "scripted external wrenches");
    v("walls", walls, "", "compliant walls");
    v("target", target, "", "free-floating target body");
    v("sensors", sensors, "", "what the controller sees");
    v("perturbation", perturbation, "", "plant parameters relative to the robot file");
    v("max_speed", max_speed, "rad/s, m/s", "divergence detection: speed limit");
    v("max_deflection", max_deflection, "rad", "divergence detection: joint deflection limit");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

}  // namespace orbitank
