// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The metrics every scenario reports (docs/interpretation.md#metrics), accumulated online, one
// sample per control tick: max and RMS Cartesian position / orientation error, overshoot and
// settling time of a step, min tank energy, passivity margin min_t [int e_dot^T F_ext dt - (V1(t) -
// V1(0))], max |u|, max |tau|, largest torque jump, base attitude drift and computation time per
// control step. Add() allocates nothing.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/scenario/energy_book_terms.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// One control tick as the metrics see it (world frame).
struct MetricSample {
  double t = 0.0;
  Vector3 p_des = Vector3::Zero(), p = Vector3::Zero();  ///< TCP position desired / actual [m]
  Quaternion q_des = Quaternion::Identity(), q = Quaternion::Identity();
  const VectorX* u = nullptr;    ///< motor torques (n) [Nm]
  const VectorX* tau = nullptr;  ///< link torques (n) [Nm]
  bool has_tank = false;
  double tank_energy = 0.0;                    ///< T [J]
  double storage = 0.0;                        ///< V1 of (38) (or V of (31) without tank) [J]
  double port_power = 0.0;                     ///< e_dot^T F_ext [W]
  Vector6 F_ext = Vector6::Zero();             ///< external wrench at the TCP [N, Nm]
  Quaternion q_base = Quaternion::Identity();  ///< base attitude
  Vector3 p_base = Vector3::Zero();
  double compute_time = 0.0;  ///< controller Update wall time [s]
  /// The reference jumped since the last sample (a step of x_d): the jump of the storage it causes
  /// is energy put in by the reference, not through the port, and is taken out of the balance.
  bool reference_jump = false;
};

/// Step-response geometry (trajectory kind step).
struct StepInfo {
  bool active = false;
  double t_step = 0.0;
  Vector3 p_from = Vector3::Zero(), p_to = Vector3::Zero();
};

struct Metrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double max_position_error = 0.0;     ///< [m]
  double rms_position_error = 0.0;     ///< [m]
  double final_position_error = 0.0;   ///< at the end [m]
  double max_orientation_error = 0.0;  ///< [rad]
  double rms_orientation_error = 0.0;  ///< [rad]
  double overshoot = kNaN;             ///< fraction of the step (step only)
  double settling_time = kNaN;         ///< [s] after the step (step only; NaN = not settled)
  double rise_time = kNaN;             ///< 10 % -> 90 % [s] (step only)
  double min_tank_energy = kNaN;       ///< [J] (NaN without tank)
  double final_tank_energy = kNaN;     ///< [J]
  double passivity_margin = 0.0;       ///< min_t [int e_dot^T F_ext - (V1(t) - V1(0))] [J]
  double max_motor_torque = 0.0;       ///< max_i,t |u_i| [Nm]
  double max_link_torque = 0.0;        ///< max_i,t |tau_i| [Nm]
  double max_torque_jump = 0.0;        ///< max_i,k |u_i(k) - u_i(k-1)| [Nm], not within
                                       ///< metrics.jump_exclusion after a reference jump
  /// max_i RMS over the run of tau_i high-passed above 20 Hz (2nd-order Butterworth) [Nm]:
  /// a sustained oscillation of a torque loop (the 55 Hz ripple of joint 4 with Table 1's
  /// printed K_S was 0.35 Nm), not the motion itself.
  double max_torque_ripple = 0.0;
  double base_attitude_drift = 0.0;  ///< max rotation angle of the base from t=0 [rad]
  double base_position_drift = 0.0;  ///< max base displacement [m]
  double max_contact_force = 0.0;    ///< max |F_ext force| [N]
  double compute_time_mean = 0.0;    ///< [s] per control step
  double compute_time_max = 0.0;     ///< [s]
  double simulated_time = 0.0;       ///< [s]
  long ticks = 0;
};

/// One threshold check.
struct Check {
  std::string metric;  ///< metric key (as in the JSON summary)
  std::string op;      ///< "<=" or ">="
  double value = 0.0;
  double limit = 0.0;
  bool pass = false;
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(const MetricsConfig& cfg, const StepInfo& step);
  void Add(const MetricSample& s);
  /// The metrics so far (valid after any number of samples, also for truncated runs).
  Metrics Result() const;
  /// Running values at the last sample: integral of e_dot^T F_ext [J] and the margin
  /// W(t) - (V1(t) - V1(0)) [J] (after removing reference jumps).
  double port_work() const { return port_.work(); }
  double current_margin() const { return margin_now_; }

 private:
  MetricsConfig cfg_;
  StepInfo step_;
  Metrics m_;
  bool first_ = true;
  double t_prev_ = 0.0, margin_now_ = 0.0;
  PortWork port_;          ///< int e_dot^T F_ext dt
  StorageChange storage_;  ///< V1(t) - V1(0)
  double last_jump_ = -1e300;
  double sum_pos2_ = 0.0, sum_rot2_ = 0.0;
  long n_err_ = 0;
  double sum_compute_ = 0.0;
  Quaternion q_base0_ = Quaternion::Identity();
  Vector3 p_base0_ = Vector3::Zero();
  VectorX u_prev_;
  // torque ripple: high-pass state per joint (x[k-1], x[k-2], y[k-1], y[k-2]) and sum of y^2
  Eigen::Matrix<double, Eigen::Dynamic, 5> ripple_;
  double hp_b0_ = 0.0, hp_a1_ = 0.0, hp_a2_ = 0.0;
  long n_ripple_ = 0;
  void AddRipple(const VectorX& tau, double dt);
  // step response
  double step_peak_ = -std::numeric_limits<double>::infinity();
  double last_outside_ = 0.0;
  bool seen_step_ = false;
  double t10_ = Metrics::kNaN, t90_ = Metrics::kNaN;
};

/// A metric by its key (the key of summary.json).
struct NamedMetric {
  const char* name;
  double value;
};

/// Every metric of m by key, in the order of summary.json.
std::vector<NamedMetric> MetricValues(const Metrics& m);

/// Evaluates the scenario's thresholds (only those that are set).
std::vector<Check> EvaluateThresholds(const ThresholdConfig& th, const Metrics& m);

/// Rotation angle of R_a^T R_b in [0, pi].
double RotationAngle(const Quaternion& a, const Quaternion& b);

}  // namespace orbitank
