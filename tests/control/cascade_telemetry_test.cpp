// ControlCascade's telemetry (cascade_telemetry.cpp): the storage and port the passivity metrics
// use, and log channels that fill exactly the values they declare, without allocating.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

/// The cascade after a few closed-loop ticks towards a 2 cm offset.
struct Loop {
  explicit Loop(const CascadeParams& cp)
      : robot(LoadBuiltinRobot()), plant(robot, PlantOptions()), ctrl(robot, cp) {
    plant.Reset(plant.RestState(robot.q_home));
    cmd.Resize(robot.model.njoints);
    plant.Sense(&m);
    ctrl.Activate(m);
    CartesianReference ref;
    ref.X_WD = ctrl.diagnostics().X_WT;
    ref.X_WD.translation().x() += 0.02;
    ctrl.SetCartesianReference(ref);
    for (int k = 0; k < 40; ++k) plant.RunTick(ctrl, &m, &cmd, nullptr);
  }
  Robot robot;
  Plant plant;
  ControlCascade ctrl;
  Measurement m;
  Command cmd;
};

int Total(const std::vector<TelemetryChannel>& channels) {
  int total = 0;
  for (const auto& c : channels) {
    EXPECT_TRUE(c.suffixes.empty() || static_cast<int>(c.suffixes.size()) == c.size) << c.name;
    total += c.size;
  }
  return total;
}

TEST(CascadeTelemetry, LogFillsExactlyTheDeclaredValuesWithoutAllocating) {
  Loop loop{CascadeParams()};
  const Telemetry* t = loop.ctrl.telemetry();
  ASSERT_NE(t, nullptr);
  const int total = Total(t->Channels());
  const int n = loop.robot.model.njoints;
  EXPECT_EQ(total, 6 + 6 + 2 * n + 8 + 6 + 2 + 3 + 6 + 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values(static_cast<std::size_t>(total) + 4, nan);
  TelemetrySample sample;
  {
    testing::AllocationCounter counter;
    t->Log(values.data());
    t->Sample(&sample);
    EXPECT_EQ(counter.count(), 0u);
  }
  for (int i = 0; i < total; ++i) EXPECT_TRUE(std::isfinite(values[i])) << i;
  for (int i = total; i < total + 4; ++i) EXPECT_TRUE(std::isnan(values[i])) << i;
  const CascadeDiagnostics& d = loop.ctrl.diagnostics();
  EXPECT_EQ(values[0], d.e_x[0]);
  EXPECT_EQ(values[6], d.e_dot[0]);
  EXPECT_EQ(values[12], d.tau_d[0]);
  EXPECT_EQ(values[12 + 2 * n], d.tank_energy);
  // The stiffness eigenvalues: K_c - lambda I is singular at both ends of the spectrum.
  const double lo = values[total - 12], hi = values[total - 11];
  EXPECT_GT(lo, 0.0);
  EXPECT_LE(lo, hi);
  for (double lambda : {lo, hi}) {
    const Matrix6 A = d.K_c - lambda * Matrix6::Identity();
    EXPECT_NEAR(A.determinant() / std::pow(hi, 6), 0.0, 1e-9) << lambda;
  }
  // The principal values of the translation and rotation blocks, ascending: each block minus
  // lambda I is singular, and their sum is the block's trace.
  for (const auto& [first, block] :
       {std::pair<int, Matrix3>{total - 9, d.K_c.topLeftCorner<3, 3>()},
        std::pair<int, Matrix3>{total - 6, d.K_c.bottomRightCorner<3, 3>()}}) {
    const double k1 = values[first], k2 = values[first + 1], k3 = values[first + 2];
    EXPECT_GT(k1, 0.0);
    EXPECT_LE(k1, k2);
    EXPECT_LE(k2, k3);
    EXPECT_NEAR(k1 + k2 + k3, block.trace(), 1e-9 * k3);
    for (double lambda : {k1, k2, k3})
      EXPECT_NEAR((block - lambda * Matrix3::Identity()).determinant() / std::pow(k3, 3), 0.0, 1e-9)
          << lambda;
  }
  // The supervisor's columns: nominal, no failed drive, nothing bridged.
  EXPECT_EQ(values[total - 3], static_cast<double>(loop.ctrl.supervisor().state()));
  EXPECT_EQ(values[total - 3], 0.0);
  EXPECT_EQ(values[total - 2], 0.0);
  EXPECT_EQ(values[total - 1], 0.0);
}

TEST(CascadeTelemetry, StorageIsV1WithTheTankAndV31WithoutIt) {
  Loop with_tank{CascadeParams()};
  TelemetrySample s;
  with_tank.ctrl.telemetry()->Sample(&s);
  const CascadeDiagnostics& d = with_tank.ctrl.diagnostics();
  EXPECT_TRUE(s.has_storage);
  EXPECT_TRUE(s.has_tank);
  EXPECT_EQ(s.storage, d.V1);
  EXPECT_EQ(s.tank_energy, d.tank_energy);
  EXPECT_TRUE(s.port_velocity.isApprox(d.e_dot));
  EXPECT_GT(s.port_velocity.norm(), 0.0);

  CascadeParams no_tank;
  no_tank.impedance.tank.enabled = false;
  Loop without{no_tank};
  without.ctrl.telemetry()->Sample(&s);
  const CascadeDiagnostics& e = without.ctrl.diagnostics();
  EXPECT_TRUE(s.has_storage);
  EXPECT_FALSE(s.has_tank);
  // (31): kinetic energy plus the spring energy of the actual stiffness.
  EXPECT_NEAR(s.storage, e.V1_kinetic + 0.5 * e.e_x.dot(e.K_c * e.e_x), 1e-12);
}

TEST(CascadeTelemetry, PositionModeHasNoStorage) {
  CascadeParams cp;
  cp.initial_mode = ControlMode::kPosition;
  Loop loop{cp};
  TelemetrySample s;
  loop.ctrl.telemetry()->Sample(&s);
  EXPECT_FALSE(s.has_storage);
  EXPECT_FALSE(s.has_tank);
  EXPECT_EQ(s.storage, 0.0);
  EXPECT_EQ(s.port_velocity.norm(), 0.0);
}

}  // namespace
}  // namespace orbitank
