// Invariants of the full free-floating plant (built-in robot): with friction and damping off and
// u = 0 total energy and momentum are conserved; with friction, damping, actuation and external
// wrenches the energy ledger closes: E(t) - E(0) = W_act + W_ext - D_fric - D_damp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

// A moving initial state: base twist and joint rates, motors moving with the links (dtheta = dq)
// and the springs at rest, so the motion starts smooth.
PlantState MovingState(const Plant& plant) {
  const Robot& robot = plant.robot();
  PlantState s = plant.RestState(robot.q_home);
  s.v.head<6>() << 0.01, -0.02, 0.015, 0.02, -0.01, 0.03;
  const double rates[7] = {0.2, -0.15, 0.25, 0.2, -0.3, 0.25, 0.3};
  for (int j = 0; j < 7; ++j) {
    s.v[6 + j] = rates[j];
    s.dtheta[j] = rates[j];
  }
  return s;
}

TEST(PlantConservation, EnergyAndMomentumWithoutFrictionAndDamping) {
  PlantOptions options;
  options.friction = false;
  options.joint_damping = false;
  Plant plant(LoadBuiltinRobot(), options);
  plant.Reset(MovingState(plant));
  const double E0 = plant.energy().Total();
  const Vector6 h0 = plant.TotalMomentum();
  ASSERT_GT(E0, 0.1);
  Command cmd;
  cmd.Resize(7);  // u = 0
  double max_dE = 0.0, max_dh_lin = 0.0, max_dh_ang = 0.0;
  const int ticks = static_cast<int>(10.0 / plant.control_dt());
  for (int k = 0; k < ticks; ++k) {
    ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk) << plant.last_error();
    if (k % 40 == 0 || k + 1 == ticks) {
      max_dE = std::max(max_dE, std::abs(plant.energy().Total() - E0));
      const Vector6 h = plant.TotalMomentum();
      max_dh_lin = std::max(max_dh_lin, (h.head<3>() - h0.head<3>()).norm());
      max_dh_ang = std::max(max_dh_ang, (h.tail<3>() - h0.tail<3>()).norm());
    }
  }
  EXPECT_NEAR(plant.time(), 10.0, 1e-9);
  EXPECT_LE(max_dE / E0, 1e-8) << "relative energy drift";
  EXPECT_LE(max_dh_lin / h0.head<3>().norm(), 1e-8) << "relative linear momentum drift";
  EXPECT_LE(max_dh_ang / h0.tail<3>().norm(), 1e-8) << "relative angular momentum drift";
  // The ledger agrees: nothing supplied, nothing dissipated.
  EXPECT_EQ(plant.energy().NetInput(), 0.0);
  // The base quaternion stays unit norm.
  EXPECT_NEAR(plant.state().q.segment<4>(3).norm(), 1.0, 1e-14);
}

// u(t): smooth multi-sine torques that make the motors stick and slip.
void SineCommand(double t, Command* cmd) {
  for (int j = 0; j < 7; ++j) {
    cmd->u[j] = (14.0 - 1.2 * j) * std::sin(2.0 * M_PI * (0.7 + 0.3 * j) * t) +
                3.0 * std::sin(2.0 * M_PI * 5.0 * t + j);
  }
}

double LedgerScale(const EnergyLedger& e) {
  return std::max({std::abs(e.Total()), std::abs(e.actuator_work), std::abs(e.external_work),
                   e.friction_dissipation, e.damping_dissipation, e.contact_dissipation, 1e-3});
}

void CheckBalance(FrictionModel model, double seconds, int substeps = 2) {
  Robot robot = LoadBuiltinRobot();
  for (JointDrive& d : robot.drives) d.joint_damping = 2.0;
  PlantOptions options;
  options.friction_model = model;
  options.substeps = substeps;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kPulse;
  w.start = 0.3;
  w.duration = 0.4;
  w.wrench << 5.0, -3.0, 2.0, 0.5, 0.2, -0.4;
  options.wrenches.push_back(w);
  ExternalWrenchScript r = w;
  r.kind = WrenchProfile::kRamp;
  r.frame = robot.model.frames[robot.model.tcp_frame].name;
  r.start = 0.1;
  r.duration = 0.6;
  options.wrenches.push_back(r);
  Plant plant(robot, options);
  plant.Reset(MovingState(plant));
  Command cmd;
  cmd.Resize(7);
  double worst = 0.0;
  int sticks = 0, slips = 0;
  const int ticks = static_cast<int>(seconds / plant.control_dt());
  for (int k = 0; k < ticks; ++k) {
    SineCommand(plant.time(), &cmd);
    ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk) << plant.last_error();
    sticks += plant.step_info().stick_events;
    slips += plant.step_info().slip_events;
    const EnergyLedger& e = plant.energy();
    worst = std::max(worst, std::abs(e.Residual()) / LedgerScale(e));
  }
  const EnergyLedger& e = plant.energy();
  EXPECT_GT(e.actuator_work != 0.0, 0);
  EXPECT_GT(e.friction_dissipation, 0.0);
  EXPECT_GT(e.damping_dissipation, 0.0);
  EXPECT_NE(e.external_work, 0.0);
  EXPECT_LE(worst, 1e-6) << "energy balance residual, relative";
  if (model == FrictionModel::kStickSlip) {
    EXPECT_GT(sticks, 0) << "the test should exercise sticking";
    EXPECT_GT(slips, 0) << "the test should exercise breakaway";
  }
}

TEST(PlantConservation, EnergyBalanceClosesWithStickSlipFriction) {
  CheckBalance(FrictionModel::kStickSlip, 2.0);
}

TEST(PlantConservation, EnergyBalanceClosesWithLuGreFriction) {
  // The LuGre bristle dynamics are stiff (rate sigma0 |w| / g(w) ~ 1e4 1/s at 0.3 rad/s): RK4 at
  // 8 kHz is stable but inaccurate there; at 32 kHz the balance closes (docs/plant.md).
  CheckBalance(FrictionModel::kLuGre, 1.0, 8);
}

TEST(PlantConservation, EnergyBalanceClosesWithSmoothFriction) {
  CheckBalance(FrictionModel::kSmooth, 1.0);
}

// RK4 of the whole system (2 substeps) conserves the energy to 1e-8 relative over 1 s; the
// multirate step interpolates g(q) with the other slow terms, O(H^3) (docs/plant.md
// "Integrator"; measured 4.0e-7).
void CheckFixedBaseEnergy(PlantIntegrator integrator, double tolerance) {
  PlantOptions options;
  options.integrator = integrator;
  options.substeps = integrator == PlantIntegrator::kRk4 ? 2 : 7;
  options.friction = false;
  options.joint_damping = false;
  Plant plant(LoadBuiltinRobot(BaseType::kFixed), options);
  PlantState s = plant.RestState(plant.robot().q_home);
  // RestState balances gravity through the springs: K (theta - q) = g(q).
  plant.Reset(s);
  Command hold;
  hold.Resize(7);
  hold.u = plant.joint_torque();  // motors hold the spring torque: static equilibrium
  s.u = hold.u;                   // already applied (no torque-rate ramp)
  plant.Reset(s);
  for (int k = 0; k < 400; ++k) ASSERT_EQ(plant.Step(hold), PlantStatus::kOk);
  EXPECT_LT(plant.state().v.cwiseAbs().maxCoeff(), 1e-9) << "rest state is an equilibrium";
  // Now let it swing with u = 0 from a moving state; gravity potential is in the ledger.
  s.v.setConstant(0.2);
  s.dtheta = s.v;
  s.u.setZero();
  plant.Reset(s);
  const double E0 = plant.energy().Total();
  double max_dE = 0.0;
  Command zero;
  zero.Resize(7);
  for (int k = 0; k < 4000; ++k) {
    ASSERT_EQ(plant.Step(zero), PlantStatus::kOk) << plant.last_error();
    max_dE = std::max(max_dE, std::abs(plant.energy().Total() - E0));
  }
  const double scale =
      std::abs(plant.energy().kinetic_links) + std::abs(plant.energy().gravity_potential);
  EXPECT_LE(max_dE / scale, tolerance);
}

TEST(PlantConservation, FixedBaseWithGravityConservesEnergyRk4) {
  CheckFixedBaseEnergy(PlantIntegrator::kRk4, 1e-8);
}

TEST(PlantConservation, FixedBaseWithGravityConservesEnergyMultirate) {
  CheckFixedBaseEnergy(PlantIntegrator::kMultirate, 1e-6);
}

}  // namespace
}  // namespace orbitank
