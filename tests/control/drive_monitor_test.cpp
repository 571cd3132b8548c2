// DriveMonitor on synthetic drives: a drive whose whole command is eaten by friction is healthy
// when the command has no friction compensation, a drive whose torque does not arrive is limp.
#include "orbitank/control/drive_monitor.hpp"

#include <gtest/gtest.h>

namespace orbitank {
namespace {

constexpr double kDt = 2.5e-4;

/// One drive creeping at 0.014 rad/s (above the lock rate) with a constant command u and no
/// link torque: the motor does not accelerate, so the residual settles at -(u - tau_f_hat).
/// Returns the failures declared after 0.2 s.
int FailuresAfterCreep(double u, bool compensated) {
  const VectorX B = VectorX::Constant(1, 2.0), stiction = VectorX::Constant(1, 7.5);
  DriveMonitor monitor(B, stiction, DriveMonitorParams{});
  monitor.SetFrictionCompensated(compensated);
  const VectorX dtheta = VectorX::Constant(1, 0.014), tau = VectorX::Zero(1),
                cmd = VectorX::Constant(1, u), tau_f_hat = VectorX::Zero(1);
  for (int k = 0; k < 800; ++k) monitor.Update(dtheta, tau, cmd, tau_f_hat, k * kDt, kDt);
  return monitor.failed_count() + monitor.weak_count();
}

TEST(DriveMonitor, FrictionEatingAnUncompensatedCommandIsNoFailure) {
  // 7.4 Nm against a 7.5 Nm stiction, no friction observer: a healthy drive breaking away.
  EXPECT_EQ(FailuresAfterCreep(7.4, /*compensated=*/false), 0);
  // The same residual with a friction estimate in the command: the torque did not arrive.
  EXPECT_EQ(FailuresAfterCreep(7.4, /*compensated=*/true), 1);
}

TEST(DriveMonitor, LimpDriveIsStillFoundWithoutFrictionCompensation) {
  // 60 Nm commanded, none of it arrives: far more than friction can absorb.
  EXPECT_EQ(FailuresAfterCreep(60.0, /*compensated=*/false), 1);
}

}  // namespace
}  // namespace orbitank
