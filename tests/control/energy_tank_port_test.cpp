// The energy tank port (32)-(35): its bookings of the held forces' work, the re-basing at a
// reference jump, the (34) booking of a task-inertia update, the valve and its status bits.
#include "orbitank/control/energy_tank_port.hpp"

#include <gtest/gtest.h>

#include "orbitank/interface/controller.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

constexpr double kDt = 2.5e-4;

// One tick of a law at TCP position p (no rotation), reference at rest at the origin.
struct Tick {
  Isometry3 X_WT = Isometry3::Identity();
  Isometry3 X_WD = Isometry3::Identity();
  Vector6 V_D = Vector6::Zero();
  Vector6 e_dot = Vector6::Zero();
  Vector6 port = Vector6::Zero();  // the twist error at the motor rate, if motor_rate
  bool motor_rate = false;         // else the motors move with the links
  double U = 0.0;
  TankPortSample sample() const { return {X_WT, X_WD, V_D, e_dot, U, motor_rate ? port : e_dot}; }
};

Tick At(const Vector3& p, double k_const) {
  Tick t;
  t.X_WT.translation() = p;
  t.U = 0.5 * k_const * p.squaredNorm();
  return t;
}

Vector6 Wrench(double fx, double fy, double fz) {
  Vector6 f = Vector6::Zero();
  f << fx, fy, fz, 0.0, 0.0, 0.0;
  return f;
}

TEST(EnergyTankPort, BooksTheWorkOfTheHeldForcesOverTheMeasuredDisplacement) {
  EnergyTankPort port{EnergyTankParams()};
  port.Reset(Matrix6::Identity());
  const double k = 400.0;
  const Vector3 dX(2e-4, -1e-4, 3e-4);
  // The booking integrates the twist error over the tick (trapezoid of its ends, damping at the
  // end): a constant twist dX / dt moves the TCP by exactly dX.
  Tick t0 = At(Vector3(0.01, 0.0, 0.0), k);
  t0.e_dot.head<3>() = dX / kDt;
  std::uint32_t status = 0;
  const Vector6 F_var = Wrench(-3.0, 0.5, 0.0);
  EXPECT_EQ(port.Gamma(t0.sample(), F_var, kDt, &status), 1.0);  // full tank: valve open
  const Vector6 F_damp = Wrench(-2.0, 0.0, 1.0), F_const = Wrench(-k * 0.01, 0.0, 0.0);
  const Vector6 scale = (Vector6() << 0.5, 0.5, 0.5, 1.0, 1.0, 1.0).finished();  // clamp active
  port.Report(t0.sample(), F_damp, F_var, F_const, 0.8, scale);
  const double T0 = port.tank().energy();
  Tick t1 = At(t0.X_WT.translation() + dX, k);
  t1.e_dot = t0.e_dot;
  port.Gamma(t1.sample(), F_var, kDt, &status);
  // Independent evaluation of the bookings with the applied (scaled, valved) forces.
  const double p_diss = -0.5 * F_damp.head<3>().dot(dX) / kDt;
  const double p_out = (0.5 * (0.8 * F_var + F_const).head<3>().dot(dX) + (t1.U - t0.U)) / kDt;
  EXPECT_NEAR(port.p_diss(), p_diss, 1e-12 * std::abs(p_diss));
  EXPECT_NEAR(port.p_out(), p_out, 1e-9 * std::abs(p_out));
  EXPECT_GT(p_diss, 0.0);
  EXPECT_NEAR(port.tank().energy() - T0, kDt * (p_diss - p_out), 1e-14);  // sigma = delta = 1
  EXPECT_EQ(status, 0u);
}

// The law's torque J^T F acts on the motors, which move faster than the link estimate while the
// joint springs wind up (docs/interpretation.md#tank-port-rate): the damping is credited with
// the work it does at the motor rate, not with e_dot^T D e_dot of the link-side twist.
TEST(EnergyTankPort, BooksTheDampingAtTheMotorRateNotAtTheLinkRate) {
  EnergyTankPort port{EnergyTankParams()};
  port.Reset(Matrix6::Identity());
  Tick t0 = At(Vector3::Zero(), 0.0);
  t0.e_dot.head<3>() = Vector3(-0.1, 0.0, 0.0);
  t0.port = t0.e_dot;
  t0.motor_rate = true;
  std::uint32_t status = 0;
  port.Gamma(t0.sample(), Vector6::Zero(), kDt, &status);
  const Vector6 F_damp = Wrench(20.0, 0.0, 0.0);  // -D e_dot with D = 200
  port.Report(t0.sample(), F_damp, Vector6::Zero(), Vector6::Zero(), 1.0, Vector6::Ones());
  Tick t1 = t0;
  t1.port.head<3>() = Vector3(-0.04, 0.0, 0.0);  // the spring deflection takes 0.06 m/s
  port.Gamma(t1.sample(), Vector6::Zero(), kDt, &status);
  EXPECT_NEAR(port.p_diss(), 20.0 * 0.04, 1e-12);  // not 20 * 0.1 = 2 W
  EXPECT_NEAR(port.tank().energy() - EnergyTankParams().initial_energy, kDt * 0.8, 1e-12);
}

TEST(EnergyTankPort, AReferenceJumpIsNotChargedToTheTank) {
  EnergyTankPort port{EnergyTankParams()};
  port.Reset(Matrix6::Identity());
  Tick t0 = At(Vector3(0.0, 0.0, 0.0), 400.0);
  std::uint32_t status = 0;
  port.Gamma(t0.sample(), Vector6::Zero(), kDt, &status);
  port.Report(t0.sample(), Wrench(-5, 0, 0), Wrench(-5, 0, 0), Wrench(-5, 0, 0), 1.0,
              Vector6::Ones());
  const double T0 = port.tank().energy();
  // A 1 cm step of the reference with zero reference twist: re-based, nothing booked.
  Tick t1 = t0;
  t1.X_WD.translation().x() = 0.01;
  t1.X_WT.translation().x() = 1e-4;
  t1.U = 0.5 * 400.0 * 0.0099 * 0.0099;
  port.Gamma(t1.sample(), Vector6::Zero(), kDt, &status);
  EXPECT_EQ(port.tank().energy(), T0);
  // The same kind of motion of the reference, explained by its own twist, is booked.
  t1.V_D[0] = 1e-3 / kDt;
  t1.e_dot[0] = -t1.V_D[0];  // TCP at rest, reference moving: e_dot = -V_D at both ends
  Tick t2 = t1;
  port.Report(t1.sample(), Wrench(-5, 0, 0), Wrench(-5, 0, 0), Wrench(-5, 0, 0), 1.0,
              Vector6::Ones());
  t2.X_WD.translation().x() += 1e-3;
  port.Gamma(t2.sample(), Vector6::Zero(), kDt, &status);
  EXPECT_NE(port.tank().energy(), T0);
  // Relative motion -1 mm along x: the damping force's -F_damp.dX = -20 W is no dissipation;
  // it is booked as outflow, with the springs' 40 W (tank_booking.hpp).
  EXPECT_EQ(port.p_diss(), 0.0);
  const double dX = -1e-3;  // relative displacement over the tick
  EXPECT_NEAR(port.p_out(), ((-5.0 * dX) + (-5.0 - 5.0) * dX) / kDt, 1e-9);
}

TEST(EnergyTankPort, ATaskInertiaUpdateIsBookedAsHalfEdLambdaDotEd) {
  EnergyTankPort port{EnergyTankParams()};
  const Matrix6 L0 = 2.0 * Matrix6::Identity();
  port.Reset(L0);
  Tick t = At(Vector3::Zero(), 400.0);
  t.e_dot << 0.1, -0.2, 0.05, 0.3, 0.0, -0.1;
  std::uint32_t status = 0;
  port.Gamma(t.sample(), Vector6::Zero(), kDt, &status);
  port.Report(t.sample(), Vector6::Zero(), Vector6::Zero(), Vector6::Zero(), 1.0, Vector6::Ones());
  Matrix6 L1 = L0;
  L1(0, 0) = 3.0;
  L1(1, 2) = L1(2, 1) = 0.5;
  port.InertiaUpdated(L1);
  port.Gamma(t.sample(), Vector6::Zero(), kDt, &status);  // no motion: only the (34) term
  const double expected = 0.5 * t.e_dot.dot((L1 - L0) * t.e_dot) / kDt;
  EXPECT_NEAR(port.p_out(), expected, 1e-12 * std::abs(expected));
  // Booked once: the next tick without an update books nothing.
  port.Report(t.sample(), Vector6::Zero(), Vector6::Zero(), Vector6::Zero(), 1.0, Vector6::Ones());
  port.Gamma(t.sample(), Vector6::Zero(), kDt, &status);
  EXPECT_EQ(port.p_out(), 0.0);
}

TEST(EnergyTankPort, ValveClosesNearEpsilonAndReportsIt) {
  EnergyTankParams p;
  p.initial_energy = 0.12;  // inside the valve band above epsilon = 0.1 J
  EnergyTankPort port(p);
  port.Reset(Matrix6::Identity());
  const Tick t = At(Vector3::Zero(), 400.0);
  std::uint32_t status = 0;
  Tick moving = t;
  moving.e_dot[0] = -1.0;
  const double g = port.Gamma(moving.sample(), Wrench(-10, 0, 0), kDt, &status);
  EXPECT_GT(g, 0.0);
  EXPECT_LT(g, 1.0);
  EXPECT_EQ(port.tank().last_gamma(), g);
  EXPECT_NE(status & kControlTankEmpty, 0u);
  // Disabled: the valve is open and nothing is booked or reported.
  p.enabled = false;
  EnergyTankPort off(p);
  off.Reset(Matrix6::Identity());
  std::uint32_t s2 = 0;
  EXPECT_EQ(off.Gamma(moving.sample(), Wrench(-10, 0, 0), kDt, &s2), 1.0);
  EXPECT_EQ(s2, 0u);
}

TEST(EnergyTankPort, ADeficitIsReported) {
  EnergyTankPort port{EnergyTankParams()};  // T(0) = 2 J
  port.Reset(Matrix6::Identity());
  Tick t0 = At(Vector3::Zero(), 0.0);
  t0.e_dot[0] = 1e-2 / kDt;
  std::uint32_t status = 0;
  port.Gamma(t0.sample(), Vector6::Zero(), kDt, &status);
  // A huge held constant force doing work against the motion: 1e5 N over 1 cm = 1 kJ out.
  port.Report(t0.sample(), Vector6::Zero(), Vector6::Zero(), Wrench(1e5, 0, 0), 1.0,
              Vector6::Ones());
  Tick t1 = At(Vector3(0.01, 0.0, 0.0), 0.0);
  t1.e_dot = t0.e_dot;
  port.Gamma(t1.sample(), Vector6::Zero(), kDt, &status);
  EXPECT_NE(status & kControlTankDeficit, 0u);
  EXPECT_GT(port.tank().deficit(), 0.0);
}

TEST(EnergyTankPort, GammaAndReportAllocateNothing) {
  EnergyTankPort port{EnergyTankParams()};
  port.Reset(Matrix6::Identity());
  Tick t = At(Vector3(0.01, 0.0, 0.0), 400.0);
  std::uint32_t status = 0;
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    t.X_WT.translation().x() += 1e-5;
    port.InertiaUpdated(Matrix6::Identity());
    const double g = port.Gamma(t.sample(), Wrench(-1, 0, 0), kDt, &status);
    port.Report(t.sample(), Wrench(-1, 0, 0), Wrench(-1, 0, 0), Wrench(-1, 0, 0), g,
                Vector6::Ones());
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace orbitank
