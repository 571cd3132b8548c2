// Passivity of the Cartesian impedance cascade on the plant (elastic joints, torque loop, 4 kHz
// sampling; fixed base without gravity, no friction): issue 4's proof with the tank, and the
// counterexample without it (same nominal-mode K_c(q)).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

// Worst passivity margin over every interval [t1, t2] of M(t) = work(0, t) - (V(t) - V(0)):
// min over t2 of M(t2) - max_{t1 <= t2} M(t1). Passive means >= 0.
class IntervalMargin {
 public:
  void Add(double M) {
    max_M_ = std::max(max_M_, M);
    worst_ = std::min(worst_, M - max_M_);
  }
  double worst() const { return worst_; }

 private:
  double max_M_ = 0.0, worst_ = 0.0;
};

struct PlantPassivityCase {
  unsigned seed = 1;  ///< random force profile (AddRandomForceProfile); 0: `wrenches` only
  std::vector<ExternalWrenchScript> wrenches;
  bool tank = true;
  double tank_initial_energy = EnergyTankParams().initial_energy;  ///< T(0) [J]
  double tank_delta = EnergyTankParams().delta;                    ///< share of dissipation stored
  ImpedanceGainMode mode = ImpedanceGainMode::kNominal;
  // Reference: quintic along path_dir over [t_move, t_move + T_move], length L.
  Vector3 path_dir = Vector3(-0.6, 0.5, -0.6).normalized();
  double L = 0.3, t_move = 0.0, T_move = 8.0, duration = 8.0;
  // Plant / controller variants of the residual study.
  double control_rate = 4000.0;
  int substeps = 2;
  double stiffness_scale = 1.0;  ///< joint stiffness K of plant AND controller model
  bool nullspace = true;
  int model_update_period = 3;
  double k_S_scale = 1.0;  ///< torque-loop tau_dot gain K_S of (11) scaled
};

struct PlantPassivityResult {
  double margin = 0.0;         ///< worst interval margin with V = V1 (38) (tank) or (31) (no tank)
  double margin_spring = 0.0;  ///< the same with V + 1/2 tau^T K^-1 tau (joint springs)
  double margin_drive = 0.0;   ///< ... + 1/2 dtheta^T B_theta dtheta - 1/2 dq^T B_theta dq (motors)
  double margin_loop =
      0.0;  ///< V as in `margin`, with the torque loop's -D_s tau_dot counted as a port
  double margin_elastic = 0.0;  ///< V + joint springs + motors, with the torque loop as a port
  double min_T = 1e9;           ///< tank energy
  double max_kc_change = 0.0;   ///< max |K_c(t) - K_c(0)|_F / |K_c(0)|_F
  double max_spring = 0.0;      ///< max 1/2 tau^T K^-1 tau [J]
  double work = 0.0;            ///< integral e_dot^T F_ext at the end [J]
  double T_end = 0.0;           ///< tank energy at the end [J]
  double tank_out = 0.0;        ///< energy the tank paid to the variable stiffness [J]
  double min_lambda_inv = 1e9;  ///< min eig(J M^-1 J^T) seen (singularity measure) [1/kg]
  Matrix6 K_move_start = Matrix6::Zero(),
          K_move_end = Matrix6::Zero();  ///< K_c when the reference starts / stops
};

// Random seeded force profile: three ramps up and down with random directions, 10..40 N.
void AddRandomForceProfile(unsigned seed, std::vector<ExternalWrenchScript>* wrenches) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double t = 0.2;
  for (int i = 0; i < 3; ++i) {
    Vector3 dir(U(rng), U(rng), U(rng));
    dir.normalize();
    const double mag = 10.0 + 30.0 * std::abs(U(rng));
    const double rise = 0.3 + 0.5 * std::abs(U(rng)), hold = 0.5 + std::abs(U(rng));
    ExternalWrenchScript up;
    up.frame = "tcp";
    up.kind = WrenchProfile::kRamp;
    up.start = t;
    up.duration = rise;
    up.wrench.head<3>() = mag * dir;
    ExternalWrenchScript down = up;
    down.start = t + rise + hold;
    down.wrench = -up.wrench;
    wrenches->push_back(up);
    wrenches->push_back(down);
    t = down.start + rise + 0.2 * std::abs(U(rng));
  }
}

// A force F (world axes) on the TCP ramped up over [t_on, t_on + rise] and down over
// [t_off, t_off + rise].
void AddHeldForce(const Vector3& F, double t_on, double t_off, double rise,
                  std::vector<ExternalWrenchScript>* wrenches) {
  ExternalWrenchScript up;
  up.frame = "tcp";
  up.kind = WrenchProfile::kRamp;
  up.start = t_on;
  up.duration = rise;
  up.wrench.head<3>() = F;
  ExternalWrenchScript down = up;
  down.start = t_off;
  down.wrench = -up.wrench;
  wrenches->push_back(up);
  wrenches->push_back(down);
}

Robot FixedBaseRobot(double stiffness_scale) {
  Robot robot = ToFixedBase(LoadBuiltinRobot(), Vector3::Zero());
  for (JointDrive& d : robot.drives) d.stiffness *= stiffness_scale;
  return robot;
}

// Closed loop on the plant with the desired pose moving along a line (so that Lambda(q), hence
// K_c(q), changes) and external forces on the TCP. The port power e_dot^T F_ext uses the plant's
// true TCP twist and wrench (trapezoid over each tick); V comes from the controller's diagnostics.
PlantPassivityResult RunPlantPassivity(const PlantPassivityCase& c) {
  const Robot robot = FixedBaseRobot(c.stiffness_scale);
  const int n = robot.model.njoints;
  PlantOptions po;
  po.friction = false;
  po.control_rate = c.control_rate;
  po.substeps = c.substeps;
  po.wrenches = c.wrenches;
  if (c.seed != 0) AddRandomForceProfile(c.seed, &po.wrenches);
  CascadeParams cp;
  cp.impedance.tank.enabled = c.tank;
  cp.impedance.tank.initial_energy = c.tank_initial_energy;
  cp.impedance.tank.delta = c.tank_delta;
  cp.impedance.gains.mode = c.mode;
  cp.model_update_period = c.model_update_period;
  cp.torque.k_S *= c.k_S_scale;
  if (!c.nullspace) {
    cp.impedance.nullspace.stiffness = 0.0;
    cp.impedance.nullspace.damping = 0.0;
  }
  Plant plant(robot, po);
  ControlCascade ctrl(robot, cp);
  plant.Reset(plant.RestState(robot.q_home));
  Measurement m;
  Command cmd;
  cmd.Resize(n);
  plant.Sense(&m);
  ctrl.Activate(m);

  const VectorX b_theta = robot.MotorInertia().cwiseQuotient((VectorX::Ones(n) + cp.torque.k_T));
  const VectorX K = robot.Stiffness();
  const int tcp = robot.model.tcp_frame;
  Matrix6X J(6, robot.model.nv);
  auto V = [&](const CascadeDiagnostics& d) {
    if (c.tank) return d.V1;
    return d.V1_kinetic + 0.5 * d.e_x.dot(d.K_c * d.e_x);  // (31)
  };
  auto Spring = [&]() {
    return 0.5 * plant.joint_torque().dot(plant.joint_torque().cwiseQuotient(K));
  };
  auto Drive = [&]() {
    const VectorX& dth = plant.state().dtheta;
    const auto dq = plant.state().v.tail(n);
    return 0.5 * (dth.dot(b_theta.cwiseProduct(dth)) - dq.dot(b_theta.cwiseProduct(dq)));
  };
  // The torque loop (11) makes the motor B_theta theta_dd + tau + D_s tau_dot = tau_d with
  // D_s = (I + K_T)^-1 K_S: besides the shaped inertia the link receives -D_s tau_dot, which the
  // rigid model behind V1 does not contain. Its power into the link: -dq^T D_s tau_dot.
  const VectorX D_s = cp.torque.k_S.cwiseQuotient(VectorX::Ones(n) + cp.torque.k_T);
  auto LoopPower = [&]() {
    const auto dq = plant.state().v.tail(n);
    const VectorX dtau = K.cwiseProduct(plant.state().dtheta - dq);
    return -dq.dot(D_s.cwiseProduct(dtau));
  };
  auto PortPower = [&](const CartesianReference& ref) {
    FrameJacobian(robot.model, plant.data(), tcp, ReferenceFrame::kWorld, J);
    return (J * plant.state().v - ref.V_D).dot(plant.ExternalWrenchOnTcp());
  };

  PlantPassivityResult r;
  const Isometry3 X0 = ctrl.diagnostics().X_WT;
  const Matrix6 K0 = ctrl.diagnostics().K_c;
  const double V0 = V(ctrl.diagnostics()), S0 = Spring(), D0 = Drive();
  const double dt = plant.control_dt();
  IntervalMargin m_v, m_spring, m_drive, m_loop, m_elastic;
  CartesianReference ref;
  ref.X_WD = X0;
  double work = 0.0, loop_work = 0.0;
  const int steps = static_cast<int>(std::lround(c.duration / dt));
  for (int k = 0; k < steps; ++k) {
    // quintic s from 0 to 1 over [t_move, t_move + T_move]
    const double x = std::clamp((k * dt - c.t_move) / c.T_move, 0.0, 1.0);
    const double s = x * x * x * (10 - 15 * x + 6 * x * x),
                 ds = 30 * x * x * (1 - x) * (1 - x) / c.T_move,
                 dds = 60 * x * (1 - x) * (1 - 2 * x) / (c.T_move * c.T_move);
    ref.X_WD.translation() = X0.translation() + c.L * s * c.path_dir;
    ref.V_D.head<3>() = c.L * ds * c.path_dir;
    ref.A_D.head<3>() = c.L * dds * c.path_dir;
    ctrl.SetCartesianReference(ref);
    const double p0 = PortPower(ref), l0 = LoopPower();
    EXPECT_EQ(plant.RunTick(ctrl, &m, &cmd), PlantStatus::kOk);
    work += 0.5 * dt * (p0 + PortPower(ref));
    loop_work += 0.5 * dt * (l0 + LoopPower());
    const CascadeDiagnostics& d = ctrl.diagnostics();
    const double M = work - (V(d) - V0), S = Spring() - S0, Dr = Drive() - D0;
    m_v.Add(M);
    m_spring.Add(M - S);
    m_drive.Add(M - S - Dr);
    m_loop.Add(M + loop_work);
    m_elastic.Add(M - S - Dr + loop_work);
    r.min_T = std::min(r.min_T, d.tank_energy);
    r.max_kc_change = std::max(r.max_kc_change, (d.K_c - K0).norm() / K0.norm());
    r.max_spring = std::max(r.max_spring, S + S0);
    if (k == static_cast<int>(std::lround(c.t_move / dt))) r.K_move_start = d.K_c;
    if (k == static_cast<int>(std::lround((c.t_move + c.T_move) / dt))) r.K_move_end = d.K_c;
    r.T_end = d.tank_energy;
    r.tank_out = d.tank_energy_out;
    r.min_lambda_inv = std::min(r.min_lambda_inv, d.lambda_inv_min);
  }
  r.margin = m_v.worst();
  r.margin_spring = m_spring.worst();
  r.margin_drive = m_drive.worst();
  r.margin_loop = m_loop.worst();
  r.margin_elastic = m_elastic.worst();
  r.work = work;
  return r;
}

// Energy pumping through the state-dependent stiffness K_c(q) (nominal mode,
// interpretation.md#table-2): a constant force F is applied while the reference moves 0.3 m along
// +y, over which Lambda(q) and with it K_c(q) grow along F; then F is released. Quasi-statically e
// = C F with the translational compliance C = [K_c^-1]_xyz, and over the hold the port work is F^T
// (C_end - C_start) F while (31) grows by 1/2 F^T (C_end - C_start) F: the margin of the cycle is
//   work - dV = -1/2 F^T (C_start - C_end) F  < 0  when the arm got stiffer along F.
PlantPassivityCase PumpingCase(bool tank, double T_move = 3.0) {
  PlantPassivityCase c;
  c.seed = 0;
  c.tank = tank;
  c.path_dir = Vector3::UnitY();
  c.L = 0.3;
  c.t_move = 1.0;
  c.T_move = T_move;
  c.duration = c.t_move + T_move + 1.5;
  AddHeldForce(40.0 * Vector3(0.67, 0.69, 0.29).normalized(), 0.2, c.t_move + T_move + 0.5, 0.5,
               &c.wrenches);
  return c;
}

double QuasiStaticPumpingMargin(const PlantPassivityCase& c, const PlantPassivityResult& r) {
  const Vector3 F = c.wrenches.front().wrench.head<3>();
  const Matrix3 C_start = r.K_move_start.inverse().topLeftCorner<3, 3>();
  const Matrix3 C_end = r.K_move_end.inverse().topLeftCorner<3, 3>();
  return -0.5 * F.dot((C_start - C_end) * F);
}

TEST(PlantPassivity, WithTankOverSeededRandomForces) {
  // Measured (docs/controllers.md, "Passivity on the plant"): V1 margin -0.019 .. -0.037 J. The
  // tank books the law's work at the motor rate (docs/interpretation.md#tank-port-rate), so it
  // pays for what the law puts into the joint springs and the motors, which V1 does not store:
  // the matching book is V1 + springs + motors with the torque loop's -D_s tau_dot as a port,
  // -0.0026 .. -0.0099 J (V1 + loop port alone: -0.013 .. -0.018 J; before the motor-rate
  // booking -0.003 .. -0.004 J, with the springs' work credited to the tank).
  for (unsigned seed = 1; seed <= 3; ++seed) {
    PlantPassivityCase c;
    c.seed = seed;
    const PlantPassivityResult r = RunPlantPassivity(c);
    EXPECT_GE(r.margin, -0.05) << "seed " << seed;
    EXPECT_GE(r.margin_elastic, -0.012) << "seed " << seed;
    EXPECT_GE(r.min_T, EnergyTankParams().epsilon - 1e-9) << "seed " << seed;
    EXPECT_GT(r.max_kc_change, 0.3) << "the profile must vary K_c(q) substantially";
  }
}

TEST(PlantPassivity, WithoutTankTheVaryingStiffnessPumpsEnergyOutOfThePort) {
  const PlantPassivityCase c = PumpingCase(false);
  const PlantPassivityResult r = RunPlantPassivity(c);
  const double predicted = QuasiStaticPumpingMargin(c, r);
  // The design premise: the arm gets stiffer along F, by enough for a clear violation.
  ASSERT_LT(predicted, -0.25);
  // 5x the tolerance of the with-tank tests, and the quasi-static energy balance.
  EXPECT_LT(r.margin, -0.25);
  EXPECT_NEAR(r.margin, predicted, 0.1 * std::abs(predicted));
}

TEST(PlantPassivity, WithTankTheSamePumpingProfileIsPassive) {
  const PlantPassivityCase c = PumpingCase(true);
  const PlantPassivityResult r = RunPlantPassivity(c);
  EXPECT_GE(r.margin, -0.05);
  EXPECT_GE(r.min_T, EnergyTankParams().epsilon - 1e-9);
  // The tank, not a switched-off stiffness, paid for it: the variable part stayed on (the tank
  // never ran low) and delivered at least the pumped energy.
  EXPECT_GT(r.min_T, EnergyTankParams().epsilon + EnergyTankParams().band);
  EXPECT_GT(r.tank_out, 0.8 * std::abs(QuasiStaticPumpingMargin(c, r)));
}

TEST(PlantPassivity, WithTankRunningDryThePumpingProfileStaysPassive) {
  // T(0) = 0.3 J and delta = 0.02 (little refill) < the ~0.6 J the variable stiffness draws on
  // this profile: the valve gamma closes smoothly and the rest of the hold runs on K_c_const.
  PlantPassivityCase c = PumpingCase(true);
  c.tank_initial_energy = 0.3;
  c.tank_delta = 0.02;
  const PlantPassivityResult r = RunPlantPassivity(c);
  // Measured: margin -2e-5 J (delta = 0.02 leaves most of the dissipation as slack), min T 0.109 J.
  EXPECT_GE(r.margin, -0.05);
  EXPECT_GE(r.min_T, EnergyTankParams().epsilon - 1e-6);
  // The case exercises the valve: T reached the switching band and the tank paid less than the
  // free variable stiffness would have drawn.
  EXPECT_LT(r.min_T, EnergyTankParams().epsilon + EnergyTankParams().band);
  EXPECT_LT(r.tank_out, 0.6 * std::abs(QuasiStaticPumpingMargin(c, r)));
}

// Where the with-tank residual comes from (prints a table; not a pass/fail test):
//   orbitank_control_tests --gtest_also_run_disabled_tests --gtest_filter='*ResidualStudy*'
TEST(PlantPassivity, DISABLED_ResidualStudy) {
  struct Variant {
    const char* name;
    PlantPassivityCase c;
  };
  std::vector<Variant> vs;
  vs.push_back({"baseline (4 kHz, RK4 x2, K x1, null space on, model every 3rd)", {}});
  {
    Variant v{"plant RK4 x8", {}};
    v.c.substeps = 8;
    vs.push_back(v);
  }
  {
    Variant v{"control 8 kHz", {}};
    v.c.control_rate = 8000;
    vs.push_back(v);
  }
  {
    Variant v{"control 16 kHz", {}};
    v.c.control_rate = 16000;
    vs.push_back(v);
  }
  {
    Variant v{"model every tick", {}};
    v.c.model_update_period = 1;
    vs.push_back(v);
  }
  {
    Variant v{"null space off", {}};
    v.c.nullspace = false;
    vs.push_back(v);
  }
  {
    Variant v{"K x10", {}};
    v.c.stiffness_scale = 10;
    vs.push_back(v);
  }
  {
    Variant v{"K x100, K_S x0.1, 16 kHz", {}};
    v.c.stiffness_scale = 100;
    v.c.k_S_scale = 0.1;
    v.c.control_rate = 16000;
    vs.push_back(v);
  }
  {
    Variant v{"K_S x0.5", {}};
    v.c.k_S_scale = 0.5;
    vs.push_back(v);
  }
  {
    Variant v{"K_S x2", {}};
    v.c.k_S_scale = 2;
    vs.push_back(v);
  }
  {
    Variant v{"reference at rest (L = 0)", {}};
    v.c.L = 0.0;
    vs.push_back(v);
  }
  {
    Variant v{"K x10, null space off", {}};
    v.c.stiffness_scale = 10;
    v.c.nullspace = false;
    vs.push_back(v);
  }
  for (const Variant& v : vs) {
    for (unsigned seed = 0; seed <= 3; ++seed) {  // 0: the pumping profile with the tank
      PlantPassivityCase c = v.c;
      if (seed == 0) {
        c = PumpingCase(true);
        c.control_rate = v.c.control_rate;
        c.substeps = v.c.substeps;
        c.stiffness_scale = v.c.stiffness_scale;
        c.nullspace = v.c.nullspace;
        c.model_update_period = v.c.model_update_period;
        c.k_S_scale = v.c.k_S_scale;
        if (v.c.L == 0.0) continue;
      }
      c.seed = seed;
      const PlantPassivityResult r = RunPlantPassivity(c);
      std::printf(
          "%-44s seed %u: V1 %+.5f  +spring %+.5f  +motors %+.5f  loop as port %+.5f  max spring "
          "%.4f  dKc %.2f\n",
          v.name, seed, r.margin, r.margin_spring, r.margin_drive, r.margin_loop, r.max_spring,
          r.max_kc_change);
      // What docs/controllers.md concludes from the table: the 0.05 J V1 tolerance and the 0.01 J
      // loop-as-port tolerance hold for every variant, not only at the default gains.
      EXPECT_GE(r.margin, -0.05) << v.name << ", seed " << seed;
      EXPECT_GE(r.margin_loop, -0.01) << v.name << ", seed " << seed;
    }
  }
}

// The residual of the pumping profile with the tank against the speed of the reference:
//   orbitank_control_tests --gtest_also_run_disabled_tests
//   --gtest_filter='*PumpingResidualVsSpeed*'
TEST(PlantPassivity, DISABLED_PumpingResidualVsSpeed) {
  for (double T_move : {1.5, 3.0, 6.0, 12.0}) {
    const PlantPassivityCase c = PumpingCase(true, T_move);
    const PlantPassivityResult r = RunPlantPassivity(c);
    std::printf(
        "T_move %5.1f s: V1 %+.5f  loop as port %+.5f  tank paid %.3f J, min T %.3f J  (no-tank "
        "quasi-static %+.4f)\n",
        T_move, r.margin, r.margin_loop, r.tank_out, r.min_T, QuasiStaticPumpingMargin(c, r));
    // With Phi the residual no longer grows with the square of the reference speed.
    EXPECT_GE(r.margin, -0.005) << "T_move " << T_move;
  }
}

// The reference moving 0.15 m outward (+x, into the stretched arm; docs/controllers.md). With the
// former singularity floor 1e-3 the loop rang and the tank was drained to 0; with 1e-2 the tank
// stays in [epsilon, T_max] (the margins of a few J are the reference running away from an arm
// that cannot follow, printed for the record):
//   orbitank_control_tests --gtest_also_run_disabled_tests
//   --gtest_filter='*OutwardTowardsTheStretchedArm*'
TEST(PlantPassivity, DISABLED_OutwardTowardsTheStretchedArm) {
  const char* names[] = {"no tank",
                         "tank",
                         "tank, constant K_c",
                         "tank, no force",
                         "tank, 20 N",
                         "tank, no force, L = 0.05 m",
                         "tank, no force, L = 0.10 m"};
  for (int variant = 0; variant < 7; ++variant) {
    const bool tank = variant != 0;
    PlantPassivityCase c = PumpingCase(tank);
    if (variant == 2) c.mode = ImpedanceGainMode::kConstant;  // K_c = Table 2 for all q
    c.path_dir = Vector3::UnitX();
    c.L = 0.15;
    c.wrenches.clear();
    const double f = (variant == 3 || variant >= 5) ? 0.0 : variant == 4 ? 20.0 : 40.0;
    if (variant >= 5) c.L = 0.05 * (variant - 4);
    AddHeldForce(f * Vector3(0.8, 0.5, 0.3).normalized(), 0.2, 4.5, 0.5, &c.wrenches);
    const PlantPassivityResult r = RunPlantPassivity(c);
    std::printf(
        "%-27s: margin %+.4f  min T %.4f  max |K_c - K_c(0)| / |K_c(0)| %.1f  min eig(J M^-1 J^T) "
        "%.2e\n",
        names[variant], r.margin, r.min_T, r.max_kc_change, r.min_lambda_inv);
    if (tank) {
      EXPECT_GE(r.min_T, EnergyTankParams().epsilon - 1e-9) << names[variant];
    }
  }
}

}  // namespace
}  // namespace orbitank
