// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Drive failure detection (docs/controllers.md#supervisor) from the measurements alone, with a
// momentum residual per motor (De Luca's generalized-momentum observer on the motor side of (1)):
//
//   r = K_O ( B theta_dot(t) - B theta_dot(0) - int_0^t (u - tau - tau_f_hat + r) ds )
//
// r follows the torque the motor model misses with the first-order lag K_O / (s + K_O): about
// 0 for a healthy drive (the friction observer already explains friction), the brake torque
// -(u - tau - tau_f_hat) for a locked motor, -u for a limp one. A drive is declared
//  locked - "torque without motion": |theta_dot| < lock_rate and |u - tau| > (1 + lock_margin)
//           x stiction (a healthy motor at rest breaks away below that load; the margin covers
//           the friction's uncertainty, +-20 % in the robustness runs),
//  limp   - "motion without torque": |theta_dot| >= lock_rate, |u| > threshold and
//           |r + u| < limp_ratio |u|,
//  weak   - the torque arrives in part: |theta_dot| >= lock_rate and |r| > threshold (and not
//           limp); reported, the drive stays in use,
// continuously for detection_time; threshold = threshold_factor x stiction + threshold_offset
// (above what a sticking motor hides from the friction observer). The detection time after the
// residual crosses the threshold is detection_time plus the residual's rise, ~ 1 / K_O.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

enum class JointFailure { kNone = 0, kLocked = 1, kLimp = 2 };
constexpr EnumTable<JointFailure, 3> EnumNamesOf(JointFailure) {
  return {{{"none", JointFailure::kNone},
           {"locked", JointFailure::kLocked},
           {"limp", JointFailure::kLimp}}};
}

struct DriveMonitorParams {
  bool detect = true;                ///< detect failures (declared ones are always taken)
  double residual_bandwidth = 50.0;  ///< K_O [1/s]
  double threshold_factor = 0.5;     ///< x the drive's stiction
  double threshold_offset = 2.0;     ///< [Nm]
  double lock_rate = 0.01;           ///< [rad/s] a motor slower than this is at rest
  double lock_margin = 0.5;          ///< relative load above stiction a free motor cannot hold
  double detection_time = 0.02;      ///< [s] the condition must hold this long
  double limp_ratio = 0.3;           ///< |r + u| / |u| below: the torque does not arrive

  void Visit(ParamVisitor& v) {
    v("detect_joint_failures", detect, "", "detect locked and limp drives from the residual");
    v("residual_bandwidth", residual_bandwidth, "1/s", "K_O of the motor momentum residual");
    v("residual_threshold_factor", threshold_factor, "", "failure threshold: x stiction");
    v("residual_threshold_offset", threshold_offset, "Nm", "failure threshold: + offset");
    v("lock_rate", lock_rate, "rad/s", "a motor slower than this is at rest");
    v("lock_margin", lock_margin, "", "load above (1 + margin) x stiction at rest: locked");
    v("detection_time", detection_time, "s", "a failure condition must hold this long");
    v("limp_ratio", limp_ratio, "", "|r + u| / |u| below this: the torque does not arrive");
  }
  /// Bandwidth, times and rates > 0, factor and offset >= 0, limp_ratio in (0, 1).
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class DriveMonitor {
 public:
  DriveMonitor(ConstRefVectorX B, ConstRefVectorX stiction, const DriveMonitorParams& params);

  /// No failure, residual 0; the next Update starts the integral at theta_dot.
  void Reset();
  /// One tick: the measured motor rate and torque, the command u sent this tick and the friction
  /// estimate it included. Allocation-free.
  void Update(ConstRefVectorX dtheta, ConstRefVectorX tau, ConstRefVectorX u,
              ConstRefVectorX tau_f_hat, double t, double dt);
  void Declare(int joint, JointFailure kind, double t);
  /// Whether the command u includes a friction estimate (the friction observer is on). Without
  /// it the residual carries the drive's whole friction, up to its stiction, in a healthy drive:
  /// the limp and weak tests then only judge the part of u beyond the stiction (setup time).
  void SetFrictionCompensated(bool compensated);

  const VectorX& residual() const { return r_; }
  const VectorX& threshold() const { return threshold_; }
  const Eigen::Array<bool, Eigen::Dynamic, 1>& failed() const { return failed_; }
  JointFailure failure(int j) const { return kind_[j]; }
  /// When joint j was declared failed [s] (NaN when it has not).
  double failure_time(int j) const { return t_fail_[j]; }
  int failed_count() const { return static_cast<int>(failed_.count()); }
  /// Drives seen weak (torque short of the command) and not failed.
  int weak_count() const { return static_cast<int>((weak_ && !failed_).count()); }
  const Eigen::Array<bool, Eigen::Dynamic, 1>& weak() const { return weak_; }
  /// Number of failures so far (changes when a new one is detected).
  int generation() const { return generation_; }

 private:
  DriveMonitorParams params_;
  int n_ = 0;
  VectorX B_, stiction_, threshold_, friction_margin_, r_, integral_, p0_, lock_timer_, limp_timer_,
      weak_timer_, t_fail_;
  Eigen::Array<bool, Eigen::Dynamic, 1> failed_, weak_;
  Eigen::Array<JointFailure, Eigen::Dynamic, 1> kind_;
  bool primed_ = false;
  int generation_ = 0;
};

}  // namespace orbitank
