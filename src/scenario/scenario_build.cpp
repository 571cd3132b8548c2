#include "scenario_build.hpp"

#include <cmath>
#include <filesystem>
#include <random>

#include "event_schedule.hpp"
#include "orbitank/common/error.hpp"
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

void ApplyRandomPerturbation(const Scenario& s, Robot* robot) {
  const double r = s.perturbation.random_range;
  if (r <= 0.0) return;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> f(1.0 - r, 1.0 + r);
  for (int i = 1; i < robot->model.nbodies; ++i) {
    const double k = f(rng);
    robot->model.inertia[static_cast<std::size_t>(i)].mass *= k;
    robot->model.inertia[static_cast<std::size_t>(i)].inertia_com *= k;
  }
  for (auto& d : robot->drives) {
    d.stiffness *= f(rng);
    d.motor_inertia *= f(rng);
    const double k = f(rng);
    d.friction.coulomb *= k;
    d.friction.stiction *= k;
    d.friction.viscous *= k;
  }
}

PlantOptions MakePlantOptions(const Scenario& s, const Robot& robot, const Isometry3& X_tcp0) {
  PlantOptions o;
  const auto& pc = s.plant;
  o.control_rate = s.controller.rate_hz;
  o.substeps = static_cast<int>(std::lround(pc.rate_hz / s.controller.rate_hz));
  o.friction = pc.friction;
  o.friction_model = pc.friction_model;
  o.joint_damping = pc.joint_damping;
  o.torque_saturation = pc.torque_saturation;
  o.torque_rate_limit = pc.torque_rate_limit;
  o.base_attitude_control.enabled = pc.base_attitude_control;
  o.base_attitude_control.kp = pc.base_attitude_kp;
  o.base_attitude_control.kd = pc.base_attitude_kd;
  o.base_attitude_control.max_torque = Vector3::Constant(pc.base_attitude_max_torque);
  o.max_speed = pc.max_speed;
  o.max_deflection = pc.max_deflection;

  const std::string tcp = robot.model.frames[static_cast<std::size_t>(robot.model.tcp_frame)].name;
  for (const auto& c : s.contacts) {
    const Vector3 n = c.normal.normalized();
    const Vector3 surface = X_tcp0.translation() + c.offset;
    if (c.kind == ContactKind::kWall) {
      WallContact w;
      w.frame = tcp;
      w.point_W = surface;
      w.normal_W = n;
      w.stiffness = c.stiffness;
      w.damping = c.damping;
      w.friction = c.friction;
      o.walls.push_back(w);
    } else {
      TargetBody& t = o.target;
      t.enabled = true;
      t.frame = tcp;
      t.mass = c.target_mass;
      t.inertia = Matrix3::Identity() * c.target_inertia;
      t.position_W = surface - n * c.target_radius;
      t.radius = c.target_radius;
      t.stiffness = c.stiffness;
      t.damping = c.damping;
      t.friction = c.friction;
    }
  }
  for (const auto& w : s.wrenches) {
    ExternalWrenchScript e;
    e.frame = w.frame.empty() ? tcp : w.frame;
    e.kind = w.profile;
    e.start = w.start;
    e.duration = w.duration;
    e.wrench = w.wrench;
    o.wrenches.push_back(e);
  }
  for (const EventWrench& w : EventWrenches(s.events)) {  // timed events (docs/scenarios.md#events)
    ExternalWrenchScript e;
    e.frame = tcp;
    e.kind = w.duration < 0.0 ? WrenchProfile::kStep : WrenchProfile::kPulse;
    e.start = w.start;
    e.duration = std::max(w.duration, 0.0);
    e.wrench = w.wrench;
    if (!w.wrench.isZero(0.0)) o.wrenches.push_back(e);
  }
  const auto& n = s.sensors;
  o.sensors.seed = s.seed;
  o.sensors.delay_ticks = n.delay_ticks;
  o.sensors.theta = {n.theta_noise, n.encoder_resolution};
  o.sensors.dtheta = {n.dtheta_noise, 0.0};
  o.sensors.tau = {n.tau_noise, n.torque_resolution};
  o.sensors.dtau = {n.dtau_noise, 0.0};
  o.sensors.base_position = {n.base_position_noise, 0.0};
  o.sensors.base_attitude = {n.base_attitude_noise, 0.0};
  o.sensors.base_linear_velocity = {n.base_velocity_noise, 0.0};
  o.sensors.base_angular_velocity = {n.base_velocity_noise, 0.0};
  o.sensors.wrist_ft = n.ft_sensor;
  o.perturbation.link_mass_scale = s.perturbation.link_mass_scale;
  o.perturbation.stiffness_scale = s.perturbation.stiffness_scale;
  o.perturbation.motor_inertia_scale = s.perturbation.motor_inertia_scale;
  o.perturbation.friction_scale = s.perturbation.friction_scale;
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
    BodyInertia& b = robot.model.inertia[0];
    const double f = m.base_mass / b.mass;
    b.mass = m.base_mass;
    b.inertia_com *= f;
  }
  ValidateScenario(s, {robot.model.njoints});  // sizes against the robot, as `orbitank check`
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
