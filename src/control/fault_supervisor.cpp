// The fault supervisor's checks, bridging and state machine (fault_supervisor.hpp).
#include "orbitank/control/fault_supervisor.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/interface/controller.hpp"

namespace orbitank {

void SupervisorParams::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.CheckPositive("max_bridge_time", max_bridge_time);
  at.CheckPositive("max_navigation_bridge_time", max_navigation_bridge_time);
  at.CheckPositive("theta_tolerance", theta_tolerance);
  at.CheckPositive("dtheta_tolerance", dtheta_tolerance);
  at.CheckPositive("tau_tolerance", tau_tolerance);
  at.CheckPositive("navigation_tolerance", navigation_tolerance);
  at.CheckPositive("consistency_time", consistency_time);
  at.CheckPositive("range_margin", range_margin);
  at.CheckPositive("max_motor_rate", max_motor_rate);
  at.Check(ft_flat_ticks >= 2, "ft_flat_ticks", "must be >= 2, got ", ft_flat_ticks);
  drives.Validate(at, ctx);
}

FaultSupervisor::FaultSupervisor(int n, ConstRefVectorX q_lower, ConstRefVectorX q_upper,
                                 ConstRefVectorX tau_range, ConstRefVectorX B,
                                 ConstRefVectorX stiction, const SupervisorParams& params)
    : params_(params), n_(n), drives_(B, stiction, params.drives) {
  params.Validate(ParamPath("supervisor"), {n});
  const bool limits = q_lower.size() == n && q_upper.size() == n;
  lo_ = limits ? VectorX(q_lower.array() - params.range_margin) : VectorX::Constant(n, -INFINITY);
  hi_ = limits ? VectorX(q_upper.array() + params.range_margin) : VectorX::Constant(n, INFINITY);
  ORBITANK_THROW_UNLESS(tau_range.size() == n, "supervisor: tau range has size ", tau_range.size());
  tau_range_ = tau_range;
  clean_.Resize(n);
  good_.Resize(n);
  pred_theta_.setZero(n);
  pred_tau_.setZero(n);
  last_theta_.setZero(n);
  last_tau_.setZero(n);
  frozen_theta_.setZero(n);
  frozen_tau_.setZero(n);
  bridge_time_.setZero(n, 4);
  Reset();
}

void FaultSupervisor::Reset() {
  drives_.Reset();
  bridge_time_.setZero();
  nav_bridge_time_ = 0.0;
  bridged_joints_ = 0;
  nav_bridged_ = non_finite_ = primed_ = too_long_ = nav_recovering_ = false;
  ft_flat_ = 0;
  state_ = SupervisorState::kNominal;
}

namespace {

bool AllFinite(const Measurement& m) {
  return m.theta.allFinite() && m.dtheta.allFinite() && m.tau.allFinite() && m.dtau.allFinite() &&
         m.X_WB.matrix().allFinite() && m.V_B.allFinite();
}

bool Sized(const Measurement& m, int n) {
  return m.theta.size() == n && m.dtheta.size() == n && m.tau.size() == n && m.dtau.size() == n;
}

}  // namespace

bool FaultSupervisor::Check(const Measurement& m, double dt) {
  if (!Sized(m, n_)) return false;
  if (!params_.enabled) {
    clean_ = m;
    return AllFinite(m);
  }
  if (!primed_) {
    // The first reading must be entirely good: nothing to bridge from yet.
    if (!AllFinite(m) || m.stale_joints != 0 || m.stale_navigation) return false;
    good_ = clean_ = m;
    pred_theta_ = last_theta_ = m.theta;
    pred_tau_ = last_tau_ = m.tau;
    frozen_theta_.setZero();
    frozen_tau_.setZero();
    primed_ = true;
    state_ = SupervisorState::kNominal;
    return true;
  }
  clean_.t = m.t;
  clean_.has_wrench = m.has_wrench;
  clean_.F_sensor = m.F_sensor;
  clean_.stale_joints = m.stale_joints;
  clean_.stale_navigation = m.stale_navigation;
  clean_.stale_wrench = m.stale_wrench;
  non_finite_ = false;
  too_long_ = false;
  CheckJoints(m, dt);
  CheckNavigation(m, dt);
  CheckWrench(m);
  UpdateState();
  return true;
}

void FaultSupervisor::CheckJoints(const Measurement& m, double dt) {
  bridged_joints_ = 0;
  // The angle and torque predictions integrate their rates and follow the accepted readings
  // with the time constant consistency_time: a reading that leaves its own rate's integral
  // (stuck, held, delayed, biased) shows as a residual that does not decay.
  const double a = std::min(1.0, dt / params_.consistency_time);
  for (int j = 0; j < n_; ++j) {
    const double x[4] = {m.theta[j], m.dtheta[j], m.tau[j], m.dtau[j]};
    const double p[4] = {pred_theta_[j] + dt * good_.dtheta[j], good_.dtheta[j],
                         pred_tau_[j] + dt * good_.dtau[j], good_.dtau[j]};
    bool bad[4];
    for (int c = 0; c < 4; ++c) {
      const bool finite = std::isfinite(x[c]);
      non_finite_ = non_finite_ || !finite;
      bad[c] = !finite || m.Stale(j, c);
    }
    bad[0] =
        bad[0] || x[0] < lo_[j] || x[0] > hi_[j] || std::abs(x[0] - p[0]) > params_.theta_tolerance;
    bad[1] = bad[1] || std::abs(x[1]) > params_.max_motor_rate ||
             std::abs(x[1] - p[1]) > params_.dtheta_tolerance;
    bad[2] =
        bad[2] || std::abs(x[2]) > tau_range_[j] || std::abs(x[2] - p[2]) > params_.tau_tolerance;
    // A frozen reading (the same value again and again) whose rate says it should have moved
    // by half its tolerance: held, stuck or clipped.
    frozen_theta_[j] = x[0] == last_theta_[j] ? frozen_theta_[j] + 1 : 0;
    frozen_tau_[j] = x[2] == last_tau_[j] ? frozen_tau_[j] + 1 : 0;
    last_theta_[j] = x[0];
    last_tau_[j] = x[2];
    bad[0] =
        bad[0] || std::abs(good_.dtheta[j]) * dt * frozen_theta_[j] > 0.5 * params_.theta_tolerance;
    bad[2] = bad[2] || std::abs(good_.dtau[j]) * dt * frozen_tau_[j] > 0.5 * params_.tau_tolerance;
    double* out[4] = {&clean_.theta[j], &clean_.dtheta[j], &clean_.tau[j], &clean_.dtau[j]};
    for (int c = 0; c < 4; ++c) {
      if (bad[c]) {
        *out[c] = p[c];
        bridged_joints_ |= Measurement::StaleBit(j, c);
        bridge_time_(j, c) += dt;
        too_long_ = too_long_ || bridge_time_(j, c) > params_.max_bridge_time;
      } else {
        *out[c] = x[c];
        bridge_time_(j, c) = 0.0;
      }
    }
    pred_theta_[j] = p[0] + a * (clean_.theta[j] - p[0]);
    pred_tau_[j] = p[2] + a * (clean_.tau[j] - p[2]);
    good_.dtheta[j] = clean_.dtheta[j];
    good_.dtau[j] = clean_.dtau[j];
  }
}

void FaultSupervisor::CheckNavigation(const Measurement& m, double dt) {
  // Prediction: the last good pose moved by the last good twist (base axes) over dt.
  const Vector3 p_pred =
      good_.X_WB.translation() + dt * (good_.X_WB.linear() * good_.V_B.head<3>());
  const bool finite = m.X_WB.matrix().allFinite() && m.V_B.allFinite();
  non_finite_ = non_finite_ || !finite;
  nav_bridged_ = !finite || m.stale_navigation ||
                 (m.X_WB.translation() - p_pred).norm() > params_.navigation_tolerance;
  if (nav_bridged_) {
    const Vector3 w = good_.V_B.tail<3>() * dt;
    const double angle = w.norm();
    Matrix3 R = good_.X_WB.linear();
    if (angle > 0.0) R = R * Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
    clean_.X_WB.linear() = R;
    clean_.X_WB.translation() = p_pred;
    clean_.V_B = good_.V_B;
    nav_bridge_time_ += dt;
    too_long_ = too_long_ || nav_bridge_time_ > params_.max_navigation_bridge_time;
  } else if (nav_bridge_time_ > 0.0 || nav_recovering_) {
    // Back from a bridge: pull the estimate to the reading with consistency_time, no jump.
    const double a = std::min(1.0, dt / params_.consistency_time);
    const Quaternion q_pred(good_.X_WB.linear()), q_meas(m.X_WB.linear());
    clean_.X_WB.linear() = q_pred.slerp(a, q_meas).toRotationMatrix();
    clean_.X_WB.translation() = p_pred + a * (m.X_WB.translation() - p_pred);
    clean_.V_B = good_.V_B + a * (m.V_B - good_.V_B);
    nav_bridge_time_ = 0.0;
    nav_recovering_ = (clean_.X_WB.translation() - m.X_WB.translation()).norm() > 1e-6 ||
                      (clean_.V_B - m.V_B).norm() > 1e-6;
  } else {
    clean_.X_WB = m.X_WB;
    clean_.V_B = m.V_B;
  }
  good_.X_WB = clean_.X_WB;
  good_.V_B = clean_.V_B;
}

void FaultSupervisor::CheckWrench(const Measurement& m) {
  if (!m.has_wrench) {
    ft_flat_ = 0;
    return;
  }
  // A clipped sensor repeats its limit: the same non-zero component for many samples.
  bool flat = false;
  for (int k = 0; k < 6; ++k) {
    flat = flat || (m.F_sensor[k] != 0.0 && m.F_sensor[k] == ft_last_[k]);
  }
  ft_flat_ = flat ? ft_flat_ + 1 : 0;
  ft_last_ = m.F_sensor;
}

void FaultSupervisor::UpdateState() {
  if (state_ == SupervisorState::kSafeHold) return;  // latched
  const int n_left = n_ - drives_.failed_count();
  const bool failed = drives_.failed_count() > 0;
  const bool hold_on_failure = failed && params_.failure_reaction == FailureReaction::kHold;
  if (too_long_ || (failed && n_left < 6) || hold_on_failure) {
    state_ = SupervisorState::kSafeHold;
  } else if (bridged_joints_ != 0 || nav_bridged_ || wrench_saturated() ||
             drives_.failed_count() > 0 || drives_.weak_count() > 0) {
    state_ = SupervisorState::kDegraded;
  } else {
    state_ = SupervisorState::kNominal;
  }
}

void FaultSupervisor::ObserveDrives(ConstRefVectorX u, ConstRefVectorX tau_f_hat, double dt) {
  if (!params_.enabled) return;
  drives_.Update(clean_.dtheta, clean_.tau, u, tau_f_hat, clean_.t, dt);
  UpdateState();
}

void FaultSupervisor::DeclareJointFailure(int joint, JointFailure kind) {
  drives_.Declare(joint, kind, clean_.t);
  UpdateState();
}

std::uint32_t FaultSupervisor::status_bits() const {
  std::uint32_t s = 0;
  if (bridged_joints_ != 0 || nav_bridged_) s |= kControlSensorFault;
  if (non_finite_) s |= kControlBadInput;
  if (drives_.failed_count() > 0) s |= kControlJointFailed;
  if (drives_.weak_count() > 0) s |= kControlDriveWeak;
  if (wrench_saturated()) s |= kControlSensorFault;
  if (state_ == SupervisorState::kSafeHold) s |= kControlSafeHold;
  return s;
}

}  // namespace orbitank
