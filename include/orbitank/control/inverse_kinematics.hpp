// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Differential inverse kinematics for Cartesian targets in position mode (Sec. 5: "inverse
// kinematics ... computed online at 1.33 kHz"), for the redundant 7-DOF arm
// (docs/controllers.md, "Inverse kinematics"):
//
//   dq = J^+ (V_d - J_b V_b - K_ik e_x)  +  (I - J^+ J) dq_0
//   dq_0 = k_0 (q_posture - q_ref) + k_lim * push-back from the joint limits (margin band)
//   q_ref <- q_ref + dt dq               (|dq| limited by the software velocity limit)
//
// J is the 6 x n arm block of the world TCP Jacobian at (base pose from navigation, q_ref), J_b
// its base block (the measured base twist V_b is fed forward, so the reaction of the floating
// base does not lag behind); e_x = [p - p_d; 2 eps] is the pose error of orientation_error.hpp
// (the same as the impedance law). With omega = -k e_o: d/dt |e_o|^2 / 2 = -k eta |e_o|^2 <= 0,
// so the orientation converges from anywhere but exactly 180 deg (large rotations).
// J^+ is the singular-value damped inverse (damped_pseudo_inverse.hpp): damping only below
// singular_region, zero elsewhere, so the reference converges to the exact goal away from
// singularities (e_x -> 0 with rate K_ik) and stays bounded near them.
// Joint limits: inside limit_margin (fraction of the range) of a limit the null-space term pushes
// back; a joint that would still pass its hard limit is clamped there, taken out of the task for
// this step (the others re-solve it) and reported by limit_clamped().
// Active joints: an inactive joint (SetActiveJoints, e.g. a failed drive) leaves the Jacobian,
// the null space and the solution; it stays at its SetInactivePositions value.
// Navigation: the base pose the IK uses is the reading X_WB predicted with the measured twist V_b
// and pulled to the reading with navigation_time (a complementary filter): the pose-error
// feedback K_ik e_x on the raw reading would pass the navigation noise to dq_ref, i.e. to the
// joint loop's velocity reference (0.1 mm noise: 0.14 Nm of torque ripple in
// robustness/position_heavy_soft; docs/controllers.md, "Inverse kinematics").
// Runs once per model tick, allocation-free.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"
#include "orbitank/control/damped_pseudo_inverse.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

/// Per-joint flags (true = the joint takes part).
using JointMask = Eigen::Array<bool, Eigen::Dynamic, 1>;

struct InverseKinematicsParams {
  double damping = 0.05;          ///< lambda_max: damping at a singularity
  double singular_region = 0.05;  ///< epsilon: singular values below it are damped
  double task_gain = 20.0;        ///< K_ik [1/s]
  double posture_gain = 0.0;      ///< k_0 [1/s] (0: see docs/controllers.md, IK)
  double limit_margin = 0.1;      ///< band next to each limit (fraction of the range)
  double limit_gain = 10.0;       ///< k_lim [1/s]
  /// Time constant [s] with which the IK's base pose follows the navigation reading (predicted
  /// with the measured base twist in between); 0 = the raw reading.
  double navigation_time = 0.05;
  VectorX q_posture;  ///< null-space posture; empty: q_ref at Reset
  /// |dq| limit per joint [rad/s]; empty: the robot's software velocity limits.
  VectorX max_joint_rate;

  void Visit(ParamVisitor& v) {
    v("ik_damping", damping, "", "IK damping at a singularity (vanishes away from it)");
    v("ik_singular_region", singular_region, "", "IK: singular values below this are damped");
    v("ik_gain", task_gain, "1/s", "IK task gain");
    v("ik_posture_gain", posture_gain, "1/s", "IK null-space posture gain");
    v("ik_limit_margin", limit_margin, "", "IK joint-limit band (fraction of the range)");
    v("ik_limit_gain", limit_gain, "1/s", "IK null-space joint-limit push-back gain");
    v("ik_navigation_time", navigation_time, "s",
      "IK base pose: time constant of its correction to the navigation reading (0 = raw)");
  }
  /// damping, singular_region, task_gain > 0; posture/limit gains, navigation_time >= 0;
  /// margin in [0, 0.5); optional per-joint lists sized.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class InverseKinematics {
 public:
  /// model: the controller's nominal model (kept by reference; must outlive this object).
  InverseKinematics(const Model& model, ConstRefVectorX default_max_rate,
                    const InverseKinematicsParams& params);

  /// Restarts from q_ref (clamped into the limits), all active joints kept as set.
  void Reset(ConstRefVectorX q_ref);
  /// One IK step of length dt towards X_WD (twist V_D feed-forward, world axes) with the base at
  /// X_WB moving with V_B (base velocity coordinates, docs/notation.md; zero = not fed forward).
  /// Returns the new q_ref. Allocation-free.
  const VectorX& Step(const Isometry3& X_WB, const Isometry3& X_WD, const Vector6& V_D, double dt,
                      const Vector6& V_B = Vector6::Zero());

  /// Which joints the IK may move (size n). Real-time safe (no allocation once sized).
  void SetActiveJoints(const JointMask& active);
  /// Positions of the inactive joints (e.g. measured), used for the kinematics (size n; the
  /// active entries are ignored).
  void SetInactivePositions(ConstRefVectorX q);
  const JointMask& active_joints() const { return active_; }

  const VectorX& q_ref() const { return q_ref_; }
  const VectorX& dq_ref() const { return dq_ref_; }
  /// The feed-forward part J^+ (V_D - J_b V_b) of the last dq_ref (no pose-error feedback, no
  /// null-space motion): its difference over one step is the reference's joint acceleration.
  const VectorX& dq_feedforward() const { return dq_ff_; }
  /// The task's own joint rate J^+ V_D at the last Step (no base reaction, no feedback): which
  /// joints the path moves (the observer's standstill hold, control_cascade.cpp).
  const VectorX& dq_task() const { return dq_task_; }
  /// Pose error of the reference configuration at the last Step.
  const Vector6& task_error() const { return task_error_; }
  /// Joints held at a hard limit in the last Step (empty set = none).
  const JointMask& limit_clamped() const { return clamped_; }
  bool any_limit_clamped() const { return clamped_.any(); }
  /// Smallest singular value of the last J and whether damping acted.
  double min_singular_value() const { return pinv_.min_singular_value(); }
  bool damped() const { return pinv_.damped(); }

 private:
  /// dq for the current J_ (columns of excluded joints zeroed) and task twist tw.
  void Solve(const Vector6& tw);
  /// Null-space motion dq_0: posture + joint-limit push-back.
  void NullspaceMotion();
  /// The base pose for this step: the filtered navigation reading (see the header comment).
  void FilterNavigation(const Isometry3& X_WB, const Vector6& V_B, double dt);
  bool HasLimits() const;

  const Model& model_;
  InverseKinematicsParams params_;
  Data data_;
  DampedPseudoInverse pinv_;
  VectorX q_full_, q_ref_, dq_ref_, dq_ff_, dq_task_, dq0_, scratch_, q_posture_, max_rate_, q_lo_,
      q_hi_;
  Matrix6X J_full_, J_;
  JointMask active_, clamped_, use_;
  Vector6 task_error_ = Vector6::Zero();
  Isometry3 X_WB_ = Isometry3::Identity();  // filtered base pose
  bool have_nav_ = false;
};

}  // namespace orbitank
