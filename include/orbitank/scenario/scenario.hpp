// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A scenario: everything one simulated experiment needs (model, plant with its environment,
// sensors and perturbation, controller, trajectory, duration, seed, pass/fail thresholds), as
// plain default-valued structs; the plant section is the plant's own options (PlantOptions). Each
// struct lists its fields once in Visit(), which drives the YAML reader, the YAML writer (fully
// resolved scenario) and the schema listing (`orbitank schema`, docs/scenarios.md), so defaults,
// units and docs live in one place (Drake's Serialize idea).
//
// Units are SI throughout (m, rad, s, N, Nm, J, Hz). Cartesian 6-vectors are [linear; angular].
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"
#include "orbitank/model/model.hpp"
#include "orbitank/plant/fault_injection.hpp"
#include "orbitank/plant/plant_options.hpp"
#include "orbitank/scenario/controller_registry.hpp"
#include "orbitank/scenario/event_config.hpp"

namespace orbitank {

// --- enums (spelled in YAML by the names of EnumNamesOf, common/enum_names.hpp) -----------------

// BaseType (model.hpp) and the plant's enums (plant/plant_options.hpp) are reused.
enum class TrajectoryKind { kHold, kStep, kPointToPoint, kWaypoints };
constexpr EnumTable<TrajectoryKind, 4> EnumNamesOf(TrajectoryKind) {
  return {{{"hold", TrajectoryKind::kHold},
           {"step", TrajectoryKind::kStep},
           {"point_to_point", TrajectoryKind::kPointToPoint},
           {"waypoints", TrajectoryKind::kWaypoints}}};
}
/// Time scaling s(tau) of point-to-point segments: quintic (C2, rest-to-rest) or septic
/// (C3: jerk continuous, zero at both ends). Either one is stretched to respect the limits.
enum class TimeScaling { kQuintic, kSeptic };
constexpr EnumTable<TimeScaling, 2> EnumNamesOf(TimeScaling) {
  return {{{"quintic", TimeScaling::kQuintic}, {"septic", TimeScaling::kSeptic}}};
}
enum class OffsetFrame { kWorld, kTcp };
constexpr EnumTable<OffsetFrame, 2> EnumNamesOf(OffsetFrame) {
  return {{{"world", OffsetFrame::kWorld}, {"tcp", OffsetFrame::kTcp}}};
}
// --- sections ------------------------------------------------------------------------------------

struct ModelConfig {
  std::string builtin = "caesar_like";  ///< built-in robot; ignored when urdf is set
  std::string urdf;                     ///< URDF path (relative to the scenario file)
  std::string yaml;                     ///< YAML sidecar path, required with urdf
  BaseType base = BaseType::kFloating;
  std::vector<double> q_init;  ///< initial joint angles [rad]; empty = robot home pose
  double base_mass = 0.0;      ///< > 0: floating base body mass [kg], inertia scaled with it

  template <class A>
  void Visit(A& a) {
    a("builtin", builtin, "", "built-in robot name (orbitank list); used when urdf is empty");
    a("urdf", urdf, "path", "URDF file, relative to the scenario file; needs yaml too");
    a("yaml", yaml, "path", "YAML sidecar of the URDF (drives, base, TCP)");
    a("base", base, "", "floating (servicer in orbit) or fixed (ground test, gravity)");
    a("q_init", q_init, "rad", "initial joint angles (n values); empty = the robot's home pose");
    a("base_mass", base_mass, "kg",
      "> 0: mass of the floating base body (bus + arm mount), its inertia scaled with it; "
      "0 = the robot file's");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// `plant:` - the simulator: its RK4 rate, and in place every key of the plant's own options
/// (PlantOptions::VisitPhysics, plant/plant_options.hpp): drive physics, base attitude control,
/// walls, target, wrenches, sensors, perturbation, divergence limits. The control rate is
/// controller.rate_hz, the seed the scenario's `seed` (MakePlantOptions).
struct PlantSection {
  double rate_hz = 28000.0;  ///< RK4 substep rate, integer multiple of controller.rate_hz
  double max_omega_h = 0.0;  ///< > 0: raise the RK4 rate until omega_max h <= this
  PlantOptions options;      ///< all else (control_rate, substeps and seed are set by the run)

  void Visit(ParamVisitor& v) {
    v("rate_hz", rate_hz, "Hz", "plant RK4 rate (integer multiple of controller.rate_hz)");
    v("max_omega_h", max_omega_h, "",
      "> 0: raise the RK4 rate until (stiffest elastic mode) x (step) <= this; 0: check only");
    options.VisitPhysics(v);
  }
  /// rate_hz <= 1 MHz, max_omega_h >= 0, then PlantOptions::Validate.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// `controller:` - which controller runs (`type`, a name of the ControllerRegistry), at which
/// rate, and its parameters: the other keys are those of the type's parameter struct (for the
/// default type cascade: CascadeParams::Visit, control/control_cascade.hpp).
class ControllerSection {
 public:
  std::string type = "cascade";  ///< ControllerRegistry name
  double rate_hz = 4000.0;       ///< control rate [Hz]

  ControllerSection();  ///< type cascade with its defaults
  ControllerSection(const ControllerSection& other);
  ControllerSection& operator=(const ControllerSection& other);
  ControllerSection(ControllerSection&&) noexcept = default;
  ControllerSection& operator=(ControllerSection&&) noexcept = default;
  ~ControllerSection();

  ControllerParams& params() { return *params_; }
  const ControllerParams& params() const { return *params_; }
  /// The parameters as struct P; nullptr if the controller is of another type.
  template <class P>
  P* As() {
    auto* p = dynamic_cast<ControllerParamsOf<P>*>(params_.get());
    return p != nullptr ? &p->value : nullptr;
  }
  template <class P>
  const P* As() const {
    const auto* p = dynamic_cast<const ControllerParamsOf<P>*>(params_.get());
    return p != nullptr ? &p->value : nullptr;
  }

  /// type first (a new type starts from its defaults), then rate_hz and the type's keys.
  void Visit(ParamVisitor& v);
  /// rate_hz in [10, 100000] Hz, then the parameters (at the rate, for ctx's robot).
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;

 private:
  std::unique_ptr<ControllerParams> params_;
};

struct WaypointConfig {
  Vector3 position = Vector3::Zero();  ///< offset from the start pose [m]
  Vector3 rotation = Vector3::Zero();  ///< rotation vector from the start orientation [rad]
  double duration = 2.0;               ///< travel time to this waypoint [s] (minimum)
  double hold = 0.0;                   ///< rest time at this waypoint [s]

  template <class A>
  void Visit(A& a) {
    a("position", position, "m", "offset from the start TCP position (frame: trajectory.frame)");
    a("rotation", rotation, "rad", "rotation vector from the start TCP orientation");
    a("duration", duration, "s", "travel time (stretched if a limit requires)");
    a("hold", hold, "s", "rest at the waypoint");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

struct TrajectoryConfig {
  TrajectoryKind kind = TrajectoryKind::kPointToPoint;
  OffsetFrame frame = OffsetFrame::kWorld;
  double start = 0.5;                         ///< start time [s]
  Vector3 position = Vector3(0.0, 0.0, 0.2);  ///< target offset [m]
  Vector3 rotation = Vector3::Zero();         ///< target rotation vector [rad]
  double duration = 4.0;                      ///< point-to-point duration [s] (minimum)
  TimeScaling scaling = TimeScaling::kQuintic;
  std::vector<WaypointConfig> waypoints;
  double max_linear_velocity = 0.1;      ///< software Cartesian limit [m/s]
  double max_angular_velocity = 0.35;    ///< [rad/s]
  double max_linear_acceleration = 0.5;  ///< [m/s^2]
  double max_linear_jerk = 5.0;          ///< [m/s^3]
  double joint_velocity_scale = 1.0;     ///< fraction of the robot's software joint limit used

  template <class A>
  void Visit(A& a) {
    a("kind", kind, "", "hold, step, point_to_point or waypoints");
    a("frame", frame, "", "offsets in world axes or in the start TCP axes");
    a("start", start, "s", "start time of the motion / step");
    a("position", position, "m", "target position offset (step, point_to_point)");
    a("rotation", rotation, "rad", "target rotation vector (step, point_to_point)");
    a("duration", duration, "s", "point-to-point duration (stretched if a limit requires)");
    a("scaling", scaling, "",
      "time scaling: quintic or septic (jerk-continuous); slerp in orientation");
    a("waypoints", waypoints, "", "list of waypoints (kind waypoints)");
    a("max_linear_velocity", max_linear_velocity, "m/s", "software Cartesian velocity limit");
    a("max_angular_velocity", max_angular_velocity, "rad/s", "software angular velocity limit");
    a("max_linear_acceleration", max_linear_acceleration, "m/s^2", "Cartesian acceleration limit");
    a("max_linear_jerk", max_linear_jerk, "m/s^3", "Cartesian jerk limit");
    a("joint_velocity_scale", joint_velocity_scale, "",
      "fraction of the software joint velocity limits (robot file) the plan may use");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// Pass/fail limits; an absent (null) entry is not checked.
struct ThresholdConfig {
  std::optional<double> max_position_error;  ///< [m]
  std::optional<double> min_position_error;  ///< [m] max |p - p_d| must reach it (a failure shown)
  std::optional<double> rms_position_error;  ///< [m]
  std::optional<double> max_orientation_error;    ///< [rad]
  std::optional<double> max_overshoot;            ///< fraction
  std::optional<double> min_overshoot;            ///< fraction
  std::optional<double> max_settling_time;        ///< [s]
  std::optional<double> min_tank_energy;          ///< [J]
  std::optional<double> min_passivity_margin;     ///< [J] (negative tolerance)
  std::optional<double> max_motor_torque;         ///< [Nm]
  std::optional<double> max_torque_jump;          ///< [Nm per control tick]
  std::optional<double> max_torque_ripple;        ///< [Nm RMS above 20 Hz]
  std::optional<double> max_base_attitude_drift;  ///< [rad]
  std::optional<double> min_base_attitude_drift;  ///< [rad] (to show that the base moves)
  std::optional<double> max_contact_force;        ///< [N]
  std::optional<double> min_contact_force;        ///< [N] (to show that contact happened)
  std::optional<double> min_interval_margin;      ///< [J] worst interval, controller's V1
  std::optional<double> min_true_energy_margin;   ///< [J] worst interval, true energy
  std::optional<double> max_true_energy_margin;   ///< [J] ... must fall below (violation shown)
  std::optional<double> max_passivity_margin;    ///< [J] V1's margin must fall below (shown)
  std::optional<double> max_singular_ticks;       ///< control ticks with the singularity floor on
  std::optional<double> max_event_torque_jump;    ///< [Nm per tick] around any timed event
  std::optional<double> max_event_tcp_jump;       ///< [m] change of the TCP error at an event
  bool allow_tank_deficit = false;                ///< a tank deficit does not fail the run
  bool allow_tank_below_epsilon = false;          ///< T < epsilon does not fail the run
  bool allow_joint_limit = false;                 ///< a joint beyond its limit does not fail
  bool allow_unexecutable_motion = false;         ///< run (and report) a motion that cannot be done
  /// The run demonstrates an instability (e.g. beyond a delay margin): its thresholds are the
  /// evidence, joint limits and the tank are not checked, a divergence confirms it, and the
  /// verdict reads "UNSTABLE (expected)", never PASS. A run that stays stable fails.
  bool expect_unstable = false;

  template <class A>
  void Visit(A& a) {
    a("max_position_error", max_position_error, "m", "max |p - p_d|");
    a("min_position_error", min_position_error, "m",
      "max |p - p_d| must reach at least this (evidence of an expected failure)");
    a("rms_position_error", rms_position_error, "m", "RMS |p - p_d|");
    a("max_orientation_error", max_orientation_error, "rad", "max angle of R_d^T R");
    a("max_overshoot", max_overshoot, "", "step overshoot (fraction of the step), upper limit");
    a("min_overshoot", min_overshoot, "", "step overshoot, lower limit");
    a("max_settling_time", max_settling_time, "s", "2 % settling time of the step");
    a("min_tank_energy", min_tank_energy, "J", "lower limit of min_t T(t)");
    a("min_passivity_margin", min_passivity_margin, "J",
      "lower limit of min_t [int e_dot^T F_ext dt - (V1(t) - V1(0))]");
    a("max_motor_torque", max_motor_torque, "Nm", "max |u_i|");
    a("max_torque_jump", max_torque_jump, "Nm", "max |u_i(k) - u_i(k-1)| per control tick");
    a("max_torque_ripple", max_torque_ripple, "Nm", "max_i RMS of tau_i high-passed above 20 Hz");
    a("max_base_attitude_drift", max_base_attitude_drift, "rad", "max base rotation angle");
    a("min_base_attitude_drift", min_base_attitude_drift, "rad", "base must rotate at least");
    a("max_contact_force", max_contact_force, "N", "max |F_ext| force");
    a("min_contact_force", min_contact_force, "N", "the contact force must reach at least");
    a("min_interval_margin", min_interval_margin, "J",
      "worst interval min_t [m(t) - max_{s<=t} m(s)] of the V1 margin");
    a("min_true_energy_margin", min_true_energy_margin, "J",
      "worst interval of the true-energy margin with the named ports (torque loop, base "
      "reaction, null space; plant energy + the controller's storages); runs with a tank: "
      "-0.005 when not set");
    a("max_true_energy_margin", max_true_energy_margin, "J",
      "the true-energy margin with the named ports must fall below this (evidence of a "
      "violation shown on purpose)");
    a("max_passivity_margin", max_passivity_margin, "J",
      "the controller's own margin (39) must fall below this (evidence of a violation shown on "
      "purpose)");
    a("max_singular_ticks", max_singular_ticks, "",
      "control ticks with the singularity floor active (status singular)");
    a("max_event_torque_jump", max_event_torque_jump, "Nm",
      "max |u_i(k) - u_i(k-1)| from a timed event to the end of its ramp / blend (+0.1 s)");
    a("max_event_tcp_jump", max_event_tcp_jump, "m",
      "max change of the TCP error |p - p_d| over the same window, against its value at the event");
    a("allow_tank_deficit", allow_tank_deficit, "", "a tank deficit does not fail the run");
    a("allow_tank_below_epsilon", allow_tank_below_epsilon, "",
      "T < epsilon does not fail the run");
    a("allow_joint_limit", allow_joint_limit, "", "a joint beyond its limit does not fail the run");
    a("allow_unexecutable_motion", allow_unexecutable_motion, "",
      "run a motion that ends after duration or leaves the workspace (reported, not rejected)");
    a("expect_unstable", expect_unstable, "",
      "the run shows an instability: the thresholds are its evidence (at least one), joint "
      "limits and tank are not checked, verdict UNSTABLE (expected); a stable run fails");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

struct MetricsConfig {
  double error_from = 0.0;       ///< tracking errors counted from this time [s]
  double settling_band = 0.02;   ///< settling band, fraction of the step
  double jump_exclusion = 0.02;  ///< torque jumps right after a reference step are not counted [s]

  template <class A>
  void Visit(A& a) {
    a("error_from", error_from, "s", "tracking error metrics start at this time");
    a("settling_band", settling_band, "", "settling band as a fraction of the step size");
    a("jump_exclusion", jump_exclusion, "s",
      "max_torque_jump ignores this long after a step of the reference (the step itself moves u)");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

struct OutputConfig {
  /// CSV rate, decimated from the control rate. 100 Hz keeps the default output compact (the
  /// metrics are computed at the control rate whatever it is); `orbitank run --full-log` logs
  /// every tick.
  double log_rate_hz = 100.0;
  bool plots = true;  ///< gnuplot PNGs

  template <class A>
  void Visit(A& a) {
    a("log_rate_hz", log_rate_hz, "Hz",
      "CSV sample rate (divides the control rate; metrics use every tick)");
    a("plots", plots, "", "write PNG plots with gnuplot (skipped with a warning if missing)");
  }
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// One simulated experiment.
struct Scenario {
  std::string name = "unnamed";
  std::string description;
  std::string figure;      ///< which figure of the paper it reproduces, if any
  double duration = 5.0;   ///< simulated time [s]
  std::uint64_t seed = 1;  ///< noise and perturbation seed
  ModelConfig model;
  PlantSection plant;
  ControllerSection controller;
  std::vector<Fault> faults;  ///< injected sensor and actuator faults (plant/fault_injection.hpp)
  TrajectoryConfig trajectory;
  std::vector<EventConfig> events;
  MetricsConfig metrics;
  ThresholdConfig thresholds;
  OutputConfig output;

  // Not part of the YAML: where it came from (for messages and relative paths).
  std::string source;    ///< file path or "builtin:NAME"
  std::string base_dir;  ///< directory of relative paths ("" = current)
  std::string variant;   ///< name of the variant ("" if none)
  /// Where each key was set: "key.path" -> "file:line:col" or "--set ..." (for messages).
  std::map<std::string, std::string> origins;

  template <class A>
  void Visit(A& a) {
    a("name", name, "", "scenario name (output folder)");
    a("description", description, "", "one line shown in the report");
    a("figure", figure, "", "the paper's figure it reproduces");
    a("duration", duration, "s", "simulated time");
    a("seed", seed, "", "seed of the sensor noise and the random perturbation (plant)");
    a("model", model, "", "robot model");
    a("plant", plant, "", "the simulator: contacts, wrenches, sensors, perturbation, ...");
    a("controller", controller, "", "the controller (type) and its parameters");
    a("faults", faults, "", "injected sensor and actuator faults (docs/scenarios.md#faults)");
    a("trajectory", trajectory, "", "desired TCP motion");
    a("events", events, "",
      "timed changes of the controller during the run (docs/scenarios.md#events)");
    a("metrics", metrics, "", "metric options");
    a("thresholds", thresholds, "", "pass/fail limits (null = not checked)");
    a("output", output, "", "log and plot options");
  }

  /// Every section, then what relates sections (rates, at most one floating target).
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
  /// The faults: each one's own rules, and that it starts within the run.
  void ValidateFaults(const ParamPath& at, const ParamContext& ctx) const;

  /// Name including the variant, e.g. "point_to_point/position".
  std::string full_name() const { return variant.empty() ? name : name + "/" + variant; }
};

}  // namespace orbitank
