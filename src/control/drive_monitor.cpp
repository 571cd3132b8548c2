#include "orbitank/control/drive_monitor.hpp"

#include <cmath>
#include <limits>

#include "orbitank/common/error.hpp"

namespace orbitank {

void DriveMonitorParams::Validate(const ParamPath& at, const ParamContext& /*ctx*/) const {
  at.CheckPositive("residual_bandwidth", residual_bandwidth);
  at.CheckAtLeast("residual_threshold_factor", threshold_factor, 0.0);
  at.CheckAtLeast("residual_threshold_offset", threshold_offset, 0.0);
  at.CheckPositive("lock_rate", lock_rate);
  at.CheckAtLeast("lock_margin", lock_margin, 0.0);
  at.CheckPositive("detection_time", detection_time);
  at.Check(limp_ratio > 0.0 && limp_ratio < 1.0, "limp_ratio", "must be in (0, 1), got ",
           limp_ratio);
}

DriveMonitor::DriveMonitor(ConstRefVectorX B, ConstRefVectorX stiction,
                           const DriveMonitorParams& params)
    : params_(params), n_(static_cast<int>(B.size())), B_(B) {
  params.Validate(ParamPath("drive monitor"), {n_});
  ORBITANK_THROW_UNLESS(stiction.size() == n_, "drive monitor: ", stiction.size(),
                        " stiction values for ", n_, " drives");
  threshold_ = params.threshold_factor * stiction.array() + params.threshold_offset;
  stiction_ = stiction;
  friction_margin_.setZero(n_);
  for (VectorX* v : {&r_, &integral_, &p0_, &lock_timer_, &limp_timer_, &weak_timer_, &t_fail_}) {
    v->setZero(n_);
  }
  failed_.setConstant(n_, false);
  weak_.setConstant(n_, false);
  kind_.setConstant(n_, JointFailure::kNone);
  Reset();
}

void DriveMonitor::Reset() {
  r_.setZero();
  integral_.setZero();
  lock_timer_.setZero();
  limp_timer_.setZero();
  weak_timer_.setZero();
  weak_.setConstant(false);
  t_fail_.setConstant(std::numeric_limits<double>::quiet_NaN());
  failed_.setConstant(false);
  kind_.setConstant(JointFailure::kNone);
  primed_ = false;
}

void DriveMonitor::SetFrictionCompensated(bool compensated) {
  friction_margin_ = compensated ? VectorX::Zero(n_) : stiction_;
}

void DriveMonitor::Declare(int joint, JointFailure kind, double t) {
  if (joint < 0 || joint >= n_ || kind == JointFailure::kNone || failed_[joint]) return;
  failed_[joint] = true;
  kind_[joint] = kind;
  t_fail_[joint] = t;
  ++generation_;
}

void DriveMonitor::Update(ConstRefVectorX dtheta, ConstRefVectorX tau, ConstRefVectorX u,
                          ConstRefVectorX tau_f_hat, double t, double dt) {
  if (!primed_) {
    p0_ = B_.cwiseProduct(dtheta);
    integral_.setZero();
    r_.setZero();
    primed_ = true;
  }
  const double K = params_.residual_bandwidth;
  for (int j = 0; j < n_; ++j) {
    // The residual with the momentum now and the inputs up to the last tick.
    r_[j] = K * (B_[j] * dtheta[j] - p0_[j] - integral_[j]);
    integral_[j] += dt * (u[j] - tau[j] - tau_f_hat[j] + r_[j]);
    if (!params_.detect || failed_[j]) continue;
    const bool at_rest = std::abs(dtheta[j]) < params_.lock_rate;
    // A healthy motor at rest breaks away once the load exceeds its stiction.
    const bool lock =
        at_rest && std::abs(u[j] - tau[j]) > (1.0 + params_.lock_margin) * stiction_[j];
    // A healthy drive's residual is its uncompensated friction (friction_margin_ bounds it);
    // a limp one's is -u: the torque does not arrive.
    const double m = friction_margin_[j], u_net = std::abs(u[j]) - m;
    const bool limp =
        !at_rest && u_net > threshold_[j] && std::abs(r_[j] + u[j]) < params_.limp_ratio * u_net;
    const bool weak = !at_rest && !limp && std::abs(r_[j]) > threshold_[j] + m;
    lock_timer_[j] = lock ? lock_timer_[j] + dt : 0.0;
    limp_timer_[j] = limp ? limp_timer_[j] + dt : 0.0;
    weak_timer_[j] = weak ? weak_timer_[j] + dt : 0.0;
    if (weak_timer_[j] >= params_.detection_time) weak_[j] = true;  // latched, reported
    if (lock_timer_[j] >= params_.detection_time) Declare(j, JointFailure::kLocked, t);
    if (limp_timer_[j] >= params_.detection_time) Declare(j, JointFailure::kLimp, t);
  }
}

}  // namespace orbitank
