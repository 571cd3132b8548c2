// Injected faults in the plant: every kind does what docs/scenarios.md#faults says, only in its
// window and only on its channel / joint, reproducibly, and the stage allocates nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

constexpr double kDt = 1.0 / 4000.0;

// A plant whose motors turn at constant commanded torque: every reading changes every tick.
struct Bench {
  explicit Bench(const std::vector<Fault>& faults, PlantOptions o = PlantOptions{})
      : plant(LoadBuiltinRobot(), o) {
    plant.SetFaults(faults);
    PlantState s = plant.RestState(plant.robot().q_home);
    s.dtheta.setConstant(0.05);
    s.v.tail(7).setConstant(0.05);
    plant.Reset(s);
    cmd.Resize(7);
    cmd.u.setConstant(3.0);
  }
  // Sense at the current time, then step.
  Measurement Tick() {
    Measurement m;
    plant.Sense(&m);
    plant.Step(cmd);
    return m;
  }
  Plant plant;
  Command cmd;
};

Fault SensorFault(FaultKind kind, FaultChannel c, int joint, double start, double duration) {
  Fault f;
  f.kind = kind;
  f.channel = c;
  f.joint = joint;
  f.start = start;
  f.duration = duration;
  return f;
}

// Readings of both plants, tick by tick, with and without the fault.
struct Pair {
  Measurement clean, faulty;
};
std::vector<Pair> Record(const std::vector<Fault>& faults, int ticks) {
  Bench a({}), b(faults);
  std::vector<Pair> out;
  for (int k = 0; k < ticks; ++k) out.push_back({a.Tick(), b.Tick()});
  return out;
}

bool InWindow(const Fault& f, double t) { return f.ActiveAt(t); }

TEST(FaultStage, NaNOnlyOnItsJointChannelAndWindow) {
  const Fault f = SensorFault(FaultKind::kNaN, FaultChannel::kTau, 2, 10 * kDt, 5 * kDt);
  int nans = 0;
  for (const Pair& p : Record({f}, 30)) {
    const bool on = InWindow(f, p.clean.t);
    EXPECT_EQ(std::isnan(p.faulty.tau[1]), on) << p.clean.t;
    nans += on;
    for (int j = 0; j < 7; ++j) {
      EXPECT_EQ(p.faulty.theta[j], p.clean.theta[j]);
      if (j != 1) {
        EXPECT_EQ(p.faulty.tau[j], p.clean.tau[j]);
      }
    }
    if (!on) {
      EXPECT_EQ(p.faulty.tau[1], p.clean.tau[1]);
    }
  }
  EXPECT_EQ(nans, 5);
}

TEST(FaultStage, DropoutHoldsAndFlagsOnlyWhenAsked) {
  for (bool flag : {true, false}) {
    Fault f = SensorFault(FaultKind::kDropout, FaultChannel::kTheta, 3, 10 * kDt, 8 * kDt);
    f.flag = flag;
    const std::vector<Pair> r = Record({f}, 30);
    const double held = r[9].faulty.theta[2];  // the last fresh sample
    for (const Pair& p : r) {
      const bool on = InWindow(f, p.clean.t);
      EXPECT_EQ(p.faulty.theta[2], on ? held : p.clean.theta[2]);
      EXPECT_EQ(p.faulty.Stale(2, Measurement::kStaleTheta), on && flag);
      EXPECT_EQ(p.faulty.stale_joints & ~Measurement::StaleBit(2, Measurement::kStaleTheta), 0u);
    }
    EXPECT_NE(r[15].clean.theta[2], held);  // the motor did move meanwhile
  }
}

TEST(FaultStage, StuckFreezesAtOnsetValueOnEveryJoint) {
  const Fault f = SensorFault(FaultKind::kStuck, FaultChannel::kDtau, 0, 5 * kDt, 10 * kDt);
  const std::vector<Pair> r = Record({f}, 25);
  for (const Pair& p : r) {
    const bool on = InWindow(f, p.clean.t);
    for (int j = 0; j < 7; ++j)
      EXPECT_EQ(p.faulty.dtau[j], on ? r[5].clean.dtau[j] : p.clean.dtau[j]);
    EXPECT_EQ(p.faulty.stale_joints, 0u);
  }
}

TEST(FaultStage, BiasSpikesNoiseSaturation) {
  Fault bias = SensorFault(FaultKind::kBias, FaultChannel::kTheta, 1, 0.0, 10 * kDt);
  bias.magnitude = 0.01;
  Fault spikes = SensorFault(FaultKind::kSpikes, FaultChannel::kTau, 4, 0.0, 400 * kDt);
  spikes.magnitude = 50.0;
  spikes.probability = 0.1;
  Fault noise = SensorFault(FaultKind::kNoise, FaultChannel::kDtheta, 5, 0.0, 400 * kDt);
  noise.magnitude = 0.2;
  Fault sat = SensorFault(FaultKind::kSaturation, FaultChannel::kTau, 6, 0.0, 400 * kDt);
  sat.magnitude = 1e-3;
  const std::vector<Pair> r = Record({bias, spikes, noise, sat}, 400);
  int n_spikes = 0;
  double sum2 = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    const Pair& p = r[k];
    EXPECT_NEAR(p.faulty.theta[0] - p.clean.theta[0], k < 10 ? 0.01 : 0.0, 1e-12);
    const double ds = p.faulty.tau[3] - p.clean.tau[3];
    EXPECT_TRUE(ds == 0.0 || std::abs(std::abs(ds) - 50.0) < 1e-9) << ds;
    n_spikes += ds != 0.0;
    sum2 += std::pow(p.faulty.dtheta[4] - p.clean.dtheta[4], 2);
    EXPECT_LE(std::abs(p.faulty.tau[5]), 1e-3);
    EXPECT_EQ(p.faulty.tau[5], std::clamp(p.clean.tau[5], -1e-3, 1e-3));
  }
  EXPECT_GT(n_spikes, 20);  // ~40 expected of 400 at p = 0.1
  EXPECT_LT(n_spikes, 65);
  EXPECT_NEAR(std::sqrt(sum2 / 400.0), 0.2, 0.03);
}

TEST(FaultStage, ExtraDelayReadsAnOlderSample) {
  Fault f = SensorFault(FaultKind::kDelay, FaultChannel::kTheta, 7, 20 * kDt, 20 * kDt);
  f.delay_ticks = 6;
  const std::vector<Pair> r = Record({f}, 50);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const bool on = InWindow(f, r[k].clean.t);
    EXPECT_EQ(r[k].faulty.theta[6], on ? r[k - 6].clean.theta[6] : r[k].clean.theta[6]) << k;
    EXPECT_EQ(r[k].faulty.theta[5], r[k].clean.theta[5]);
  }
}

TEST(FaultStage, IntermittentLosesSamplesAtRandomReproducibly) {
  Fault f = SensorFault(FaultKind::kIntermittent, FaultChannel::kTau, 1, 0.0, 1.0);
  f.probability = 0.3;
  f.flag = true;
  const std::vector<Pair> r = Record({f}, 300), r2 = Record({f}, 300);
  int lost = 0;
  for (std::size_t k = 1; k < r.size(); ++k) {
    const bool stale = r[k].faulty.Stale(0, Measurement::kStaleTau);
    EXPECT_EQ(r[k].faulty.tau[0], stale ? r[k - 1].faulty.tau[0] : r[k].clean.tau[0]);
    EXPECT_EQ(r2[k].faulty.tau[0], r[k].faulty.tau[0]);  // seeded
    lost += stale;
  }
  EXPECT_GT(lost, 60);
  EXPECT_LT(lost, 120);
}

TEST(FaultStage, NavigationDropoutAndWrenchFaults) {
  Fault nav = SensorFault(FaultKind::kDropout, FaultChannel::kNavigation, 0, 5 * kDt, 10 * kDt);
  nav.flag = true;
  Fault nan = SensorFault(FaultKind::kNaN, FaultChannel::kNavigation, 0, 20 * kDt, 2 * kDt);
  Fault ft = SensorFault(FaultKind::kBias, FaultChannel::kWrench, 0, 0.0, 30 * kDt);
  ft.component = 3;
  ft.magnitude = 7.0;
  const std::vector<Pair> r = Record({nav, nan, ft}, 30);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const Pair& p = r[k];
    const bool drop = InWindow(nav, p.clean.t);
    EXPECT_EQ(p.faulty.stale_navigation, drop);
    if (drop) {
      EXPECT_EQ(p.faulty.X_WB.matrix(), r[4].clean.X_WB.matrix());
      EXPECT_EQ(p.faulty.V_B, r[4].clean.V_B);
    } else if (InWindow(nan, p.clean.t)) {
      EXPECT_TRUE(std::isnan(p.faulty.X_WB.translation().x()));
      EXPECT_TRUE(std::isnan(p.faulty.V_B[3]));
    } else {
      EXPECT_EQ(p.faulty.X_WB.matrix(), p.clean.X_WB.matrix());
    }
    EXPECT_EQ(p.faulty.F_sensor[2], p.clean.F_sensor[2] + 7.0);
    EXPECT_EQ(p.faulty.F_sensor[0], p.clean.F_sensor[0]);
  }
  EXPECT_NE(r[12].clean.V_B, r[4].clean.V_B);
}

TEST(FaultStage, LockedMotorStopsAndStaysAtRest) {
  Fault f;
  f.kind = FaultKind::kLock;
  f.joint = 4;
  f.start = 10 * kDt;
  f.duration = 40 * kDt;
  PlantOptions o;
  o.friction = false;  // released, 3 Nm turn the motor again
  Bench b({f}, o);
  for (int k = 0; k < 80; ++k) {
    const double t = b.plant.time();
    const double before = b.plant.state().theta[3];
    b.Tick();
    ASSERT_EQ(b.plant.status(), PlantStatus::kOk);
    const bool on = f.ActiveAt(t);
    if (on) {
      EXPECT_EQ(b.plant.state().dtheta[3], 0.0);
      EXPECT_EQ(b.plant.state().theta[3], before);
    } else if (k > 60) {
      EXPECT_NE(b.plant.state().dtheta[3], 0.0);  // released: 3 Nm accelerates it again
    }
    EXPECT_NE(b.plant.state().dtheta[2], 0.0);
  }
}

TEST(FaultStage, LimpLimitAndScaleOnTheAppliedTorque) {
  std::vector<Fault> faults(3);
  faults[0].kind = FaultKind::kLimp;
  faults[0].joint = 1;
  faults[1].kind = FaultKind::kTorqueLimit;
  faults[1].joint = 2;
  faults[1].magnitude = 1.0;
  faults[2].kind = FaultKind::kTorqueScale;
  faults[2].joint = 3;
  faults[2].magnitude = 0.25;
  for (Fault& f : faults) f.start = 5 * kDt;
  Bench b(faults);
  for (int k = 0; k < 40; ++k) {
    const double t = b.plant.time();
    b.Tick();
    const VectorX& u = b.plant.applied_torque();
    const bool on = faults[0].ActiveAt(t);
    if (k < 2) continue;  // the rate limit lets the 3 Nm in over the first ticks
    EXPECT_EQ(u[0], on ? 0.0 : 3.0);
    EXPECT_EQ(u[1], on ? 1.0 : 3.0);
    EXPECT_EQ(u[2], on ? 0.75 : 3.0);
    EXPECT_EQ(u[3], 3.0);
    EXPECT_EQ(b.plant.active_faults(), on ? 0b111u : 0u);
  }
}

TEST(FaultStage, ValidationNamesTheFault) {
  Plant plant(LoadBuiltinRobot(), PlantOptions{});
  Fault f;
  f.kind = FaultKind::kLock;
  f.joint = 8;
  try {
    plant.SetFaults({Fault{}, f});
    FAIL() << "joint 8 of 7 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("faults[1].joint"), std::string::npos) << e.what();
  }
  Fault d;
  d.kind = FaultKind::kDelay;  // delay_ticks 0
  EXPECT_THROW(plant.SetFaults({d}), ConfigError);
  Fault s;
  s.kind = FaultKind::kTorqueScale;
  s.magnitude = 1.5;
  EXPECT_THROW(plant.SetFaults({s}), ConfigError);
  Fault w;
  w.kind = FaultKind::kStuck;
  w.flag = true;
  EXPECT_THROW(plant.SetFaults({w}), ConfigError);
  Fault dur;
  dur.duration = 0.0;
  EXPECT_THROW(plant.SetFaults({dur}), ConfigError);
}

TEST(FaultStage, SenseAndStepAllocateNothingWithFaults) {
  std::vector<Fault> faults;
  for (FaultKind k : {FaultKind::kNaN, FaultKind::kDropout, FaultKind::kStuck, FaultKind::kBias,
                      FaultKind::kSpikes, FaultKind::kNoise, FaultKind::kDelay,
                      FaultKind::kIntermittent, FaultKind::kSaturation}) {
    for (FaultChannel c : {FaultChannel::kTau, FaultChannel::kNavigation, FaultChannel::kWrench}) {
      Fault f = SensorFault(k, c, 0, 0.0, 1.0);
      if (!f.NotApplicable("magnitude")) f.magnitude = 1.0;  // (where the kind uses it)
      if (!f.NotApplicable("delay_ticks")) f.delay_ticks = 3;
      f.flag = k == FaultKind::kDropout || k == FaultKind::kIntermittent;
      faults.push_back(f);
    }
  }
  for (FaultKind k :
       {FaultKind::kLock, FaultKind::kLimp, FaultKind::kTorqueLimit, FaultKind::kTorqueScale}) {
    Fault f;
    f.kind = k;
    f.joint = 1 + static_cast<int>(faults.size()) % 7;
    if (!f.NotApplicable("magnitude")) f.magnitude = 0.5;
    faults.push_back(f);
  }
  Bench b(faults);
  b.Tick();
  Measurement m;
  m.Resize(7);
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    b.plant.Sense(&m);
    ASSERT_EQ(b.plant.Step(b.cmd), PlantStatus::kOk) << k;
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace orbitank
