// The plant simulator: staged step (sense -> controller -> actuate + integrate) of eqs. (1)-(4).
// See include/orbitank/plant/plant.hpp and docs/plant.md.
#include "orbitank/plant/plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>

#include "base_attitude_control.hpp"
#include "contact.hpp"
#include "flexible_joint.hpp"
#include "integrator.hpp"
#include "motor_friction.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "sensors.hpp"

namespace orbitank {

const char* ToString(PlantStatus status) {
  switch (status) {
    case PlantStatus::kOk: return "ok";
    case PlantStatus::kBadCommand: return "bad command";
    case PlantStatus::kNonFinite: return "non-finite";
    case PlantStatus::kDiverged: return "diverged";
    case PlantStatus::kStopped: return "stopped";
  }
  return "unknown";
}

namespace {

using plant::ContactForce;
using plant::ContactLaw;

bool AllFinite(const VectorX& x) { return x.allFinite(); }

Robot PerturbedRobot(const Robot& nominal, const PlantPerturbation& p) {
  ORBITANK_THROW_UNLESS(p.link_mass_scale > 0.0 && p.base_mass_scale > 0.0 &&
                            p.stiffness_scale > 0.0 && p.motor_inertia_scale > 0.0,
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

int RequireFrame(const Model& model, const std::string& name, const char* where) {
  const int f = model.FrameIndex(name);
  ORBITANK_THROW_UNLESS(f >= 0, "plant: ", where, ": unknown frame '", name, "' (robot '",
                        model.name, "')");
  return f;
}

double ProfileScale(const ExternalWrenchScript& w, double t) {
  switch (w.kind) {
    case WrenchProfile::kStep: return t >= w.start ? 1.0 : 0.0;
    case WrenchProfile::kPulse: return (t >= w.start && t < w.start + w.duration) ? 1.0 : 0.0;
    case WrenchProfile::kRamp:
      if (t < w.start) return 0.0;
      if (t >= w.start + w.duration) return 1.0;
      return (t - w.start) / w.duration;
  }
  return 0.0;
}

}  // namespace

// Everything the step needs, sized once at construction.
struct Plant::Impl final : public plant::OdeSystem {
  // A frame on which external wrenches act (scripted or contact).
  struct Site {
    int frame = -1;
    int body = 0;
    bool distal_to_ft = false;       // wrench is seen by the wrist F/T sensor
    Matrix6X J;                      // FrameJacobian, kWorld (6 x nv)
    Vector6 F = Vector6::Zero();     // total wrench on the robot at the frame origin, world axes
  };

  explicit Impl(Plant& p) : plant(p), model(p.robot_.model), stage(p.robot_.model) {}

  Plant& plant;
  const Model& model;
  Data stage;  // scratch of the RK stages (plant.data_ holds the current state)
  int n = 0, nq = 0, nv = 0, jq = 0, jv = 0;
  bool floating = false;
  bool has_target = false;
  // Offsets in the local state vector x.
  int o_q = 0, o_v = 0, o_th = 0, o_dth = 0, o_z = 0, o_tx = 0, o_tv = 0, o_e = 0, dim = 0;

  plant::MotorFriction friction;
  plant::FlexibleJoint joint;
  plant::BaseAttitudeControl attitude;
  plant::SensorModel sensors;
  plant::LieRk4 rk4;
  plant::PoseChart chart = plant::PoseChart::kSe3;
  VectorX B;          // motor inertia (n)
  VectorX u_max;      // |u| limit (n), inf when saturation is off
  VectorX du_max;     // |du/dt| limit (n), inf when the rate limit is off

  std::vector<Site> sites;
  std::vector<int> wrench_site;   // per scripted wrench
  std::vector<int> wall_site;     // per wall
  int target_site = -1;
  int ft_frame = -1;
  ContactLaw target_law;
  double target_contact_radius = 0.0;
  Matrix3 target_inertia_inv = Matrix3::Identity();

  // Held inputs of the current control period.
  VectorX u;                       // applied motor torque (n)
  Vector3 tau_B = Vector3::Zero();  // base attitude control torque, base axes

  // Step start state (the origin of the local coordinates).
  VectorX q0, v0, th0, dth0, z0;
  Vector3 pT0 = Vector3::Zero();
  Matrix3 RT0 = Matrix3::Identity();
  Vector6 VT0 = Vector6::Zero();
  VectorX slip;  // stick/slip mode during the substep (n)

  // Stage buffers.
  VectorX qs, vs, ths, dths, zs, tau_s, tauf_s, ddth_s, zdot_s, tau_gen, Jt_F;
  Vector3 pT = Vector3::Zero();
  Matrix3 RT = Matrix3::Identity();
  Vector6 VT = Vector6::Zero();
  Vector6 target_force = Vector6::Zero();  // on the target: [force (world); torque about its COM (world)]
  double contact_potential = 0.0;
  bool contact_active = false;
  double flows[EnergyLedger::kNumFlows] = {};

  // The RK step being taken (for reading the wrench scripts).
  bool in_step = false;
  double t0_step = 0.0, h_step = 0.0;

  // Last stage accelerations (for the ideal torque-rate sensor).
  VectorX last_ddq, last_ddth;

  // Failure rollback.
  PlantState backup;
  EnergyLedger backup_ledger;

  // Sensor scratch.
  Measurement ideal;
  std::int64_t tick = 0;
  std::int64_t sensed_tick = -1;
  Measurement last_sample;

  // Composes the absolute stage state from the local coordinates x.
  void Compose(const VectorX& x) {
    Integrate(model, q0, x.segment(o_q, nv), qs);
    vs = v0 + x.segment(o_v, nv);
    ths = th0 + x.segment(o_th, n);
    dths = dth0 + x.segment(o_dth, n);
    zs = z0 + x.segment(o_z, n);
    if (has_target) {
      Matrix3 dR;
      Vector3 dp;
      plant::PoseExp(plant::PoseChart::kSe3, x.segment<6>(o_tx), &dR, &dp);
      RT.noalias() = RT0 * dR;
      pT = pT0 + RT0 * dp;
      VT = VT0 + x.segment<6>(o_tv);
    }
  }

  // Motor friction at the stage; fills tauf_s, zdot_s and ddth_s, returns the friction power.
  double Motors() {
    double power_friction = 0.0;
    for (int j = 0; j < n; ++j) {
      const double w = dths[j];
      double tf = 0.0, zd = 0.0;
      switch (friction.law(j)) {
        case plant::FrictionLaw::kNone: break;
        case plant::FrictionLaw::kSmooth: tf = friction.SmoothTorque(j, w); break;
        case plant::FrictionLaw::kLuGre: friction.LuGre(j, w, zs[j], &zd, &tf); break;
        case plant::FrictionLaw::kStickSlip:
          if (slip[j] == 0.0) {
            // Stuck: static friction balances the motor exactly (theta_dd = 0, dtheta = 0).
            tauf_s[j] = u[j] - tau_s[j];
            zdot_s[j] = 0.0;
            ddth_s[j] = 0.0;
            continue;
          }
          tf = friction.SlipTorque(j, w, slip[j]);
          break;
      }
      tauf_s[j] = tf;
      zdot_s[j] = zd;
      // (1) u = B theta_dd + tau + tau_f
      ddth_s[j] = (u[j] - tau_s[j] - tf) / B[j];
      // Power into the friction element minus the rate of the stored bristle energy (LuGre).
      power_friction += tf * w;
      if (friction.law(j) == plant::FrictionLaw::kLuGre) {
        power_friction -= friction.params(j).sigma0 * zs[j] * zd;
      }
    }
    return power_friction;
  }

  // External wrenches (scripted + contact) at the stage on data d; fills the sites' J and F,
  // target_force, contact potential; returns (external power, contact dissipation).
  void Wrenches(Data& d, double t, const VectorX& v, double* power_ext, double* diss_contact) {
    *power_ext = 0.0;
    *diss_contact = 0.0;
    contact_potential = 0.0;
    contact_active = false;
    target_force.setZero();
    for (Site& s : sites) {
      FrameJacobian(model, d, s.frame, ReferenceFrame::kWorld, s.J);
      s.F.setZero();
    }
    const PlantOptions& opt = plant.options_;
    // Inside an RK step the scripts are read strictly inside (t0, t0 + h): a step or pulse edge
    // that falls on a substep boundary then belongs wholly to one side (exact impulse).
    double t_eval = t;
    if (in_step) t_eval = t0_step + std::clamp(t - t0_step, 1e-9 * h_step, (1.0 - 1e-9) * h_step);
    for (std::size_t i = 0; i < opt.wrenches.size(); ++i) {
      const double scale = ProfileScale(opt.wrenches[i], t_eval);
      if (scale == 0.0) continue;
      Site& s = sites[wrench_site[i]];
      const Vector6 F = scale * opt.wrenches[i].wrench;
      s.F += F;
      *power_ext += F.dot(s.J * v);  // F^T V_F with V_F = J_F v (world, frame origin)
    }
    for (std::size_t i = 0; i < opt.walls.size(); ++i) {
      Site& s = sites[wall_site[i]];
      const Vector3 p = d.X_WF[s.frame].translation();
      const Vector3 vp = s.J.topRows<3>() * v;
      const ContactForce c = plant::WallContactForce(opt.walls[i], p, vp);
      if (!c.active) continue;
      contact_active = true;
      s.F.head<3>() += c.force_W;
      contact_potential += c.potential;
      *diss_contact += c.dissipation;
    }
    if (has_target) {
      Site& s = sites[target_site];
      const Vector3 p = d.X_WF[s.frame].translation();
      const Vector3 vp = s.J.topRows<3>() * v;
      const Vector3 vT_W = RT * VT.head<3>();
      const Vector3 wT_W = RT * VT.tail<3>();
      const ContactForce c =
          plant::SphereContactForce(target_law, target_contact_radius, pT, vT_W, wT_W, p, vp);
      if (c.active) {
        contact_active = true;
        s.F.head<3>() += c.force_W;
        contact_potential += c.potential;
        *diss_contact += c.dissipation;
        target_force.head<3>() = -c.force_W;
        target_force.tail<3>() = (p - pT).cross(-c.force_W);
      }
    }
  }

  void Derivative(double t, const VectorX& x, VectorX& dx) override {
    Compose(x);
    // Frame poses are needed only where wrenches act; ForwardDynamics does its own placements.
    if (!sites.empty()) ForwardKinematics(model, stage, qs, vs);
    const auto qj = qs.tail(n);
    const auto dqj = vs.tail(n);
    joint.Torque(ths, qj, dths, dqj, tau_s);  // (3)
    const double p_fric = Motors();           // (1)

    double p_ext = 0.0, p_contact = 0.0;
    Wrenches(stage, t, vs, &p_ext, &p_contact);

    // (2): generalized force [base wrench; tau] + sum J_F^T F_ext.
    tau_gen.setZero();
    tau_gen.tail(n) = tau_s;
    double p_base = 0.0;
    if (floating) {
      tau_gen.segment<3>(3) = tau_B;  // v = body twist, so a base-axes torque enters directly
      p_base = tau_B.dot(vs.segment<3>(3));
    }
    for (const Site& s : sites) {
      if (s.F.isZero(0.0)) continue;
      tau_gen.noalias() += s.J.transpose() * s.F;
    }
    const VectorX& ddq = ForwardDynamics(model, stage, qs, vs, tau_gen);

    dx.segment(o_q, nv) = vs;  // base block: body twist, corrected by the integrator
    dx.segment(o_v, nv) = ddq;
    for (int j = 0; j < n; ++j) dx[o_th + j] = dths[j];
    dx.segment(o_dth, n) = ddth_s;
    dx.segment(o_z, n) = zdot_s;
    if (has_target) {
      // Newton-Euler of the target about its COM, body axes.
      const TargetBody& tb = plant.options_.target;
      const Vector3 vb = VT.head<3>();
      const Vector3 wb = VT.tail<3>();
      const Vector3 f_b = RT.transpose() * (target_force.head<3>() + tb.mass * model.gravity);
      const Vector3 n_b = RT.transpose() * target_force.tail<3>();
      dx.segment<6>(o_tx) = VT;
      dx.segment<3>(o_tv) = f_b / tb.mass - wb.cross(vb);
      dx.segment<3>(o_tv + 3) = target_inertia_inv * (n_b - wb.cross(tb.inertia * wb));
    }
    // Energy flows (integrated with the same quadrature as the state).
    dx[o_e + EnergyLedger::kActuator] = u.dot(dths);
    dx[o_e + EnergyLedger::kBaseControl] = p_base;
    dx[o_e + EnergyLedger::kExternal] = p_ext;
    dx[o_e + EnergyLedger::kFriction] = p_fric;
    dx[o_e + EnergyLedger::kDamping] = joint.DampingPower(dths, dqj);
    dx[o_e + EnergyLedger::kContact] = p_contact;
    last_ddq = ddq;
    last_ddth = ddth_s;
  }
};

Plant::Plant(const Robot& robot, const PlantOptions& options)
    : robot_(PerturbedRobot(robot, options.perturbation)), options_(options) {
  const Model& model = robot_.model;
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(static_cast<int>(robot_.drives.size()) == n, "plant: robot '", robot_.name,
                        "' has ", robot_.drives.size(), " drives for ", n, " joints");
  ORBITANK_THROW_UNLESS(n >= 1, "plant: robot '", robot_.name, "' has no joints");
  ORBITANK_THROW_UNLESS(std::isfinite(options.control_rate) && options.control_rate > 0.0,
                        "plant: control_rate must be > 0, got ", options.control_rate);
  ORBITANK_THROW_UNLESS(options.substeps >= 1 && options.substeps <= 1000,
                        "plant: substeps must be in [1, 1000], got ", options.substeps);
  ORBITANK_THROW_UNLESS(options.max_speed > 0.0 && options.max_deflection > 0.0,
                        "plant: max_speed and max_deflection must be > 0");
  for (int j = 0; j < n; ++j) {
    const JointDrive& d = robot_.drives[j];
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
                        "plant: base_attitude_control needs a floating base (robot '", robot_.name,
                        "' is fixed)");
  control_dt_ = 1.0 / options.control_rate;

  data_ = std::make_unique<Data>(model);
  impl_ = std::make_unique<Impl>(*this);
  Impl& m = *impl_;
  m.n = n;
  m.nq = model.nq;
  m.nv = model.nv;
  m.jq = model.joint_q_offset();
  m.jv = model.joint_v_offset();
  m.floating = model.floating();
  m.has_target = options.target.enabled;

  m.friction = plant::MotorFriction(robot_.drives, options);
  VectorX damping = robot_.JointDamping();
  if (!options.joint_damping) damping.setZero();
  m.joint = plant::FlexibleJoint(robot_.Stiffness(), damping);
  m.B = robot_.MotorInertia();
  m.u_max.resize(n);
  m.du_max.resize(n);
  for (int j = 0; j < n; ++j) {
    m.u_max[j] = options.torque_saturation ? robot_.drives[j].max_motor_torque
                                           : std::numeric_limits<double>::infinity();
    m.du_max[j] = options.torque_rate_limit ? robot_.drives[j].max_torque_rate
                                            : std::numeric_limits<double>::infinity();
  }
  m.attitude = plant::BaseAttitudeControl(options.base_attitude_control);

  // Wrench sites: one per distinct frame.
  auto site_of = [&](int frame) {
    for (std::size_t i = 0; i < m.sites.size(); ++i) {
      if (m.sites[i].frame == frame) return static_cast<int>(i);
    }
    Impl::Site s;
    s.frame = frame;
    s.body = model.frames[frame].body;
    s.J.setZero(6, model.nv);
    m.sites.push_back(s);
    return static_cast<int>(m.sites.size()) - 1;
  };
  for (std::size_t i = 0; i < options.wrenches.size(); ++i) {
    const ExternalWrenchScript& w = options.wrenches[i];
    const int f = RequireFrame(model, w.frame, "wrenches");
    ORBITANK_THROW_UNLESS(w.wrench.allFinite() && std::isfinite(w.start) && w.duration >= 0.0,
                          "plant: wrenches[", i, "]: wrench and start must be finite, duration >= 0");
    ORBITANK_THROW_UNLESS(w.kind != WrenchProfile::kRamp || w.duration > 0.0, "plant: wrenches[", i,
                          "]: a ramp needs duration > 0");
    m.wrench_site.push_back(site_of(f));
  }
  for (std::size_t i = 0; i < options.walls.size(); ++i) {
    WallContact& w = options_.walls[i];
    const int f = RequireFrame(model, w.frame, "walls");
    ORBITANK_THROW_UNLESS(w.normal_W.norm() > 1e-9 && w.point_W.allFinite(), "plant: walls[", i,
                          "]: normal must be non-zero and the point finite");
    w.normal_W.normalize();
    ORBITANK_THROW_UNLESS(w.stiffness >= 0.0 && w.damping >= 0.0 && w.friction >= 0.0 &&
                              w.slip_velocity > 0.0,
                          "plant: walls[", i,
                          "]: stiffness, damping, friction must be >= 0 and slip_velocity > 0");
    ORBITANK_THROW_UNLESS(w.damping_depth >= 0.0, "plant: walls[", i,
                          "]: damping_depth must be >= 0");
    m.wall_site.push_back(site_of(f));
  }
  if (m.has_target) {
    TargetBody& tb = options_.target;
    const int f = RequireFrame(model, tb.frame, "target");
    ORBITANK_THROW_UNLESS(tb.mass > 0.0 && std::isfinite(tb.mass), "plant: target.mass must be > 0");
    Eigen::SelfAdjointEigenSolver<Matrix3> es(0.5 * (tb.inertia + tb.inertia.transpose()));
    ORBITANK_THROW_UNLESS(es.eigenvalues().minCoeff() > 0.0 &&
                              (tb.inertia - tb.inertia.transpose()).norm() < 1e-9,
                          "plant: target.inertia must be symmetric positive definite");
    ORBITANK_THROW_UNLESS(tb.radius > 0.0 && tb.tool_radius >= 0.0,
                          "plant: target.radius must be > 0 and tool_radius >= 0");
    ORBITANK_THROW_UNLESS(tb.stiffness >= 0.0 && tb.damping >= 0.0 && tb.friction >= 0.0 &&
                              tb.slip_velocity > 0.0,
                          "plant: target: stiffness, damping, friction >= 0, slip_velocity > 0");
    ORBITANK_THROW_UNLESS(tb.attitude.norm() > 0.5 && tb.position_W.allFinite() &&
                              tb.twist.allFinite(),
                          "plant: target: initial pose and twist must be finite");
    tb.attitude.normalize();
    ORBITANK_THROW_UNLESS(tb.damping_depth >= 0.0, "plant: target.damping_depth must be >= 0");
    m.target_law = ContactLaw{tb.stiffness, tb.damping, tb.friction, tb.slip_velocity, tb.damping_depth};
    m.target_contact_radius = tb.radius + tb.tool_radius;
    m.target_inertia_inv = tb.inertia.inverse();
    m.target_site = site_of(f);
  }
  // The F/T sensor sees the wrenches on frames of its body and of the bodies distal to it.
  m.ft_frame = options.sensors.wrist_ft ? robot_.ft_sensor_frame : -1;
  ORBITANK_THROW_UNLESS(m.ft_frame < static_cast<int>(model.frames.size()),
                        "plant: robot ft_sensor_frame out of range");
  if (m.ft_frame >= 0) {
    const int sensor_body = model.frames[m.ft_frame].body;
    for (Impl::Site& s : m.sites) {
      for (int b = s.body; b >= 0; b = model.parent[b]) {
        if (b == sensor_body) s.distal_to_ft = true;
      }
    }
  }
  m.sensors = plant::SensorModel(options.sensors, n, m.ft_frame >= 0);

  // Local state layout: [dq (nv) | dv (nv) | dtheta... see Impl], pose blocks for base and target.
  m.o_q = 0;
  m.o_v = m.o_q + m.nv;
  m.o_th = m.o_v + m.nv;
  m.o_dth = m.o_th + n;
  m.o_z = m.o_dth + n;
  m.o_tx = m.o_z + n;
  m.o_tv = m.o_tx + (m.has_target ? 6 : 0);
  m.o_e = m.o_tv + (m.has_target ? 6 : 0);
  m.dim = m.o_e + EnergyLedger::kNumFlows;

  // Which chart does Integrate use for the floating base? Probe it once: SE(3) exponential
  // (translation coupled with rotation) or rotation and translation separately.
  std::vector<plant::PoseBlock> blocks;
  if (m.floating) {
    VectorX q = model.Neutral();
    VectorX dv = VectorX::Zero(model.nv);
    dv.head<6>() << 0.3, -0.2, 0.1, 0.4, 0.5, -0.6;
    VectorX q1(model.nq);
    Integrate(model, q, dv, q1);
    Matrix3 dR;
    Vector3 dp_se3, dp_sep;
    plant::PoseExp(plant::PoseChart::kSe3, dv.head<6>(), &dR, &dp_se3);
    plant::PoseExp(plant::PoseChart::kSo3R3, dv.head<6>(), &dR, &dp_sep);
    const Vector3 p1 = q1.head<3>();
    const Matrix3 R1 = Quaternion(q1[6], q1[3], q1[4], q1[5]).toRotationMatrix();
    ORBITANK_THROW_UNLESS((R1 - dR).norm() < 1e-9,
                          "plant: Integrate does not rotate the base by exp(omega): cannot integrate");
    if ((p1 - dp_se3).norm() < 1e-9) {
      m.chart = plant::PoseChart::kSe3;
    } else if ((p1 - dp_sep).norm() < 1e-9) {
      m.chart = plant::PoseChart::kSo3R3;
    } else {
      throw ConfigError("plant: Integrate uses an unknown chart for the floating base");
    }
    blocks.push_back({m.o_q, m.chart});
  }
  if (m.has_target) blocks.push_back({m.o_tx, plant::PoseChart::kSe3});
  m.rk4 = plant::LieRk4(m.dim, blocks);

  // Buffers.
  m.u.setZero(n);
  m.q0.setZero(m.nq);
  m.v0.setZero(m.nv);
  m.th0.setZero(n);
  m.dth0.setZero(n);
  m.z0.setZero(n);
  m.slip.setZero(n);
  m.qs.setZero(m.nq);
  m.vs.setZero(m.nv);
  m.ths.setZero(n);
  m.dths.setZero(n);
  m.zs.setZero(n);
  m.tau_s.setZero(n);
  m.tauf_s.setZero(n);
  m.ddth_s.setZero(n);
  m.zdot_s.setZero(n);
  m.tau_gen.setZero(m.nv);
  m.last_ddq.setZero(m.nv);
  m.last_ddth.setZero(n);
  m.ideal.Resize(n);
  m.last_sample.Resize(n);
  tau_.setZero(n);
  tau_f_.setZero(n);

  Reset(RestState(robot_.q_home.size() == n ? robot_.q_home : VectorX::Zero(n)));
}

Plant::~Plant() = default;

PlantState Plant::RestState(ConstRefVectorX q_joints) const {
  const Model& model = robot_.model;
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(q_joints.size() == n, "plant: RestState: expected ", n,
                        " joint positions, got ", q_joints.size());
  ORBITANK_THROW_UNLESS(q_joints.allFinite(), "plant: RestState: joint positions must be finite");
  PlantState s;
  s.t = 0.0;
  s.q = model.Neutral();
  s.q.tail(n) = q_joints;
  s.v.setZero(model.nv);
  s.theta = q_joints;
  if (!model.gravity.isZero(0.0)) {
    // Static equilibrium under gravity: K (theta - q) = g(q) (joint part of C v + g at v = 0).
    Data d(model);
    const VectorX& g = NonLinearEffects(model, d, s.q, s.v);
    for (int j = 0; j < n; ++j) s.theta[j] += g[model.joint_v_offset() + j] / robot_.drives[j].stiffness;
  }
  s.dtheta.setZero(n);
  s.friction_z.setZero(n);
  s.slip.setZero(n);
  s.u.setZero(n);
  if (options_.target.enabled) {
    s.target_position_W = options_.target.position_W;
    s.target_attitude = options_.target.attitude;
    s.target_twist = options_.target.twist;
  }
  return s;
}

void Plant::Reset(const PlantState& s) {
  const Model& model = robot_.model;
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(s.q.size() == model.nq && s.v.size() == model.nv && s.theta.size() == n &&
                            s.dtheta.size() == n,
                        "plant: Reset: state sizes must be q ", model.nq, ", v ", model.nv,
                        ", theta/dtheta ", n, " (got ", s.q.size(), ", ", s.v.size(), ", ",
                        s.theta.size(), ", ", s.dtheta.size(), ")");
  ORBITANK_THROW_UNLESS(s.q.allFinite() && s.v.allFinite() && s.theta.allFinite() &&
                            s.dtheta.allFinite() && std::isfinite(s.t),
                        "plant: Reset: the state must be finite");
  state_ = s;
  if (state_.friction_z.size() != n) state_.friction_z.setZero(n);
  if (state_.u.size() != n) state_.u.setZero(n);
  if (state_.slip.size() != n) state_.slip.setZero(n);
  for (int j = 0; j < n; ++j) {
    // A moving motor is slipping, whatever the given mode says.
    if (state_.dtheta[j] != 0.0) state_.slip[j] = state_.dtheta[j] > 0.0 ? 1.0 : -1.0;
    if (state_.slip[j] != 0.0) state_.slip[j] = state_.slip[j] > 0.0 ? 1.0 : -1.0;
  }
  if (model.floating()) NormalizeConfiguration(model, state_.q);
  state_.target_attitude.normalize();
  Impl& m = *impl_;
  m.u = state_.u;
  m.tau_B.setZero();
  m.tick = 0;
  m.sensed_tick = -1;
  m.last_ddq.setZero();
  m.last_ddth.setZero();
  status_ = PlantStatus::kOk;
  error_[0] = '\0';
  info_ = PlantStepInfo{};
  UpdateOutputs();
  ledger_.Restart();
  if (model.floating()) {
    const Matrix3 R = data_->X_WB[0].linear();
    m.attitude.Reset(R);
  }
  // Fill the sensor delay line with the initial reading.
  FillIdealMeasurement();
  m.sensors.Reset(m.ideal);
  m.sensed_tick = -1;
  m.backup = state_;
  m.backup_ledger = ledger_;
}

void Plant::UpdateOutputs() {
  Impl& m = *impl_;
  const Model& model = robot_.model;
  const int n = m.n;
  Data& d = *data_;
  ForwardKinematics(model, d, state_.q, state_.v);
  ComputeMomentumAndEnergy(model, d, state_.q, state_.v);
  const auto qj = state_.q.tail(n);
  const auto dqj = state_.v.tail(n);
  m.joint.Torque(state_.theta, qj, state_.dtheta, dqj, tau_);
  // Friction at the current state (the same laws as in the stages).
  m.ths = state_.theta;
  m.dths = state_.dtheta;
  m.zs = state_.friction_z;
  m.tau_s = tau_;
  m.slip = state_.slip;
  m.u = state_.u;
  m.Motors();
  tau_f_ = m.tauf_s;
  // Contact and scripted wrenches at the current state (for ExternalWrenchOnTcp, contact energy).
  if (m.has_target) {
    m.pT = state_.target_position_W;
    m.RT = state_.target_attitude.toRotationMatrix();
    m.VT = state_.target_twist;
  }
  double p_ext = 0.0, p_contact = 0.0;
  m.Wrenches(d, state_.t, state_.v, &p_ext, &p_contact);
  info_.contact = m.contact_active;

  // Stored energies.
  ledger_.kinetic_links = d.kinetic_energy;
  double e_motor = 0.0, e_bristle = 0.0;
  for (int j = 0; j < n; ++j) {
    e_motor += 0.5 * m.B[j] * state_.dtheta[j] * state_.dtheta[j];
    e_bristle += m.friction.BristleEnergy(j, state_.friction_z[j]);
  }
  ledger_.kinetic_motors = e_motor;
  ledger_.friction_potential = e_bristle;
  ledger_.spring_potential = m.joint.Potential(state_.theta, qj);
  ledger_.gravity_potential = -d.mass_total * model.gravity.dot(d.com_W);
  ledger_.contact_potential = m.contact_potential;
  ledger_.kinetic_target = 0.0;
  if (m.has_target) {
    const TargetBody& tb = options_.target;
    const Vector3 vb = state_.target_twist.head<3>();
    const Vector3 wb = state_.target_twist.tail<3>();
    ledger_.kinetic_target = 0.5 * tb.mass * vb.squaredNorm() + 0.5 * wb.dot(tb.inertia * wb);
    ledger_.gravity_potential -= tb.mass * model.gravity.dot(state_.target_position_W);
  }
}


void Plant::FillIdealMeasurement() {
  Impl& m = *impl_;
  const int n = m.n;
  const Model& model = robot_.model;
  const Data& d = *data_;
  Measurement& ideal = m.ideal;
  ideal.t = state_.t;
  ideal.theta = state_.theta;
  ideal.dtheta = state_.dtheta;
  ideal.tau = tau_;
  // dtau = K (dtheta - dq) + D_j (ddtheta - ddq); accelerations of the last RK stage.
  for (int j = 0; j < n; ++j) {
    ideal.dtau[j] = m.joint.stiffness()[j] * (state_.dtheta[j] - state_.v[m.jv + j]) +
                    m.joint.damping()[j] * (m.last_ddth[j] - m.last_ddq[m.jv + j]);
  }
  ideal.X_WB = d.X_WB[0];
  if (model.floating()) {
    ideal.V_B = state_.v.head<6>();
  } else {
    ideal.V_B.setZero();
  }
  ideal.has_wrench = m.ft_frame >= 0;
  ideal.F_sensor.setZero();
  if (m.ft_frame >= 0) {
    // Wrench of the environment on the robot distal to the sensor, about the sensor origin,
    // sensor axes (the inertia of the tool between sensor and contact is not subtracted).
    const Isometry3& X_WS = d.X_WF[m.ft_frame];
    Vector6 F_W = Vector6::Zero();
    for (const Impl::Site& s : m.sites) {
      if (!s.distal_to_ft) continue;
      const Vector3 r = d.X_WF[s.frame].translation() - X_WS.translation();
      F_W.head<3>() += s.F.head<3>();
      F_W.tail<3>() += s.F.tail<3>() + r.cross(s.F.head<3>());
    }
    ideal.F_sensor.head<3>() = X_WS.linear().transpose() * F_W.head<3>();
    ideal.F_sensor.tail<3>() = X_WS.linear().transpose() * F_W.tail<3>();
  }
}

void Plant::Sense(Measurement* meas) {
  Impl& m = *impl_;
  const int n = m.n;
  if (meas->theta.size() != n || meas->dtheta.size() != n || meas->tau.size() != n ||
      meas->dtau.size() != n) {
    meas->Resize(n);  // the only allocation, on a wrongly sized Measurement
  }
  if (m.sensed_tick != m.tick) {  // one new sample per control tick
    FillIdealMeasurement();
    m.sensors.Sample(m.ideal, &m.last_sample);
    m.sensed_tick = m.tick;
  }
  *meas = m.last_sample;  // same sizes: Eigen assigns in place, no allocation
}

PlantStatus Plant::Step(const Command& cmd) {
  Impl& m = *impl_;
  const int n = m.n;
  if (status_ != PlantStatus::kOk) return PlantStatus::kStopped;
  if (cmd.u.size() != n) {
    std::snprintf(error_.data(), error_.size(),
                  "plant: t = %.6f s: command has %d torques, the robot has %d joints",
                  state_.t, static_cast<int>(cmd.u.size()), n);
    return PlantStatus::kBadCommand;
  }
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(cmd.u[j])) {
      std::snprintf(error_.data(), error_.size(),
                    "plant: t = %.6f s: command u[%d] (%s) is not finite; step rejected", state_.t,
                    j, robot_.model.joint_names[j].c_str());
      return PlantStatus::kBadCommand;
    }
  }
  info_ = PlantStepInfo{};
  // Actuate: saturation and rate limit, then zero-order hold over the control period.
  for (int j = 0; j < n; ++j) {
    double u = cmd.u[j];
    if (std::abs(u) > m.u_max[j]) {
      u = std::clamp(u, -m.u_max[j], m.u_max[j]);
      info_.torque_saturated = true;
    }
    const double du_lim = m.du_max[j] * control_dt_;
    const double du = u - state_.u[j];
    if (std::abs(du) > du_lim) {
      u = state_.u[j] + std::clamp(du, -du_lim, du_lim);
      info_.rate_limited = true;
    }
    m.u[j] = u;
  }
  state_.u = m.u;
  m.tau_B.setZero();
  if (m.floating && m.attitude.enabled()) {
    m.tau_B = m.attitude.Torque(data_->X_WB[0].linear(), state_.v.segment<3>(3),
                                &info_.base_torque_saturated);
  }
  m.backup = state_;
  m.backup_ledger = ledger_;

  const Model& model = robot_.model;
  const double t_tick = state_.t;
  const double h = control_dt_ / options_.substeps;
  for (int k = 0; k < options_.substeps; ++k) {
    // Stick/slip transitions at the substep start: a stuck motor breaks away when the static
    // friction needed to hold it, |u - tau|, exceeds the stiction level tau_s.
    for (int j = 0; j < n; ++j) {
      if (!m.friction.hybrid(j) || state_.slip[j] != 0.0) continue;
      const double tau_j =
          m.joint.stiffness()[j] * (state_.theta[j] - state_.q[m.jq + j]) +
          m.joint.damping()[j] * (state_.dtheta[j] - state_.v[m.jv + j]);
      const double load = m.u[j] - tau_j;
      if (std::abs(load) > m.friction.params(j).stiction) {
        state_.slip[j] = load > 0.0 ? 1.0 : -1.0;
        ++info_.slip_events;
      }
    }
    for (int j = 0; j < n; ++j) {
      if (m.friction.law(j) != plant::FrictionLaw::kLuGre) continue;
      const double w = state_.dtheta[j];
      if (m.friction.params(j).sigma0 * std::abs(w) * h > 2.0 * m.friction.StribeckCurve(j, w)) {
        info_.lugre_stiff = true;
      }
    }
    m.q0 = state_.q;
    m.v0 = state_.v;
    m.th0 = state_.theta;
    m.dth0 = state_.dtheta;
    m.z0 = state_.friction_z;
    m.slip = state_.slip;
    if (m.has_target) {
      m.pT0 = state_.target_position_W;
      m.RT0 = state_.target_attitude.toRotationMatrix();
      m.VT0 = state_.target_twist;
    }
    const double t0 = t_tick + k * h;
    m.in_step = true;
    m.t0_step = t0;
    m.h_step = h;
    m.rk4.Step(m, t0, h);
    m.in_step = false;
    const VectorX& dx = m.rk4.increment();
    // Apply the increment on the groups.
    Integrate(model, m.q0, dx.segment(m.o_q, m.nv), state_.q);
    state_.v += dx.segment(m.o_v, m.nv);
    state_.theta += dx.segment(m.o_th, n);
    state_.dtheta += dx.segment(m.o_dth, n);
    state_.friction_z += dx.segment(m.o_z, n);
    if (m.has_target) {
      Matrix3 dR;
      Vector3 dp;
      plant::PoseExp(plant::PoseChart::kSe3, dx.segment<6>(m.o_tx), &dR, &dp);
      state_.target_position_W = m.pT0 + m.RT0 * dp;
      state_.target_attitude = Quaternion(m.RT0 * dR);
      state_.target_attitude.normalize();
      state_.target_twist += dx.segment<6>(m.o_tv);
    }
    ledger_.AddFlows(dx.data() + m.o_e);
    state_.t = (k + 1 == options_.substeps) ? t_tick + control_dt_ : t0 + h;

    // A slipping motor whose rate reversed (or reached zero) sticks if the load is below
    // stiction; the kinetic energy removed is friction dissipation. Otherwise it slips on.
    for (int j = 0; j < n; ++j) {
      if (!m.friction.hybrid(j) || state_.slip[j] == 0.0) continue;
      const double w = state_.dtheta[j];
      if (w * state_.slip[j] > 0.0) continue;
      const double tau_j =
          m.joint.stiffness()[j] * (state_.theta[j] - state_.q[m.jq + j]) +
          m.joint.damping()[j] * (0.0 - state_.v[m.jv + j]);
      const double load = m.u[j] - tau_j;
      if (std::abs(load) <= m.friction.params(j).stiction) {
        ledger_.friction_dissipation += 0.5 * m.B[j] * w * w;
        // Removing the motor rate changes the damping torque; its energy is accounted in the
        // next stage evaluations (the state is continuous from here on).
        state_.dtheta[j] = 0.0;
        state_.slip[j] = 0.0;
        ++info_.stick_events;
      } else {
        state_.slip[j] = w != 0.0 ? (w > 0.0 ? 1.0 : -1.0) : (load > 0.0 ? 1.0 : -1.0);
      }
    }

    // Failure checks: keep the last finite state.
    const bool finite = AllFinite(state_.q) && AllFinite(state_.v) && AllFinite(state_.theta) &&
                        AllFinite(state_.dtheta) && AllFinite(state_.friction_z) &&
                        state_.target_position_W.allFinite() && state_.target_twist.allFinite() &&
                        state_.target_attitude.coeffs().allFinite();
    PlantStatus fail = PlantStatus::kOk;
    if (!finite) {
      fail = PlantStatus::kNonFinite;
      std::snprintf(error_.data(), error_.size(),
                    "plant: t = %.6f s: the state became non-finite (NaN/Inf) in substep %d; "
                    "state kept at t = %.6f s",
                    t0 + h, k + 1, m.backup.t);
    } else {
      const double vmax = std::max(state_.v.cwiseAbs().maxCoeff(), state_.dtheta.cwiseAbs().maxCoeff());
      double defl = 0.0;
      int jdef = 0;
      for (int j = 0; j < n; ++j) {
        const double dd = std::abs(state_.theta[j] - state_.q[m.jq + j]);
        if (dd > defl) {
          defl = dd;
          jdef = j;
        }
      }
      if (vmax > options_.max_speed) {
        fail = PlantStatus::kDiverged;
        std::snprintf(error_.data(), error_.size(),
                      "plant: t = %.6f s: diverged: a speed of %.3g exceeds max_speed %.3g; state "
                      "kept at t = %.6f s",
                      state_.t, vmax, options_.max_speed, m.backup.t);
      } else if (defl > options_.max_deflection) {
        fail = PlantStatus::kDiverged;
        std::snprintf(error_.data(), error_.size(),
                      "plant: t = %.6f s: diverged: joint %d (%s) deflection |theta - q| = %.3g rad "
                      "exceeds max_deflection %.3g; state kept at t = %.6f s",
                      state_.t, jdef, robot_.model.joint_names[jdef].c_str(), defl,
                      options_.max_deflection, m.backup.t);
      }
    }
    if (fail != PlantStatus::kOk) {
      state_ = m.backup;
      ledger_ = m.backup_ledger;
      status_ = fail;
      UpdateOutputs();
      return fail;
    }
  }
  ++m.tick;
  UpdateOutputs();
  return PlantStatus::kOk;
}

PlantStatus Plant::RunTick(Controller& controller, Measurement* m, Command* cmd,
                           std::uint32_t* control_status) {
  Sense(m);
  const std::uint32_t bits = controller.Update(*m, control_dt_, cmd);
  if (control_status != nullptr) *control_status = bits;
  return Step(*cmd);
}

Vector6 Plant::ExternalWrenchOnFrame(int frame) const {
  for (const Impl::Site& s : impl_->sites) {
    if (s.frame == frame) return s.F;
  }
  return Vector6::Zero();
}

Vector6 Plant::ExternalWrenchOnTcp() const { return ExternalWrenchOnFrame(robot_.model.tcp_frame); }

Vector6 Plant::TotalMomentum() const {
  Vector6 h = data_->h_W;
  if (impl_->has_target) {
    const TargetBody& tb = options_.target;
    const Matrix3 R = state_.target_attitude.toRotationMatrix();
    const Vector3 p = tb.mass * (R * state_.target_twist.head<3>());
    const Vector3 L = R * (tb.inertia * state_.target_twist.tail<3>());
    h.head<3>() += p;
    h.tail<3>() += state_.target_position_W.cross(p) + L;
  }
  return h;
}

Isometry3 Plant::TargetPose() const {
  Isometry3 X = Isometry3::Identity();
  if (impl_->has_target) {
    X.linear() = state_.target_attitude.toRotationMatrix();
    X.translation() = state_.target_position_W;
  }
  return X;
}

}  // namespace orbitank
