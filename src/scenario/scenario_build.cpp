#include "scenario_build.hpp"

#include <cmath>
#include <filesystem>

#include "event_schedule.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/plant/physical_bounds.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {

namespace fs = std::filesystem;

std::string Key(const Scenario& s, const std::string& key) { return s.source + ": " + key; }

std::string ResolvePath(const Scenario& s, const std::string& file) {
  fs::path p(file);
  if (p.is_relative() && !s.base_dir.empty()) p = fs::path(s.base_dir) / p;
  return p.string();
}

PlantOptions MakePlantOptions(const Scenario& s) {
  PlantOptions o = s.plant.options;
  o.control_rate = s.controller.rate_hz;
  o.substeps = static_cast<int>(std::lround(s.plant.rate_hz / s.controller.rate_hz));
  o.seed = s.seed;
  // Timed events' wrenches (docs/scenarios.md#events), on the TCP (empty frame).
  for (const EventWrench& w : EventWrenches(s.events)) {
    ExternalWrenchScript e;
    e.kind = w.duration < 0.0 ? WrenchProfile::kStep : WrenchProfile::kPulse;
    e.start = w.start;
    e.duration = std::max(w.duration, 0.0);
    e.wrench = w.wrench;
    if (!w.wrench.isZero(0.0)) o.wrenches.push_back(e);
  }
  return o;
}

std::unique_ptr<Controller> MakeController(const Scenario& s, const Robot& robot) {
  return ControllerRegistry::Global().Get(s.controller.type).create(robot, s.controller.params());
}

Robot BuildRobot(const Scenario& s) {
  Robot robot;
  const auto& m = s.model;
  if (!m.urdf.empty()) {
    robot = LoadRobot(ResolvePath(s, m.urdf), ResolvePath(s, m.yaml));
    if (m.base == BaseType::kFixed) robot = ToFixedBase(std::move(robot), StandardGravity());
  } else {
    ORBITANK_THROW_UNLESS(m.builtin == "caesar_like", Key(s, "model.builtin"), ": unknown model '",
                          m.builtin, "'");
    robot = LoadBuiltinRobot(m.base);
  }
  ORBITANK_THROW_UNLESS(robot.model.tcp_frame >= 0, Key(s, "model"),
                        ": the robot has no TCP frame");
  if (m.base_mass > 0.0) {
    // A lighter or heavier servicer of the same shape: mass and inertia about the COM scale
    // together (same radii of gyration), the COM stays (the mass-ratio study, docs/results.md).
    ORBITANK_THROW_UNLESS(robot.model.floating(), Key(s, "model.base_mass"),
                          ": only a floating base has a base mass");
    const double arm = bounds::ArmMass(robot.model);  // named where it was set (file or --set)
    ScenarioPath(s).Check(m.base_mass >= bounds::kMinBaseToArmMass * arm, "model.base_mass",
                          "must be at least ", bounds::kMinBaseToArmMass, " x the arm's mass (",
                          bounds::kMinBaseToArmMass * arm, " kg for its ", arm,
                          " kg; lighter, the arm throws the base around), got ", m.base_mass);
    BodyInertia& b = robot.model.inertia[0];
    const double f = m.base_mass / b.mass;
    b.mass = m.base_mass;
    b.inertia_com *= f;
  }
  // Sizes and frame names against the robot (an empty frame is the TCP), as `orbitank check`.
  const Model& model = robot.model;
  ValidateScenario(s, {model.njoints, 0.0, [&model](const std::string& f) {
                         return f.empty() ? model.tcp_frame >= 0 : model.FrameIndex(f) >= 0;
                       }});
  if (!m.q_init.empty()) {
    for (int i = 0; i < robot.model.njoints; ++i) {
      const double qi = m.q_init[static_cast<std::size_t>(i)];
      ORBITANK_THROW_UNLESS(qi >= robot.model.q_lower[i] && qi <= robot.model.q_upper[i],
                            Key(s, "model.q_init"), ": joint ", i + 1, " = ", qi,
                            " rad is outside its limits [", robot.model.q_lower[i], ", ",
                            robot.model.q_upper[i], "]");
    }
    robot.q_home = Eigen::Map<const VectorX>(m.q_init.data(), robot.model.njoints);
  }
  return robot;
}

}  // namespace orbitank
