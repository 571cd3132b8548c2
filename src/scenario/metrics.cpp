#include "orbitank/scenario/metrics.hpp"

#include <algorithm>

namespace orbitank {

double RotationAngle(const Quaternion& a, const Quaternion& b) {
  const double d = std::min(1.0, std::abs(a.normalized().dot(b.normalized())));
  return 2.0 * std::acos(d);
}

MetricsAccumulator::MetricsAccumulator(const MetricsConfig& cfg, const StepInfo& step)
    : cfg_(cfg), step_(step) {}

void MetricsAccumulator::AddRipple(const VectorX& tau, double dt) {
  constexpr double kCutoffHz = 20.0;
  if (ripple_.rows() != tau.size()) {  // first sample (setup-time allocation)
    ripple_.setZero(tau.size(), 5);
    ripple_.col(0) = tau;
    ripple_.col(1) = tau;
    return;
  }
  if (hp_b0_ == 0.0) {  // bilinear 2nd-order Butterworth high-pass at the sample period
    if (!(dt > 0.0) || kCutoffHz * dt >= 0.5) return;
    const double K = std::tan(3.14159265358979323846 * kCutoffHz * dt), r2 = std::sqrt(2.0);
    const double norm = 1.0 / (1.0 + r2 * K + K * K);
    hp_b0_ = norm;
    hp_a1_ = 2.0 * (K * K - 1.0) * norm;
    hp_a2_ = (1.0 - r2 * K + K * K) * norm;
  }
  for (int j = 0; j < tau.size(); ++j) {
    auto r = ripple_.row(j);
    // y = b0 (x - 2 x1 + x2) - a1 y1 - a2 y2
    const double y = hp_b0_ * (tau[j] - 2.0 * r[0] + r[1]) - hp_a1_ * r[2] - hp_a2_ * r[3];
    r[1] = r[0];
    r[0] = tau[j];
    r[3] = r[2];
    r[2] = y;
    r[4] += y * y;
  }
  ++n_ripple_;
}

void MetricsAccumulator::Add(const MetricSample& s) {
  if (first_) {
    first_ = false;
    t_prev_ = s.t;
    port_.Start(s.port_power);
    storage_.Start(s.storage);
    q_base0_ = s.q_base;
    p_base0_ = s.p_base;
    if (s.u != nullptr) u_prev_ = *s.u;  // setup-time allocation (first sample only)
  }
  // Tracking errors.
  const double ep = (s.p - s.p_des).norm();
  const double er = RotationAngle(s.q_des, s.q);
  if (s.t >= cfg_.error_from - 1e-12) {
    m_.max_position_error = std::max(m_.max_position_error, ep);
    m_.max_orientation_error = std::max(m_.max_orientation_error, er);
    sum_pos2_ += ep * ep;
    sum_rot2_ += er * er;
    ++n_err_;
  }
  m_.final_position_error = ep;

  // Step response along the step direction: y = (p - p_from) . d / |d|^2 (0 -> 1).
  if (step_.active && s.t >= step_.t_step) {
    const Vector3 d = step_.p_to - step_.p_from;
    const double d2 = d.squaredNorm();
    if (d2 > 0.0) {
      const double y = (s.p - step_.p_from).dot(d) / d2;
      seen_step_ = true;
      step_peak_ = std::max(step_peak_, y);
      if (std::isnan(t10_) && y >= 0.1) t10_ = s.t;
      if (std::isnan(t90_) && y >= 0.9) t90_ = s.t;
      if (std::abs(y - 1.0) > cfg_.settling_band) last_outside_ = s.t;
    }
  }

  // Tank and passivity margin: int_0^t e_dot^T F_ext dt - (V1(t) - V1(0)) (trapezoidal rule).
  if (s.has_tank) {
    m_.min_tank_energy = std::isnan(m_.min_tank_energy)
                             ? s.tank_energy
                             : std::min(m_.min_tank_energy, s.tank_energy);
    m_.final_tank_energy = s.tank_energy;
  }
  const double dt = s.t - t_prev_;
  port_.Add(s.port_power, dt);
  t_prev_ = s.t;
  storage_.Add(s.storage, s.reference_jump);
  margin_now_ = port_.work() - storage_.change();
  m_.passivity_margin = std::min(m_.passivity_margin, margin_now_);

  // Torques.
  if (s.u != nullptr) {
    m_.max_motor_torque = std::max(m_.max_motor_torque, s.u->cwiseAbs().maxCoeff());
    if (u_prev_.size() == s.u->size()) {
      // A jump of the reference itself (a step of x_d) legitimately steps u: not counted.
      if (s.reference_jump) last_jump_ = s.t;
      if (s.t - last_jump_ > cfg_.jump_exclusion)
        m_.max_torque_jump = std::max(m_.max_torque_jump, (*s.u - u_prev_).cwiseAbs().maxCoeff());
      u_prev_ = *s.u;
    }
  }
  if (s.tau != nullptr) {
    m_.max_link_torque = std::max(m_.max_link_torque, s.tau->cwiseAbs().maxCoeff());
    AddRipple(*s.tau, dt);
  }

  // Base and environment.
  m_.base_attitude_drift = std::max(m_.base_attitude_drift, RotationAngle(q_base0_, s.q_base));
  m_.base_position_drift = std::max(m_.base_position_drift, (s.p_base - p_base0_).norm());
  m_.max_contact_force = std::max(m_.max_contact_force, s.F_ext.head<3>().norm());

  sum_compute_ += s.compute_time;
  m_.compute_time_max = std::max(m_.compute_time_max, s.compute_time);
  ++m_.ticks;
  m_.simulated_time = s.t;
}

Metrics MetricsAccumulator::Result() const {
  Metrics r = m_;
  if (n_err_ > 0) {
    r.rms_position_error = std::sqrt(sum_pos2_ / static_cast<double>(n_err_));
    r.rms_orientation_error = std::sqrt(sum_rot2_ / static_cast<double>(n_err_));
  }
  if (m_.ticks > 0) r.compute_time_mean = sum_compute_ / static_cast<double>(m_.ticks);
  if (n_ripple_ > 0) {
    r.max_torque_ripple = std::sqrt(ripple_.col(4).maxCoeff() / static_cast<double>(n_ripple_));
  }
  if (seen_step_) {
    r.overshoot = std::max(0.0, step_peak_ - 1.0);
    // Settled if the response stayed in the band over the last part of the run.
    r.settling_time = (last_outside_ < m_.simulated_time)
                          ? std::max(0.0, last_outside_ - step_.t_step)
                          : Metrics::kNaN;
    if (!std::isnan(t10_) && !std::isnan(t90_)) r.rise_time = t90_ - t10_;
  }
  return r;
}

std::vector<NamedMetric> MetricValues(const Metrics& m) {
  return {
      {"simulated_time", m.simulated_time},
      {"max_position_error", m.max_position_error},
      {"rms_position_error", m.rms_position_error},
      {"final_position_error", m.final_position_error},
      {"max_orientation_error", m.max_orientation_error},
      {"rms_orientation_error", m.rms_orientation_error},
      {"overshoot", m.overshoot},
      {"settling_time", m.settling_time},
      {"rise_time", m.rise_time},
      {"min_tank_energy", m.min_tank_energy},
      {"final_tank_energy", m.final_tank_energy},
      {"passivity_margin", m.passivity_margin},
      {"max_motor_torque", m.max_motor_torque},
      {"max_link_torque", m.max_link_torque},
      {"max_torque_jump", m.max_torque_jump},
      {"max_torque_ripple", m.max_torque_ripple},
      {"base_attitude_drift", m.base_attitude_drift},
      {"base_position_drift", m.base_position_drift},
      {"max_contact_force", m.max_contact_force},
      {"compute_time_mean", m.compute_time_mean},
      {"compute_time_max", m.compute_time_max},
  };
}

std::vector<Check> EvaluateThresholds(const ThresholdConfig& th, const Metrics& m) {
  std::vector<Check> out;
  auto upper = [&](const char* name, const std::optional<double>& lim, double v) {
    if (lim) out.push_back({name, "<=", v, *lim, !std::isnan(v) && v <= *lim});
  };
  auto lower = [&](const char* name, const std::optional<double>& lim, double v) {
    if (lim) out.push_back({name, ">=", v, *lim, !std::isnan(v) && v >= *lim});
  };
  upper("max_position_error", th.max_position_error, m.max_position_error);
  lower("max_position_error", th.min_position_error, m.max_position_error);
  upper("rms_position_error", th.rms_position_error, m.rms_position_error);
  upper("max_orientation_error", th.max_orientation_error, m.max_orientation_error);
  upper("overshoot", th.max_overshoot, m.overshoot);
  lower("overshoot", th.min_overshoot, m.overshoot);
  upper("settling_time", th.max_settling_time, m.settling_time);
  lower("min_tank_energy", th.min_tank_energy, m.min_tank_energy);
  lower("passivity_margin", th.min_passivity_margin, m.passivity_margin);
  upper("passivity_margin", th.max_passivity_margin, m.passivity_margin);
  upper("max_motor_torque", th.max_motor_torque, m.max_motor_torque);
  upper("max_torque_jump", th.max_torque_jump, m.max_torque_jump);
  upper("max_torque_ripple", th.max_torque_ripple, m.max_torque_ripple);
  upper("base_attitude_drift", th.max_base_attitude_drift, m.base_attitude_drift);
  lower("base_attitude_drift", th.min_base_attitude_drift, m.base_attitude_drift);
  upper("max_contact_force", th.max_contact_force, m.max_contact_force);
  lower("max_contact_force", th.min_contact_force, m.max_contact_force);
  return out;
}

}  // namespace orbitank
