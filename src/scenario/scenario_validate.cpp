// Validation of a scenario: one Validate per section (scenario.hpp), the controller's parameters
// through their own Validate (the registry's type), and the checks that relate sections.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "orbitank/scenario/cascade_scenario.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

bool IsIntegerRatio(double a, double b) {
  if (b <= 0.0) return false;
  const double r = a / b;
  return r >= 1.0 - 1e-9 && std::abs(r - std::round(r)) < 1e-9 * r;
}

}  // namespace

ParamPath ScenarioPath(const Scenario& s) {
  return ParamPath("", [&s](const std::string& key) {
    const auto it = s.origins.find(key);
    return it != s.origins.end() ? it->second : s.source;
  });
}

std::string OutputNameProblem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxOutputName)
    return "must have at most " + std::to_string(kMaxOutputName) +
           " characters (it names the output folder), got " + std::to_string(name.size());
  const auto ok = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  };
  if (!std::isalnum(static_cast<unsigned char>(name[0])) ||
      !std::all_of(name.begin(), name.end(), ok))
    return "must consist of letters, digits, '_', '-' and '.' and start with a letter or "
           "digit (it names the output folder inside --out), got '" +
           name + "'";
  for (const char* reserved : {"index.html", "report.md", "summary.json"})
    if (name == reserved) return "must not be '" + name + "' (a file of the report)";
  return "";
}

void ValidateScenario(const Scenario& s, const ParamContext& ctx) {
  s.Validate(ScenarioPath(s), ctx);
}

void ModelConfig::Validate(const ParamPath& at, const ParamContext& ctx) const {
  if (urdf.empty() && yaml.empty()) {
    const auto names = BuiltinModelNames();
    at.Check(std::find(names.begin(), names.end(), builtin) != names.end(), "builtin",
             "unknown built-in model '", builtin, "' (known: caesar_like)");
  } else {
    at.Check(!urdf.empty(), "urdf", "is required when model.yaml is set");
    at.Check(!yaml.empty(), "yaml", "is required when model.urdf is set");
  }
  const VectorX q = Eigen::Map<const VectorX>(q_init.data(), Eigen::Index(q_init.size()));
  at.CheckPerJoint("q_init", q, ctx, true);
  for (std::size_t i = 0; i < q_init.size(); ++i)
    at.Check(std::abs(q_init[i]) < 10.0, "q_init", "value ", i, " = ", q_init[i],
             " rad is not a joint angle");
  at.Check(base_mass >= 0.0 && base_mass < 1e7, "base_mass", "must be in [0, 1e7) kg, got ",
           base_mass);
}

void PlantSection::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.Check(rate_hz <= 1e6, "rate_hz", "must be <= 1 MHz, got ", rate_hz);
  at.CheckAtLeast("max_omega_h", max_omega_h, 0.0);
  options.Validate(at, ctx);
}

void WaypointConfig::Validate(const ParamPath& at, const ParamContext&) const {
  at.Check(duration > 0.0, "duration", "must be > 0 s, got ", duration);
  at.Check(hold >= 0.0, "hold", "must be >= 0 s, got ", hold);
  at.Check(rotation.norm() < M_PI, "rotation", "angle must be below pi rad");
}

void TrajectoryConfig::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckAtLeast("start", start, 0.0);
  at.Check(duration > 0.0, "duration", "must be > 0 s, got ", duration);
  at.Check(rotation.norm() < M_PI, "rotation", "rotation angle must be below pi rad, got ",
           rotation.norm());
  at.Check(max_linear_velocity > 0.0, "max_linear_velocity", "must be > 0");
  at.Check(max_angular_velocity > 0.0, "max_angular_velocity", "must be > 0");
  at.Check(max_linear_acceleration > 0.0, "max_linear_acceleration", "must be > 0");
  at.Check(max_linear_jerk > 0.0, "max_linear_jerk", "must be > 0");
  at.Check(joint_velocity_scale > 0.0 && joint_velocity_scale <= 1.0, "joint_velocity_scale",
           "must be in (0, 1], got ", joint_velocity_scale);
  if (kind == TrajectoryKind::kWaypoints)
    at.Check(!waypoints.empty(), "waypoints", "kind waypoints needs at least one waypoint");
  for (std::size_t i = 0; i < waypoints.size(); ++i)
    waypoints[i].Validate(at.Element("waypoints", i), ctx);
}

void MetricsConfig::Validate(const ParamPath& at, const ParamContext&) const {
  at.Check(error_from >= 0.0, "error_from", "must be >= 0");
  at.Check(jump_exclusion >= 0.0, "jump_exclusion", "must be >= 0");
  at.Check(settling_band > 0.0 && settling_band < 0.5, "settling_band", "must be in (0, 0.5), got ",
           settling_band);
}

void OutputConfig::Validate(const ParamPath& at, const ParamContext&) const {
  at.Check(log_rate_hz > 0.0, "log_rate_hz", "must be > 0, got ", log_rate_hz);
}

void ThresholdConfig::Validate(const ParamPath& at, const ParamContext&) const {
  if (!expect_unstable) return;
  // Without evidence the claim "unstable" could not fail: require a threshold that a stable
  // run violates (a lower bound).
  const bool evidence =
      min_position_error || min_base_attitude_drift || min_overshoot || max_passivity_margin;
  at.Check(evidence, "expect_unstable",
           "needs at least one threshold that a stable run fails (its evidence), e.g. "
           "min_position_error, min_base_attitude_drift, min_overshoot or max_passivity_margin");
}

/// Each fault (Fault::Validate for the robot), and what relates it to the run: it starts
/// before the end (else it would never act), a wrench fault needs the F/T sensor reported.
void Scenario::ValidateFaults(const ParamPath& at, const ParamContext& ctx) const {
  at.Check(faults.size() <= 64, "faults", "at most 64 faults, got ", faults.size());
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const Fault& f = faults[i];
    const ParamPath fi = at.Element("faults", i);
    f.Validate(fi, ctx);
    fi.Check(f.start < duration, "start", "must be before the end of the run (duration ", duration,
             " s), or the fault never acts; got ", f.start);
    fi.Check(IsActuatorFault(f.kind) || f.channel != FaultChannel::kWrench ||
                 plant.options.sensors.wrist_ft,
             "channel", "a wrench fault needs the F/T sensor (plant.sensors.wrist_ft: true)");
  }
}

void Scenario::Validate(const ParamPath& at, const ParamContext& ctx) const {
  const std::string name_problem = OutputNameProblem(name);
  at.Check(name_problem.empty(), "name", name_problem);
  const std::string variant_problem = variant.empty() ? "" : OutputNameProblem(variant);
  at.Check(variant_problem.empty(), "variant", variant_problem);
  at.Check(duration > 0.0 && duration <= 36000.0, "duration", "must be in (0, 36000] s, got ",
           duration);
  model.Validate(at / "model", ctx);
  for (const auto& [key, file] : {std::pair{"urdf", model.urdf}, std::pair{"yaml", model.yaml}}) {
    if (file.empty()) continue;
    fs::path p(file);
    if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
    (at / "model").Check(fs::exists(p), key, "file not found: '", p.string(), "'");
  }
  controller.Validate(at / "controller", ctx);
  const double rate = controller.rate_hz;
  at.Check(IsIntegerRatio(plant.rate_hz, rate), "plant.rate_hz",
           "must be an integer multiple of controller.rate_hz (", rate, " Hz), got ",
           plant.rate_hz);
  ParamContext timed = ctx;  // the plant's delays are in ticks of the control rate
  timed.control_rate_hz = rate;
  plant.Validate(at / "plant", timed);
  at.Check(output.log_rate_hz > 0.0 && IsIntegerRatio(rate, output.log_rate_hz),
           "output.log_rate_hz", "must divide controller.rate_hz (", rate,
           " Hz) into an integer, got ", output.log_rate_hz);
  ValidateFaults(at, timed);
  trajectory.Validate(at / "trajectory", ctx);
  for (std::size_t i = 0; i < events.size(); ++i) events[i].Validate(at.Element("events", i), ctx);
  const CascadeParams* cascade = CascadeOf(*this);
  ValidateEventTimes(events, duration, cascade ? cascade->mode_blend_time : -1.0, at);
  metrics.Validate(at / "metrics", ctx);
  thresholds.Validate(at / "thresholds", ctx);
  output.Validate(at / "output", ctx);
}

}  // namespace orbitank
