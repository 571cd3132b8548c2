// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Desired TCP trajectories: hold, step, point-to-point and waypoints. Position follows a
// rest-to-rest time scaling s(t) (quintic, or septic = jerk-continuous), orientation a slerp with
// the same s(t). Each segment's duration is stretched (never shortened) until the software limits
// hold: Cartesian velocity, acceleration and jerk, angular velocity, and (through an optional
// callback) the joint velocity limits. Evaluate() allocates nothing.
#include <functional>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// Desired TCP state at one instant, world frame.
struct PoseReference {
  Vector3 p = Vector3::Zero();
  Quaternion q = Quaternion::Identity();
  Vector6 v = Vector6::Zero();  ///< [linear velocity; angular velocity]
  Vector6 a = Vector6::Zero();  ///< [linear acceleration; angular acceleration]
};

/// Time scaling s(tau), tau in [0, 1]: value and derivatives with respect to tau.
struct ScalingValue {
  double s = 0, ds = 0, dds = 0, ddds = 0;
};
ScalingValue EvaluateScaling(TimeScaling kind, double tau);
/// max over tau of |ds|, |dds|, |ddds| (for a unit-length, unit-duration move).
struct ScalingPeaks {
  double velocity = 0, acceleration = 0, jerk = 0;
};
ScalingPeaks PeakScaling(TimeScaling kind);

class Trajectory {
 public:
  struct Segment {
    double t0 = 0.0;        ///< start time [s]
    double duration = 0.0;  ///< 0 = a step (jump at t0)
    Vector3 p0 = Vector3::Zero(), p1 = Vector3::Zero();
    Quaternion q0 = Quaternion::Identity(), q1 = Quaternion::Identity();
    Vector3 rotvec_W =
        Vector3::Zero();  ///< rotation from q0 to q1, world axes (q1 = Exp(rotvec_W) q0)
    /// A new goal (AddGoal): the position blends from the segment before it, which goes on as
    /// planned, to p1: p = (1 - s) p_prev + s p1; the orientation is the one before's.
    bool blend = false;
  };

  /// Given a candidate timing, returns the largest |qdot_i| / limit_i along the path (>1 = too
  /// fast).
  using JointSpeedRatio = std::function<double(const Trajectory&)>;

  /// Builds the trajectory of cfg starting at the TCP pose X_start at time 0 (hold until
  /// cfg.start). joint_speed_ratio may be empty (no joint check).
  static Trajectory Build(const TrajectoryConfig& cfg, const Isometry3& X_start,
                          const JointSpeedRatio& joint_speed_ratio = {});

  /// A new goal at time t (a timed event, docs/scenarios.md#events): the plan after t is
  /// dropped, the position goes from the reference at t - moving or not, without a jump in
  /// position, velocity or acceleration - to offset (the frame of cfg, from the start pose) in
  /// duration, stretched until cfg's Cartesian limits hold. Goals are added in time order.
  void AddGoal(double t, const Vector3& offset, double duration, const TrajectoryConfig& cfg);
  /// Stretches every goal's duration by f (> 1; the joint velocity limits).
  void StretchGoals(double f);

  /// Desired state at time t (before the first segment: the start pose; after the last: the end).
  void Evaluate(double t, PoseReference* out) const;

  const std::vector<Segment>& segments() const { return segments_; }
  TimeScaling scaling() const { return scaling_; }
  /// Time at which the last segment ends [s].
  double end_time() const;
  /// Factor by which the requested durations were stretched in total (1 = none), for the report.
  double stretch() const { return stretch_; }
  /// Step trajectories: the step start time and the start/target positions.
  bool is_step() const { return is_step_; }

 private:
  /// Segment i at time t (a blend evaluates the one before it too).
  void EvaluateSegment(std::size_t i, double t, PoseReference* out) const;

  std::vector<Segment> segments_;
  TimeScaling scaling_ = TimeScaling::kQuintic;
  Isometry3 X_start_ = Isometry3::Identity();
  double stretch_ = 1.0;
  bool is_step_ = false;
};

}  // namespace orbitank
