// FaultSupervisor on synthetic readings: what is bridged, for how long, and when it holds.
#include "orbitank/control/fault_supervisor.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "orbitank/common/error.hpp"
#include "orbitank/interface/controller.hpp"

namespace orbitank {
namespace {

constexpr double kDt = 2.5e-4;
constexpr int kN = 3;

// Three joints turning at 0.2 rad/s with a torque rising at 10 Nm/s.
struct Stream {
  Measurement At(int k) const {
    Measurement m;
    m.Resize(kN);
    m.t = k * kDt;
    for (int j = 0; j < kN; ++j) {
      m.theta[j] = 0.1 * j + 0.2 * m.t;
      m.dtheta[j] = 0.2;
      m.tau[j] = 1.0 + 10.0 * m.t;
      m.dtau[j] = 10.0;
    }
    m.X_WB.translation() = Vector3(0.01 * m.t, 0.0, 0.0);
    m.V_B[0] = 0.01;
    return m;
  }
};

FaultSupervisor Make(SupervisorParams p = SupervisorParams{}) {
  const VectorX ones = VectorX::Ones(kN);
  return FaultSupervisor(kN, -3.0 * ones, 3.0 * ones, 100.0 * ones, ones, ones, p);
}

TEST(FaultSupervisor, PlausibleReadingsPassUnchanged) {
  FaultSupervisor s = Make();
  Stream st;
  for (int k = 0; k < 400; ++k) {
    const Measurement m = st.At(k);
    ASSERT_TRUE(s.Check(m, kDt));
    EXPECT_EQ(s.clean().theta, m.theta);
    EXPECT_EQ(s.clean().tau, m.tau);
    EXPECT_EQ(s.clean().X_WB.matrix(), m.X_WB.matrix());
    EXPECT_EQ(s.state(), SupervisorState::kNominal);
    EXPECT_EQ(s.status_bits(), 0u);
  }
}

TEST(FaultSupervisor, NaNAndSpikeAreBridgedByThePrediction) {
  FaultSupervisor s = Make();
  Stream st;
  for (int k = 0; k < 200; ++k) {
    Measurement m = st.At(k);
    const Measurement truth = m;
    if (k == 100) m.tau[1] = std::nan("");
    if (k == 101) m.tau[1] += 50.0;  // spike
    if (k == 102) m.theta[2] = std::nan("");
    ASSERT_TRUE(s.Check(m, kDt));
    EXPECT_TRUE(s.clean().theta.allFinite() && s.clean().tau.allFinite());
    EXPECT_NEAR(s.clean().tau[1], truth.tau[1], 10.0 * 3 * kDt + 1e-12) << k;  // held
    EXPECT_NEAR(s.clean().theta[2], truth.theta[2], 1e-6) << k;
    const bool bridged = k >= 100 && k <= 102;
    EXPECT_EQ(s.state(), bridged ? SupervisorState::kDegraded : SupervisorState::kNominal) << k;
    EXPECT_EQ((s.status_bits() & kControlBadInput) != 0, k == 100 || k == 102) << k;
  }
}

TEST(FaultSupervisor, StaleFlagIsBridgedAndALongBridgeHolds) {
  FaultSupervisor s = Make();
  Stream st;
  int k = 0;
  for (; k < 10; ++k) s.Check(st.At(k), kDt);
  // Flagged dropout of the motor rate: bridged up to max_bridge_time, then the latched hold.
  for (; k < 10 + 0.1 / kDt - 1; ++k) {
    Measurement m = st.At(k);
    m.stale_joints = Measurement::StaleBit(0, Measurement::kStaleDtheta);
    s.Check(m, kDt);
    EXPECT_EQ(s.state(), SupervisorState::kDegraded) << k;
  }
  Measurement m = st.At(k++);
  m.stale_joints = Measurement::StaleBit(0, Measurement::kStaleDtheta);
  s.Check(m, kDt);
  EXPECT_EQ(s.state(), SupervisorState::kSafeHold);
  for (int i = 0; i < 10; ++i) s.Check(st.At(k++), kDt);
  EXPECT_EQ(s.state(), SupervisorState::kSafeHold);  // latched
  EXPECT_TRUE(s.status_bits() & kControlSafeHold);
  s.Reset();
  s.Check(st.At(k), kDt);
  EXPECT_EQ(s.state(), SupervisorState::kNominal);
}

TEST(FaultSupervisor, HeldAngleAndTorqueBiasLeaveTheirRatesIntegral) {
  for (int channel : {0, 2}) {
    FaultSupervisor s = Make();
    Stream st;
    const Measurement hold = st.At(100);
    int first_bridged = -1;
    for (int k = 0; k < 600; ++k) {
      Measurement m = st.At(k);
      if (k >= 100 && channel == 0) m.theta[1] = hold.theta[1];  // stuck encoder, no flag
      if (k >= 100 && channel == 2) m.tau[1] += 12.0;            // bias step
      s.Check(m, kDt);
      if (first_bridged < 0 && (s.bridged_joints() & Measurement::StaleBit(1, channel))) {
        first_bridged = k;
      }
    }
    // Stuck at 0.2 rad/s: frozen for more than 20 ticks, while the rate says it moved by half
    // the tolerance (1e-3 rad); the bias at once. Then bridged too long: the hold.
    EXPECT_EQ(first_bridged, channel == 0 ? 121 : 100);
    EXPECT_EQ(s.state(), SupervisorState::kSafeHold);
  }
}

TEST(FaultSupervisor, NavigationDropoutIsExtrapolated) {
  FaultSupervisor s = Make();
  Stream st;
  Measurement held = st.At(50);
  for (int k = 0; k < 2000; ++k) {
    Measurement m = st.At(k);
    const bool drop = k >= 50 && k < 50 + 0.5 / kDt;
    if (drop) {
      m.X_WB = held.X_WB;
      m.V_B = held.V_B;
      m.stale_navigation = true;
    }
    s.Check(m, kDt);
    EXPECT_NEAR(s.clean().X_WB.translation().x(), st.At(k).X_WB.translation().x(), 1e-9) << k;
    EXPECT_EQ(s.navigation_bridged(), drop);
    EXPECT_NE(s.state(), SupervisorState::kSafeHold);
  }
}

TEST(FaultSupervisor, SaturatedWristSensorIsReported) {
  FaultSupervisor s = Make();
  Stream st;
  for (int k = 0; k < 100; ++k) {
    Measurement m = st.At(k);
    m.has_wrench = true;
    m.F_sensor << 0.01 * k, 1.0 + 0.1 * k, 0, 0, 0, 0;
    if (k >= 50) m.F_sensor[1] = 5.0;  // clipped
    s.Check(m, kDt);
    EXPECT_EQ(s.wrench_saturated(), k >= 50 + 20) << k;
  }
  EXPECT_EQ(s.state(), SupervisorState::kDegraded);
}

TEST(FaultSupervisor, RejectsBadParameters) {
  SupervisorParams p;
  p.max_bridge_time = 0.0;
  EXPECT_THROW(Make(p), ConfigError);
  p = SupervisorParams{};
  p.drives.limp_ratio = 1.5;
  EXPECT_THROW(Make(p), ConfigError);
}

}  // namespace
}  // namespace orbitank
