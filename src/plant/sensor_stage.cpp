#include "sensor_stage.hpp"

namespace orbitank::plant {
namespace {

// Wrench of the environment on the robot distal to the sensor, about the sensor origin, sensor
// axes (the inertia of the tool between sensor and contact is not subtracted).
Vector6 WristWrench(const PlantModel& m, const PlantData& d) {
  const Isometry3& X_WS = d.data.X_WF[m.ft_frame];
  Vector6 F_W = Vector6::Zero();
  for (std::size_t i = 0; i < m.sites.size(); ++i) {
    if (!m.sites[i].distal_to_ft) continue;
    const Vector6& F = d.sites[i].F;
    const Vector3 r = d.data.X_WF[m.sites[i].frame].translation() - X_WS.translation();
    F_W.head<3>() += F.head<3>();
    F_W.tail<3>() += F.tail<3>() + r.cross(F.head<3>());
  }
  Vector6 F_S;
  F_S.head<3>() = X_WS.linear().transpose() * F_W.head<3>();
  F_S.tail<3>() = X_WS.linear().transpose() * F_W.tail<3>();
  return F_S;
}

}  // namespace

void IdealMeasurement(const PlantModel& m, PlantData* d) {
  const PlantState& s = d->state;
  Measurement& ideal = d->ideal;
  ideal.t = s.t;
  ideal.theta = s.theta;
  ideal.dtheta = s.dtheta;
  ideal.tau = d->tau;
  // The rate of (3) with the accelerations of the last RK stage.
  for (int j = 0; j < m.n; ++j) {
    ideal.dtau[j] =
        m.joint.TorqueRate(j, s.dtheta[j], s.v[m.jv + j], d->last_ddth[j], d->last_ddq[m.jv + j]);
  }
  ideal.X_WB = d->data.X_WB[0];
  if (m.floating) {
    ideal.V_B = s.v.head<6>();
  } else {
    ideal.V_B.setZero();
  }
  ideal.has_wrench = m.ft_frame >= 0;
  ideal.F_sensor.setZero();
  if (m.ft_frame >= 0) ideal.F_sensor = WristWrench(m, *d);
}

void Sense(const PlantModel& m, PlantData* d, Measurement* out) {
  const int n = m.n;
  if (out->theta.size() != n || out->dtheta.size() != n || out->tau.size() != n ||
      out->dtau.size() != n) {
    out->Resize(n);  // the only allocation, on a wrongly sized Measurement
  }
  if (d->sensed_tick != d->tick) {  // one new sample per control tick
    IdealMeasurement(m, d);
    d->sensors.Sample(d->ideal, &d->last_sample);
    d->faults.ApplySensors(&d->last_sample);  // injected sensor faults (fault_stage.hpp)
    d->sensed_tick = d->tick;
  }
  *out = d->last_sample;  // same sizes: Eigen assigns in place, no allocation
}

}  // namespace orbitank::plant
