// Construction of the PlantModel: the perturbation, the validation of the options against the
// robot, and the constants derived from them.
#include "plant_model.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "orbitank/common/error.hpp"
#include "orbitank/plant/energy_ledger.hpp"

namespace orbitank::plant {
namespace {

Robot PerturbedRobot(const Robot& nominal, const PlantPerturbation& p) {
  ORBITANK_THROW_UNLESS(
      p.link_mass_scale > 0.0 && p.base_mass_scale > 0.0 && p.stiffness_scale > 0.0 &&
          p.motor_inertia_scale > 0.0,
      "plant: perturbation: mass, stiffness and motor inertia scales must be > 0");
  ORBITANK_THROW_UNLESS(p.friction_scale >= 0.0 && p.damping_scale >= 0.0,
                        "plant: perturbation: friction and damping scales must be >= 0");
  Robot r = nominal;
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

void ValidateRobotAndTiming(const Robot& robot, const PlantOptions& options) {
  const Model& model = robot.model;
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(static_cast<int>(robot.drives.size()) == n, "plant: robot '", robot.name,
                        "' has ", robot.drives.size(), " drives for ", n, " joints");
  ORBITANK_THROW_UNLESS(n >= 1, "plant: robot '", robot.name, "' has no joints");
  ORBITANK_THROW_UNLESS(std::isfinite(options.control_rate) && options.control_rate > 0.0,
                        "plant: control_rate must be > 0, got ", options.control_rate);
  ORBITANK_THROW_UNLESS(options.substeps >= 1 && options.substeps <= 1000,
                        "plant: substeps must be in [1, 1000], got ", options.substeps);
  ORBITANK_THROW_UNLESS(options.max_speed > 0.0 && options.max_deflection > 0.0,
                        "plant: max_speed and max_deflection must be > 0");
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

int RequireFrame(const Model& model, const std::string& name, const char* where) {
  const int f = model.FrameIndex(name);
  ORBITANK_THROW_UNLESS(f >= 0, "plant: ", where, ": unknown frame '", name, "' (robot '",
                        model.name, "')");
  return f;
}

// Index of the site on `frame`, added if new.
int SiteOf(const Model& model, int frame, std::vector<WrenchSite>* sites) {
  for (std::size_t i = 0; i < sites->size(); ++i) {
    if ((*sites)[i].frame == frame) return static_cast<int>(i);
  }
  sites->push_back(WrenchSite{frame, model.frames[frame].body, false});
  return static_cast<int>(sites->size()) - 1;
}

void ValidateWrench(const ExternalWrenchScript& w, std::size_t i) {
  ORBITANK_THROW_UNLESS(w.wrench.allFinite() && std::isfinite(w.start) && w.duration >= 0.0,
                        "plant: wrenches[", i, "]: wrench and start must be finite, duration >= 0");
  ORBITANK_THROW_UNLESS(w.kind != WrenchProfile::kRamp || w.duration > 0.0, "plant: wrenches[", i,
                        "]: a ramp needs duration > 0");
}

// Validates the wall and normalizes its normal.
void ValidateWall(WallContact* w, std::size_t i) {
  ORBITANK_THROW_UNLESS(w->normal_W.norm() > 1e-9 && w->point_W.allFinite(), "plant: walls[", i,
                        "]: normal must be non-zero and the point finite");
  w->normal_W.normalize();
  ORBITANK_THROW_UNLESS(
      w->stiffness >= 0.0 && w->damping >= 0.0 && w->friction >= 0.0 && w->slip_velocity > 0.0,
      "plant: walls[", i, "]: stiffness, damping, friction must be >= 0 and slip_velocity > 0");
  ORBITANK_THROW_UNLESS(w->damping_depth >= 0.0, "plant: walls[", i,
                        "]: damping_depth must be >= 0");
}

// Validates the target and normalizes its attitude.
void ValidateTarget(TargetBody* tb) {
  ORBITANK_THROW_UNLESS(tb->mass > 0.0 && std::isfinite(tb->mass),
                        "plant: target.mass must be > 0");
  Eigen::SelfAdjointEigenSolver<Matrix3> es(0.5 * (tb->inertia + tb->inertia.transpose()));
  ORBITANK_THROW_UNLESS(
      es.eigenvalues().minCoeff() > 0.0 && (tb->inertia - tb->inertia.transpose()).norm() < 1e-9,
      "plant: target.inertia must be symmetric positive definite");
  ORBITANK_THROW_UNLESS(tb->radius > 0.0 && tb->tool_radius >= 0.0,
                        "plant: target.radius must be > 0 and tool_radius >= 0");
  ORBITANK_THROW_UNLESS(
      tb->stiffness >= 0.0 && tb->damping >= 0.0 && tb->friction >= 0.0 && tb->slip_velocity > 0.0,
      "plant: target: stiffness, damping, friction >= 0, slip_velocity > 0");
  ORBITANK_THROW_UNLESS(
      tb->attitude.norm() > 0.5 && tb->position_W.allFinite() && tb->twist.allFinite(),
      "plant: target: initial pose and twist must be finite");
  tb->attitude.normalize();
  ORBITANK_THROW_UNLESS(tb->damping_depth >= 0.0, "plant: target.damping_depth must be >= 0");
}

}  // namespace

PlantModel::PlantModel(const Robot& nominal, const PlantOptions& opt)
    : robot(PerturbedRobot(nominal, opt.perturbation)), options(opt) {
  const Model& m = robot.model;
  ValidateRobotAndTiming(robot, options);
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
    const int f = RequireFrame(m, options.wrenches[i].frame, "wrenches");
    ValidateWrench(options.wrenches[i], i);
    wrench_site.push_back(SiteOf(m, f, &sites));
  }
  for (std::size_t i = 0; i < options.walls.size(); ++i) {
    const int f = RequireFrame(m, options.walls[i].frame, "walls");
    ValidateWall(&options.walls[i], i);
    wall_site.push_back(SiteOf(m, f, &sites));
  }
  if (options.target.enabled) {
    TargetBody& tb = options.target;
    const int f = RequireFrame(m, tb.frame, "target");
    ValidateTarget(&tb);
    bodies.emplace_back(tb.mass, tb.inertia);
    const ContactLaw law{tb.stiffness, tb.damping, tb.friction, tb.slip_velocity, tb.damping_depth};
    spheres.push_back(SphereContact{SiteOf(m, f, &sites), 0, law, tb.radius + tb.tool_radius});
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
