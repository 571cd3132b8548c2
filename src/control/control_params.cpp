// Validation of the control parameter structs: one Validate per struct, naming the failing key by
// its schema path (the keys of Visit). The components' constructors call these, and so does the
// scenario check (orbitank check), so both reject the same values with the same message.
#include <cmath>

#include "orbitank/control/control_cascade.hpp"

namespace orbitank {

void JointTorqueControllerParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckPerJoint("k_t", k_T, ctx);
  for (double v : k_T) at.Check(v > -1.0, "k_t", "every K_T must be > -1, got ", v);
  at.CheckPerJoint("k_s", k_S, ctx);
  for (double v : k_S) at.Check(v >= 0.0, "k_s", "every K_S must be >= 0, got ", v);
  at.CheckAtLeast("dtau_filter_hz", dtau_filter_cutoff_hz, 0.0);
  if (ctx.control_rate_hz > 0.0)
    at.Check(dtau_filter_cutoff_hz < ctx.control_rate_hz / 2.0, "dtau_filter_hz",
             "must be below half the control rate");
}

void FrictionObserverParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  const double limit = ctx.control_rate_hz > 0.0 ? ctx.control_rate_hz / 4.0 : INFINITY;
  at.Check(std::isfinite(frequency_hz) && frequency_hz > 0.0 && frequency_hz < limit,
           "observer_frequency_hz", "must be in (0, rate_hz/4), got ", frequency_hz);
  at.CheckPositive("observer_damping_ratio", zeta_o);
  at.CheckAtLeast("observer_standstill_velocity", standstill_velocity, 0.0);
  at.CheckAtLeast("observer_standstill_effort", standstill_effort, 0.0);
  at.CheckPositive("observer_leak_time", leak_time);
  at.CheckPerJoint("max_estimate", max_estimate, ctx, true);
  for (double v : max_estimate) at.Check(v >= 0.0, "max_estimate", "must be >= 0, got ", v);
  at.CheckPerJoint("motor_inertia", motor_inertia, ctx, true);
  for (double v : motor_inertia) at.Check(v > 0.0, "motor_inertia", "must be > 0, got ", v);
}

void JointPositionControllerParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckPerJoint("k_d", k_D, ctx);
  at.CheckPositive("position_bandwidth_hz", bandwidth_hz);
  at.CheckPositive("position_damping_ratio", zeta_p);
  for (const auto& [key, gains, name] :
       {std::tuple{"k_p", &K_P, "K_P"}, std::tuple{"k_i", &K_I, "K_I"},
        std::tuple{"d_p", &D_P, "D_P"}, std::tuple{"integral_limit", &integral_limit, "limit"}}) {
    at.CheckPerJoint(key, *gains, ctx, true);
    for (double v : *gains) at.Check(v >= 0.0, key, "every ", name, " must be >= 0, got ", v);
  }
}

void InverseKinematicsParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckPositive("ik_damping", damping);
  at.CheckPositive("ik_singular_region", singular_region);
  at.CheckPositive("ik_gain", task_gain);
  at.CheckAtLeast("ik_posture_gain", posture_gain, 0.0);
  at.Check(std::isfinite(limit_margin) && limit_margin >= 0.0 && limit_margin < 0.5,
           "ik_limit_margin", "must be in [0, 0.5), got ", limit_margin);
  at.CheckAtLeast("ik_limit_gain", limit_gain, 0.0);
  at.CheckAtLeast("ik_navigation_time", navigation_time, 0.0);
  at.CheckPerJoint("q_posture", q_posture, ctx, true);
  at.CheckPerJoint("max_joint_rate", max_joint_rate, ctx, true);
  for (double v : max_joint_rate) at.Check(v > 0.0, "max_joint_rate", "must be > 0, got ", v);
}

void NullspaceParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckAtLeast("nullspace_stiffness", stiffness, 0.0);
  at.CheckAtLeast("nullspace_damping", damping, 0.0);
  at.CheckPerJoint("q_n", q_n, ctx, true);
}

void ImpedanceGainParams::Validate(const ParamPath& at, const ParamContext&) const {
  for (int i = 0; i < 6; ++i) {
    at.Check(std::isfinite(stiffness[i]) && stiffness[i] > 0.0, "stiffness", "component ", i,
             " must be > 0, got ", stiffness[i]);
    at.Check(std::isfinite(damping_ratio[i]) && damping_ratio[i] > 0.0 && damping_ratio[i] <= 5.0,
             "damping_ratio", "component ", i, " must be in (0, 5], got ", damping_ratio[i]);
  }
  at.Check(std::isfinite(k_const_scale) && k_const_scale > 0.0 && k_const_scale <= 10.0,
           "k_const_scale", "must be in (0, 10], got ", k_const_scale);
  if (use_explicit_K_const) {
    at.Check(IsSpd(K_const), "K_const", "must be symmetric positive definite");
  }
}

void EnergyTankParams::Validate(const ParamPath& at, const ParamContext&) const {
  at.Check(std::isfinite(epsilon) && epsilon > 0.0, "epsilon", "must be > 0 J, got ", epsilon);
  at.Check(std::isfinite(band) && band > 0.0, "band", "must be > 0 J, got ", band);
  at.Check(std::isfinite(initial_energy) && initial_energy > epsilon, "initial_energy",
           "must exceed epsilon (", epsilon, " J), got ", initial_energy);
  at.Check(std::isfinite(max_energy) && max_energy >= initial_energy, "max_energy",
           "must be >= initial_energy (", initial_energy, " J), got ", max_energy);
  // The two valve bands must not overlap.
  at.Check(max_energy - band > epsilon + band, "max_energy", "must exceed epsilon + 2 band (",
           epsilon + 2.0 * band, " J), got ", max_energy);
  at.Check(delta > 0.0 && delta <= 1.0, "delta", "must be in (0, 1], got ", delta);
}

void CartesianImpedanceParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  gains.Validate(at, ctx);
  nullspace.Validate(at, ctx);
  tank.Validate(at / "tank", ctx);
  at.Check(singularity_floor > 0.0 && singularity_floor < 1.0, "singularity_floor",
           "must be in (0, 1), got ", singularity_floor);
  at.CheckPositive("max_force", max_force);
  at.CheckPositive("max_moment", max_moment);
}

void CascadeParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.Check(model_update_period >= 1 && model_update_period <= 100, "model_divider",
           "must be in [1, 100], got ", model_update_period);
  impedance.Validate(at, ctx);
  torque.Validate(at, ctx);
  position.Validate(at, ctx);
  ik.Validate(at, ctx);
  friction.Validate(at, ctx);
  at.CheckAtLeast("mode_blend_time", mode_blend_time, 0.0);
  at.CheckAtLeast("reconfigure_blend_time", reconfigure_blend_time, 0.0);
  at.CheckAtLeast("hold_damping", hold_damping, 0.0);
  supervisor.Validate(at / "supervisor", ctx);
  for (const auto& [key, v] : {std::pair{"max_motor_torque", &max_motor_torque},
                               std::pair{"max_torque_rate", &max_torque_rate},
                               std::pair{"max_link_torque", &max_link_torque}}) {
    at.CheckPerJoint(key, *v, ctx, true);
    for (double x : *v) at.Check(x > 0.0, key, "must be > 0, got ", x);
  }
}

}  // namespace orbitank
