// Validation of the plant's option structs (plant_options.hpp): one Validate per struct, naming
// the failing key by its schema path. Plant's constructor (via PlantModel) calls
// PlantOptions::Validate, so every caller gets the same rule and the same message.
#include "orbitank/plant/plant_options.hpp"

#include <cmath>
#include <iterator>

#include <Eigen/Eigenvalues>

#include "orbitank/plant/physical_bounds.hpp"

namespace orbitank {
namespace {

// An empty frame is the TCP (ctx.has_frame("") tells whether the robot has one).
void CheckFrame(const ParamPath& at, const std::string& frame, const ParamContext& ctx) {
  if (!ctx.has_frame || ctx.has_frame(frame)) return;
  at.Check(!frame.empty(), "frame", "empty (the TCP), but the robot has no TCP frame");
  at.Check(false, "frame", "unknown frame '", frame, "'");
}

}  // namespace

void ContactLaw::Validate(const ParamPath& at, const ParamContext&) const {
  at.CheckAtLeast("stiffness", stiffness, 0.0);
  at.CheckAtLeast("damping", damping, 0.0);
  at.CheckAtLeast("friction", friction, 0.0);
  at.CheckPositive("slip_velocity", slip_velocity);
  at.CheckAtLeast("damping_depth", damping_depth, 0.0);
}

void ExternalWrenchScript::Validate(const ParamPath& at, const ParamContext& ctx) const {
  CheckFrame(at, frame, ctx);
  at.Check(std::isfinite(start), "start", "must be finite, got ", start);
  at.CheckAtLeast("duration", duration, 0.0);
  at.Check(kind != WrenchProfile::kRamp || duration > 0.0, "duration",
           "a ramp needs a rise time > 0");
  at.Check(wrench.allFinite(), "wrench", "must be finite");
}

void WallContact::Validate(const ParamPath& at, const ParamContext& ctx) const {
  CheckFrame(at, frame, ctx);
  at.Check(point_W.allFinite(), "point", "must be finite");
  at.Check(normal_W.allFinite() && normal_W.norm() > 1e-9, "normal", "must not be zero");
  law.Validate(at, ctx);
}

void TargetBody::Validate(const ParamPath& at, const ParamContext& ctx) const {
  if (!enabled) return;
  CheckFrame(at, frame, ctx);
  at.CheckPositive("mass", mass);
  const Eigen::SelfAdjointEigenSolver<Matrix3> es(0.5 * (inertia + inertia.transpose()));
  at.Check(inertia.allFinite() && es.eigenvalues().minCoeff() > 0.0 &&
               (inertia - inertia.transpose()).norm() < 1e-9,
           "inertia", "must be symmetric positive definite");
  at.Check(position_W.allFinite(), "position", "must be finite");
  at.Check(attitude.coeffs().allFinite() && attitude.norm() > 0.5, "attitude",
           "must be a (nearly) unit quaternion");
  at.Check(twist.allFinite(), "twist", "must be finite");
  at.CheckPositive("radius", radius);
  at.CheckAtLeast("tool_radius", tool_radius, 0.0);
  law.Validate(at, ctx);
}

void BaseAttitudeControlOptions::Validate(const ParamPath& at, const ParamContext&) const {
  at.CheckAtLeast("kp", kp, 0.0);
  at.CheckAtLeast("kd", kd, 0.0);
  at.Check((max_torque.array() >= 0.0).all(), "max_torque", "must be >= 0 (inf: no limit)");
  at.Check(std::abs(reference.norm() - 1.0) < 1e-6, "reference", "must be a unit quaternion");
}

void SensorChannel::Validate(const ParamPath& at, const ParamContext&) const {
  at.CheckAtLeast("noise_stddev", noise_stddev, 0.0);
  at.CheckAtLeast("quantum", quantum, 0.0);
}

void SensorOptions::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.Check(delay_ticks >= 0 && delay_ticks <= 100000, "delay_ticks", "must be in [0, 100000], got ",
           delay_ticks);
  if (ctx.control_rate_hz > 0.0) {
    const long most = std::lround(bounds::kMaxSensorDelay * ctx.control_rate_hz);
    at.Check(delay_ticks <= most, "delay_ticks", "must be at most ", most, " ticks (",
             bounds::kMaxSensorDelay * 1e3, " ms at ", ctx.control_rate_hz,
             " Hz: ten times the torque loops' smallest delay margin), got ", delay_ticks);
  }
  const SensorChannel* channels[] = {&theta,
                                     &dtheta,
                                     &tau,
                                     &dtau,
                                     &base_position,
                                     &base_attitude,
                                     &base_linear_velocity,
                                     &base_angular_velocity,
                                     &ft_force,
                                     &ft_torque};
  static_assert(std::size(channels) == std::size(bounds::kMaxSensorNoise));
  for (std::size_t i = 0; i < std::size(channels); ++i) {
    const ParamPath c = at / bounds::kMaxSensorNoise[i].channel;
    channels[i]->Validate(c, ctx);
    const double max = bounds::kMaxSensorNoise[i].max;
    for (const auto& [key, v] : {std::pair{"noise_stddev", channels[i]->noise_stddev},
                                 std::pair{"quantum", channels[i]->quantum}})
      c.Check(v <= max, key, "must be <= ", max,
              " (the channel would no longer measure the task's motion), got ", v);
  }
}

void PlantPerturbation::Validate(const ParamPath& at, const ParamContext&) const {
  constexpr double kMax = bounds::kMaxPerturbationScale;
  for (const auto& [key, v] : {std::pair{"link_mass_scale", link_mass_scale},
                               std::pair{"base_mass_scale", base_mass_scale},
                               std::pair{"stiffness_scale", stiffness_scale},
                               std::pair{"motor_inertia_scale", motor_inertia_scale}})
    at.Check(std::isfinite(v) && v >= 1.0 / kMax && v <= kMax, key, "must be in [", 1.0 / kMax,
             ", ", kMax,
             "] (a perturbation of the robot file; beyond it is another robot: write its file), "
             "got ",
             v);
  for (const auto& [key, v] :
       {std::pair{"friction_scale", friction_scale}, std::pair{"damping_scale", damping_scale}})
    at.Check(std::isfinite(v) && v >= 0.0 && v <= kMax, key, "must be in [0, ", kMax,
             "] (0 = none; beyond it is another robot: write its file), got ", v);
  at.Check(random_range >= 0.0 && random_range < 0.9, "random_range", "must be in [0, 0.9), got ",
           random_range);
}

void PlantOptions::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckPositive("control_rate", control_rate);
  at.Check(substeps >= 1 && substeps <= 1000, "substeps", "must be in [1, 1000], got ", substeps);
  at.CheckPositive("smooth_friction_velocity", smooth_friction_velocity);
  // inf switches the divergence detection off.
  at.Check(max_speed > 0.0, "max_speed", "must be > 0, got ", max_speed);
  at.Check(max_deflection > 0.0, "max_deflection", "must be > 0, got ", max_deflection);
  base_attitude_control.Validate(at / "base_attitude_control", ctx);
  for (std::size_t i = 0; i < wrenches.size(); ++i)
    wrenches[i].Validate(at.Element("wrenches", i), ctx);
  for (std::size_t i = 0; i < walls.size(); ++i) walls[i].Validate(at.Element("walls", i), ctx);
  target.Validate(at / "target", ctx);
  ParamContext timed = ctx;  // a scenario's rate (controller.rate_hz), else the plant's own
  if (timed.control_rate_hz <= 0.0) timed.control_rate_hz = control_rate;
  sensors.Validate(at / "sensors", timed);
  perturbation.Validate(at / "perturbation", ctx);
}

}  // namespace orbitank
