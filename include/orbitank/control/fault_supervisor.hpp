// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The cascade's fault supervisor (docs/controllers.md#supervisor): plausibility checks on every
// reading, bridging of bad samples, detection of failed drives, and the state machine
//
//   nominal --(a reading bridged / a drive failed)--> degraded --(bridge too long, fewer than 6
//   drives left, a failed drive with failure_reaction hold)--> safe hold (latched until Activate)
//   degraded --(all readings plausible again, no failed drive)--> nominal
//
// Per joint channel, every tick: a reading is bad when it is non-finite, flagged stale by the
// bus, outside its range (|theta - limits| > range_margin, |dtheta| > max_motor_rate, |tau| >
// 2 x the link torque limit) or off its prediction by more than its tolerance: theta and tau
// are predicted by integrating the accepted dtheta and dtau, pulled towards the accepted
// readings with the time constant consistency_time (a residual across channels: a held,
// stuck, delayed or biased reading leaves its rate's integral); dtheta by the last accepted one.
// A frozen reading (repeated exactly while its rate says it moved by half the tolerance) is
// bad too. A bad reading is replaced by the prediction (bridged, rates held); a channel
// bridged longer than max_bridge_time leads to the safe hold. Navigation likewise (pose
// extrapolated with the last good twist, max_navigation_bridge_time; after a bridge the estimate
// is pulled back to the readings with consistency_time, without a jump). The wrist F/T sensor is
// not fed back by the cascade; a flat top (the same non-zero value for ft_flat_ticks samples)
// is reported as degraded.
// Drives (drive_monitor.hpp): a locked or limp drive is detected from the motor's momentum
// residual, or declared (DeclareJointFailure); the cascade then runs without it.
// Real-time safe: Check allocates nothing.
#include <cstdint>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"
#include "orbitank/common/param_visitor.hpp"
#include "orbitank/control/drive_monitor.hpp"
#include "orbitank/interface/measurement.hpp"

namespace orbitank {

enum class SupervisorState { kNominal = 0, kDegraded = 1, kSafeHold = 2 };
constexpr EnumTable<SupervisorState, 3> EnumNamesOf(SupervisorState) {
  return {{{"nominal", SupervisorState::kNominal},
           {"degraded", SupervisorState::kDegraded},
           {"safe_hold", SupervisorState::kSafeHold}}};
}

/// What the cascade does when a drive fails (locked or limp: in orbit a limp motor held by its
/// own friction looks like a locked one, so both get the same reaction).
enum class FailureReaction {
  kReconfigure,  ///< continue the task with the remaining drives
  kHold,         ///< safe hold: the arm is brought to rest
};
constexpr EnumTable<FailureReaction, 2> EnumNamesOf(FailureReaction) {
  return {{{"reconfigure", FailureReaction::kReconfigure}, {"hold", FailureReaction::kHold}}};
}

struct SupervisorParams {
  bool enabled = true;
  double max_bridge_time = 0.1;             ///< [s] a joint reading bridged longer -> hold
  double max_navigation_bridge_time = 1.0;  ///< [s] navigation bridged longer -> hold
  double theta_tolerance = 2e-3;            ///< [rad] theta off its prediction
  double dtheta_tolerance = 0.5;            ///< [rad/s] dtheta off the last good one
  double tau_tolerance = 3.0;               ///< [Nm] tau off its prediction
  double navigation_tolerance = 5e-3;       ///< [m] base position off its prediction
  double consistency_time = 0.1;            ///< [s] predictions follow accepted readings
  double range_margin = 0.2;                ///< [rad] beyond the joint limits
  double max_motor_rate = 10.0;             ///< [rad/s] |dtheta| range
  int ft_flat_ticks = 20;                   ///< identical F/T samples read as saturation
  FailureReaction failure_reaction = FailureReaction::kReconfigure;
  DriveMonitorParams drives;

  void Visit(ParamVisitor& v) {
    v("enabled", enabled, "", "plausibility checks, bridging, failure detection");
    v("max_bridge_time", max_bridge_time, "s", "a joint reading bridged longer: safe hold");
    v("max_navigation_bridge_time", max_navigation_bridge_time, "s",
      "navigation bridged longer: safe hold");
    v("theta_tolerance", theta_tolerance, "rad", "motor angle off its prediction: bridged");
    v("dtheta_tolerance", dtheta_tolerance, "rad/s", "motor rate off the last good one: bridged");
    v("tau_tolerance", tau_tolerance, "Nm", "joint torque off its prediction: bridged");
    v("navigation_tolerance", navigation_tolerance, "m", "base position off its prediction");
    v("consistency_time", consistency_time, "s",
      "time constant with which the predictions follow the accepted readings");
    v("range_margin", range_margin, "rad", "motor angle beyond the joint limits: bridged");
    v("max_motor_rate", max_motor_rate, "rad/s", "|dtheta| above: bridged");
    v("ft_flat_ticks", ft_flat_ticks, "", "identical F/T samples reported as saturation");
    v("failure_reaction", failure_reaction, "",
      "on a failed drive: reconfigure (continue with the rest) or hold");
    drives.Visit(v);
  }
  /// Times, tolerances and ranges > 0, ft_flat_ticks >= 2, the drive monitor's.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class FaultSupervisor {
 public:
  /// n joints; q_lower / q_upper: link limits (may be empty: no angle range check);
  /// tau_range: |tau| range per joint; B, stiction: for the drive monitor. Throws ConfigError.
  FaultSupervisor(int n, ConstRefVectorX q_lower, ConstRefVectorX q_upper,
                  ConstRefVectorX tau_range, ConstRefVectorX B, ConstRefVectorX stiction,
                  const SupervisorParams& params);

  /// Back to nominal, no failed drive, the next good sample primes the predictions.
  void Reset();
  /// Checks m and writes the reading the cascade uses into clean() (m itself when plausible).
  /// Returns false when no usable reading exists yet (nothing good seen). Allocation-free.
  bool Check(const Measurement& m, double dt);
  /// After the command: the drive monitor's residuals (u: the command sent this tick,
  /// tau_f_hat: the friction estimate it included). Allocation-free.
  void ObserveDrives(ConstRefVectorX u, ConstRefVectorX tau_f_hat, double dt);
  /// A drive declared failed (event), kind kLocked or kLimp.
  void DeclareJointFailure(int joint, JointFailure kind);
  /// DriveMonitor::SetFrictionCompensated (setup time).
  void SetFrictionCompensated(bool compensated) { drives_.SetFrictionCompensated(compensated); }
  /// Enters the latched safe hold (e.g. the cascade found no usable model).
  void EnterSafeHold() { state_ = SupervisorState::kSafeHold; }

  const Measurement& clean() const { return clean_; }
  SupervisorState state() const { return state_; }
  const SupervisorParams& params() const { return params_; }
  const DriveMonitor& drives() const { return drives_; }
  /// Joints whose drive failed (the cascade runs without them).
  const Eigen::Array<bool, Eigen::Dynamic, 1>& failed() const { return drives_.failed(); }
  int failed_count() const { return drives_.failed_count(); }
  /// Readings bridged this tick: bit 4 j + c (Measurement::StaleChannel) for joints.
  std::uint64_t bridged_joints() const { return bridged_joints_; }
  bool navigation_bridged() const { return nav_bridged_; }
  bool wrench_saturated() const { return ft_flat_ >= params_.ft_flat_ticks; }
  bool saw_non_finite() const { return non_finite_; }
  /// The supervisor's ControlStatus bits of the last tick.
  std::uint32_t status_bits() const;

 private:
  void CheckJoints(const Measurement& m, double dt);
  void CheckNavigation(const Measurement& m, double dt);
  void CheckWrench(const Measurement& m);
  void UpdateState();

  SupervisorParams params_;
  int n_ = 0;
  VectorX lo_, hi_, tau_range_;
  DriveMonitor drives_;
  Measurement clean_;                          ///< the reading in use (bridged where bad)
  Measurement good_;                           ///< the last accepted rates and navigation
  VectorX pred_theta_, pred_tau_;              ///< the predictions' filter states
  VectorX last_theta_, last_tau_;              ///< the previous raw readings
  Eigen::VectorXi frozen_theta_, frozen_tau_;  ///< how often the raw reading repeated
  MatrixX bridge_time_;  ///< n x 4: how long each joint channel has been bridged [s]
  double nav_bridge_time_ = 0.0;
  std::uint64_t bridged_joints_ = 0;
  bool nav_bridged_ = false, non_finite_ = false, primed_ = false, too_long_ = false;
  bool nav_recovering_ = false;
  int ft_flat_ = 0;
  Vector6 ft_last_ = Vector6::Zero();
  SupervisorState state_ = SupervisorState::kNominal;
};

}  // namespace orbitank
