#include "actuation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace orbitank::plant {

bool AcceptCommand(const PlantModel& m, const Command& cmd, PlantData* d) {
  if (cmd.u.size() != m.n) {
    std::snprintf(d->error.data(), d->error.size(),
                  "plant: t = %.6f s: command has %d torques, the robot has %d joints", d->state.t,
                  static_cast<int>(cmd.u.size()), m.n);
    return false;
  }
  for (int j = 0; j < m.n; ++j) {
    if (!std::isfinite(cmd.u[j])) {
      std::snprintf(d->error.data(), d->error.size(),
                    "plant: t = %.6f s: command u[%d] (%s) is not finite; step rejected",
                    d->state.t, j, m.model().joint_names[j].c_str());
      return false;
    }
  }
  return true;
}

void HoldMotorTorque(const PlantModel& m, const Command& cmd, PlantData* d) {
  for (int j = 0; j < m.n; ++j) {
    double u = cmd.u[j];
    if (std::abs(u) > m.u_max[j]) {
      u = std::clamp(u, -m.u_max[j], m.u_max[j]);
      d->info.torque_saturated = true;
    }
    const double du_lim = m.du_max[j] * m.control_dt;
    const double du = u - d->state.u[j];
    if (std::abs(du) > du_lim) {
      u = d->state.u[j] + std::clamp(du, -du_lim, du_lim);
      d->info.rate_limited = true;
    }
    d->u[j] = u;
  }
  d->state.u = d->u;
}

void ApplyActuatorFaults(const PlantModel& m, PlantData* d) {
  if (d->faults.empty()) return;
  d->faults.ApplyActuators(d->state.t, d->u, &d->locked);
  d->state.u = d->u;  // what the motor applies
  PlantState& s = d->state;
  for (int j = 0; j < m.n; ++j) {
    if (!d->locked[static_cast<std::size_t>(j)] || s.dtheta[j] == 0.0) continue;
    d->ledger.friction_dissipation += 0.5 * m.B[j] * s.dtheta[j] * s.dtheta[j];
    s.dtheta[j] = 0.0;
    s.slip[j] = 0.0;
  }
}

void HoldBaseTorque(const PlantModel& m, PlantData* d) {
  d->tau_B.setZero();
  if (m.floating && d->attitude.enabled()) {
    d->tau_B = d->attitude.Torque(d->data.X_WB[0].linear(), d->state.v.segment<3>(3),
                                  &d->info.base_torque_saturated);
  }
}

double MotorStage(const PlantModel& m, PlantData* d) {
  const MotorFriction& friction = m.friction;
  double power_friction = 0.0;
  for (int j = 0; j < m.n; ++j) {
    if (d->locked[static_cast<std::size_t>(j)]) {
      // Brake engaged: it reacts whatever the motor and the spring apply (theta_dd = 0).
      d->tauf_s[j] = d->u[j] - d->tau_s[j];
      d->zdot_s[j] = 0.0;
      d->ddth_s[j] = 0.0;
      continue;
    }
    const double w = d->stage.dtheta[j];
    double tf = 0.0, zd = 0.0;
    switch (friction.law(j)) {
      case FrictionLaw::kNone:
        break;
      case FrictionLaw::kSmooth:
        tf = friction.SmoothTorque(j, w);
        break;
      case FrictionLaw::kLuGre:
        friction.LuGre(j, w, d->stage.z[j], &zd, &tf);
        break;
      case FrictionLaw::kStickSlip:
        if (d->slip[j] == 0.0) {
          // Stuck: static friction balances the motor exactly (theta_dd = 0, dtheta = 0).
          d->tauf_s[j] = d->u[j] - d->tau_s[j];
          d->zdot_s[j] = 0.0;
          d->ddth_s[j] = 0.0;
          continue;
        }
        tf = friction.SlipTorque(j, w, d->slip[j]);
        break;
    }
    d->tauf_s[j] = tf;
    d->zdot_s[j] = zd;
    // (1) u = B theta_dd + tau + tau_f
    d->ddth_s[j] = (d->u[j] - d->tau_s[j] - tf) / m.B[j];
    // Power into the friction element minus the rate of the stored bristle energy (LuGre).
    power_friction += tf * w;
    if (friction.law(j) == FrictionLaw::kLuGre) {
      power_friction -= friction.params(j).curve.lugre_sigma0 * d->stage.z[j] * zd;
    }
  }
  return power_friction;
}

void BreakAway(const PlantModel& m, double h, PlantData* d) {
  PlantState& s = d->state;
  for (int j = 0; j < m.n; ++j) {
    if (!m.friction.hybrid(j) || s.slip[j] != 0.0 || d->locked[static_cast<std::size_t>(j)]) {
      continue;
    }
    const double tau_j = m.joint.Torque(j, s.theta[j], s.q[m.jq + j], s.dtheta[j], s.v[m.jv + j]);
    const double load = d->u[j] - tau_j;
    if (std::abs(load) > m.friction.params(j).curve.stiction) {
      s.slip[j] = load > 0.0 ? 1.0 : -1.0;
      ++d->info.slip_events;
    }
  }
  for (int j = 0; j < m.n; ++j) {
    if (m.friction.law(j) != FrictionLaw::kLuGre) continue;
    const double w = s.dtheta[j];
    if (m.friction.params(j).curve.lugre_sigma0 * std::abs(w) * h >
        2.0 * m.friction.StribeckCurve(j, w)) {
      d->info.lugre_stiff = true;
    }
  }
}

void StickOrSlip(const PlantModel& m, PlantData* d) {
  PlantState& s = d->state;
  for (int j = 0; j < m.n; ++j) {
    if (!m.friction.hybrid(j) || s.slip[j] == 0.0 || d->locked[static_cast<std::size_t>(j)]) {
      continue;
    }
    const double w = s.dtheta[j];
    if (w * s.slip[j] > 0.0) continue;
    // The load if the motor were held (dtheta = 0).
    const double tau_j = m.joint.Torque(j, s.theta[j], s.q[m.jq + j], 0.0, s.v[m.jv + j]);
    const double load = d->u[j] - tau_j;
    if (std::abs(load) <= m.friction.params(j).curve.stiction) {
      d->ledger.friction_dissipation += 0.5 * m.B[j] * w * w;
      // Removing the motor rate changes the damping torque; its energy is accounted in the
      // next stage evaluations (the state is continuous from here on).
      s.dtheta[j] = 0.0;
      s.slip[j] = 0.0;
      ++d->info.stick_events;
    } else {
      s.slip[j] = w != 0.0 ? (w > 0.0 ? 1.0 : -1.0) : (load > 0.0 ? 1.0 : -1.0);
    }
  }
}

}  // namespace orbitank::plant
