// Construction of the PlantModel: the perturbation, the validation of the options against the
// robot, and the constants derived from them.
#include "plant_model.hpp"

#include <cmath>
#include <limits>

#include <random>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/energy_ledger.hpp"
#include "orbitank/plant/physical_bounds.hpp"

namespace orbitank::plant {
namespace {

// Validates the options against the nominal robot (ConfigError naming the key path under
// "plant"), before the perturbation is applied.
const PlantOptions& Validated(const Robot& nominal, const PlantOptions& options) {
  ParamContext ctx;
  ctx.njoints = nominal.model.njoints;
  ctx.has_frame = [&](const std::string& f) { return ContactFrame(nominal.model, f) >= 0; };
  options.Validate(ParamPath("plant"), ctx);
  if (nominal.model.floating()) {  // the lightest perturbed base against the heaviest arm
    const PlantPerturbation& p = options.perturbation;
    const double base = nominal.model.inertia[0].mass * p.base_mass_scale;
    const double arm = bounds::ArmMass(nominal.model) * p.link_mass_scale * (1.0 + p.random_range);
    ParamPath("plant.perturbation")
        .Check(base >= bounds::kMinBaseToArmMass * arm, "base_mass_scale", "leaves a base of ",
               base, " kg for an arm of up to ", arm, " kg: the base must weigh at least ",
               bounds::kMinBaseToArmMass, " x the arm (lighter, the arm throws it around)");
  }
  return options;
}

// Per link and per joint factors in [1-r, 1+r] from the plant's seed.
void ApplyRandomPerturbation(double r, std::uint64_t seed, Robot* robot) {
  if (r <= 0.0) return;
  std::mt19937_64 rng(seed);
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

// Where an anchored contact's offsets start: the frame's origin at rest in the home pose.
Vector3 StartPosition(const Model& m, const VectorX& q_home, int frame) {
  VectorX q = m.Neutral();
  q.segment(m.joint_q_offset(), m.njoints) = q_home;
  Data data(m);
  ForwardKinematics(m, data, q);
  return data.X_WF[static_cast<std::size_t>(frame)].translation();
}

}  // namespace

int ContactFrame(const Model& model, const std::string& name) {
  return name.empty() ? model.tcp_frame : model.FrameIndex(name);
}

}  // namespace orbitank::plant

namespace orbitank {

Robot PlantRobot(const Robot& nominal, const PlantOptions& options) {
  const PlantPerturbation& p = options.perturbation;
  Robot r = nominal;
  plant::ApplyRandomPerturbation(p.random_range, options.seed, &r);
  for (int i = 0; i < r.model.nbodies; ++i) {
    const double s = i == 0 ? p.base_mass_scale : p.link_mass_scale;
    r.model.inertia[i].mass *= s;
    r.model.inertia[i].inertia_com *= s;
  }
  for (JointDrive& d : r.drives) {
    d.stiffness *= p.stiffness_scale;
    d.motor_inertia *= p.motor_inertia_scale;
    d.joint_damping *= p.damping_scale;
    d.friction.coulomb *= p.friction_scale;
    d.friction.stiction *= p.friction_scale;
    d.friction.viscous *= p.friction_scale;
  }
  return r;
}

}  // namespace orbitank

namespace orbitank::plant {
namespace {

void ValidateRobot(const Robot& robot, const PlantOptions& options) {
  const Model& model = robot.model;
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(static_cast<int>(robot.drives.size()) == n, "plant: robot '", robot.name,
                        "' has ", robot.drives.size(), " drives for ", n, " joints");
  ORBITANK_THROW_UNLESS(n >= 1, "plant: robot '", robot.name, "' has no joints");
  for (int j = 0; j < n; ++j) {
    const JointDrive& d = robot.drives[j];
    ORBITANK_THROW_UNLESS(d.motor_inertia > 0.0 && std::isfinite(d.motor_inertia), "plant: drive ",
                          j, " (", model.joint_names[j], "): motor_inertia must be > 0, got ",
                          d.motor_inertia);
    ORBITANK_THROW_UNLESS(d.stiffness > 0.0 && std::isfinite(d.stiffness), "plant: drive ", j, " (",
                          model.joint_names[j], "): stiffness must be > 0, got ", d.stiffness);
    ORBITANK_THROW_UNLESS(d.joint_damping >= 0.0, "plant: drive ", j,
                          ": joint_damping must be >= 0, got ", d.joint_damping);
    ORBITANK_THROW_UNLESS(d.max_motor_torque > 0.0 && d.max_torque_rate > 0.0, "plant: drive ", j,
                          ": max_motor_torque and max_torque_rate must be > 0");
  }
  ORBITANK_THROW_UNLESS(!options.base_attitude_control.enabled || model.floating(),
                        "plant: base_attitude_control needs a floating base (robot '", robot.name,
                        "' is fixed)");
}

// Index of the site on `frame`, added if new.
int SiteOf(const Model& model, int frame, std::vector<WrenchSite>* sites) {
  for (std::size_t i = 0; i < sites->size(); ++i) {
    if ((*sites)[i].frame == frame) return static_cast<int>(i);
  }
  sites->push_back(WrenchSite{frame, model.frames[frame].body, false});
  return static_cast<int>(sites->size()) - 1;
}

}  // namespace

PlantModel::PlantModel(const Robot& nominal, const PlantOptions& opt)
    : robot(PlantRobot(nominal, Validated(nominal, opt))), options(opt) {
  const Model& m = robot.model;
  ValidateRobot(robot, options);
  n = m.njoints;
  nq = m.nq;
  nv = m.nv;
  jq = m.joint_q_offset();
  jv = m.joint_v_offset();
  floating = m.floating();
  control_dt = 1.0 / options.control_rate;
  InitActuation();
  InitEnvironment();
  InitLayout();
}

void PlantModel::InitActuation() {
  friction = MotorFriction(robot.drives, options);
  VectorX damping = robot.JointDamping();
  if (!options.joint_damping) damping.setZero();
  joint = FlexibleJoint(robot.Stiffness(), damping);
  B = robot.MotorInertia();
  u_max.resize(n);
  du_max.resize(n);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    u_max[j] = options.torque_saturation ? robot.drives[j].max_motor_torque : kInf;
    du_max[j] = options.torque_rate_limit ? robot.drives[j].max_torque_rate : kInf;
  }
}

void PlantModel::InitEnvironment() {
  const Model& m = robot.model;
  for (std::size_t i = 0; i < options.wrenches.size(); ++i) {
    const int f = ContactFrame(m, options.wrenches[i].frame);
    wrench_site.push_back(SiteOf(m, f, &sites));
  }
  for (std::size_t i = 0; i < options.walls.size(); ++i) {
    WallContact& w = options.walls[i];
    const int f = ContactFrame(m, w.frame);
    if (w.anchor == ContactAnchor::kFrameStart) w.point_W += StartPosition(m, robot.q_home, f);
    w.anchor = ContactAnchor::kWorld;
    w.normal_W.normalize();
    wall_site.push_back(SiteOf(m, f, &sites));
  }
  if (options.target.enabled) {
    TargetBody& tb = options.target;
    const int f = ContactFrame(m, tb.frame);
    if (tb.anchor == ContactAnchor::kFrameStart)
      tb.position_W = StartPosition(m, robot.q_home, f) + tb.position_W;
    tb.anchor = ContactAnchor::kWorld;
    tb.attitude.normalize();
    bodies.emplace_back(tb.mass, tb.inertia);
    spheres.push_back(SphereContact{SiteOf(m, f, &sites), 0, tb.law, tb.radius + tb.tool_radius});
  }
  // The F/T sensor sees the wrenches on frames of its body and of the bodies distal to it.
  ft_frame = options.sensors.wrist_ft ? robot.ft_sensor_frame : -1;
  ORBITANK_THROW_UNLESS(ft_frame < static_cast<int>(m.frames.size()),
                        "plant: robot ft_sensor_frame out of range");
  if (ft_frame >= 0) {
    const int sensor_body = m.frames[ft_frame].body;
    for (WrenchSite& s : sites) {
      for (int b = s.body; b >= 0; b = m.parent[b]) {
        if (b == sensor_body) s.distal_to_ft = true;
      }
    }
  }
}

void PlantModel::InitLayout() {
  // x = [dq (nv) | dv (nv) | dtheta (n) | ddtheta (n) | dz (n) | bodies (12 each) | flows].
  StateLayout& l = layout;
  l.q = 0;
  l.v = l.q + nv;
  l.theta = l.v + nv;
  l.dtheta = l.theta + n;
  l.z = l.dtheta + n;
  l.bodies = l.z + n;
  l.flows = l.body(static_cast<int>(bodies.size()));
  l.dim = l.flows + EnergyLedger::kNumFlows;
  if (floating) pose_blocks.push_back({l.q, kBaseChart});
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    pose_blocks.push_back({l.body(static_cast<int>(b)), FreeBody::kChart});
  }
}

}  // namespace orbitank::plant
