#pragma once
// Differential inverse kinematics for Cartesian targets in position mode (Sec. 5: "inverse
// kinematics ... computed online at 1.33 kHz"), for the redundant 7-DOF arm:
//
//   dq = J^T (J J^T + lambda^2 I)^-1 (V_d - K_ik e_x)  +  (I - J^+ J) k_0 (q_posture - q_ref)
//   q_ref <- q_ref + dt_model dq         (|dq| limited by the software velocity limit)
//
// J is the 6 x n arm block of the world TCP Jacobian at (base pose from navigation, q_ref);
// e_x = [p - p_d; 2 eps] is the pose error of orientation_error.hpp (the same definition as the
// impedance law). With omega = -k e_o: d/dt |e_o|^2 / 2 = -k eta |e_o|^2 <= 0, so the orientation
// converges from anywhere but exactly 180 deg.
// lambda is the damped-least-squares damping (singularity robust, bounded dq); J^+ in the
// posture projector is the same damped inverse. Runs once per model tick, allocation-free.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

struct InverseKinematicsParams {
  double damping = 0.05;      ///< lambda of the damped least squares [m-ish]
  double task_gain = 20.0;    ///< K_ik [1/s]
  double posture_gain = 1.0;  ///< k_0 [1/s]
  VectorX q_posture;          ///< null-space posture; empty: q_ref at Reset
  /// |dq| limit per joint [rad/s]; empty: the robot's software velocity limits.
  VectorX max_joint_rate;

  void Visit(ParamVisitor& v) {
    v("ik_damping", damping, "", "damped least squares factor of the position-mode IK");
    v("ik_gain", task_gain, "1/s", "IK task gain");
    v("ik_posture_gain", posture_gain, "1/s", "IK null-space posture gain");
  }
  /// damping, task_gain > 0; posture_gain >= 0; optional per-joint lists sized.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class InverseKinematics {
 public:
  /// model: the controller's nominal model (kept by reference; must outlive this object).
  InverseKinematics(const Model& model, ConstRefVectorX default_max_rate,
                    const InverseKinematicsParams& params);

  void Reset(ConstRefVectorX q_ref);
  /// One IK step of length dt towards X_WD (twist V_D feed-forward, world axes) with the base at
  /// X_WB. Returns the new q_ref. Allocation-free.
  const VectorX& Step(const Isometry3& X_WB, const Isometry3& X_WD, const Vector6& V_D, double dt);

  const VectorX& q_ref() const { return q_ref_; }
  const VectorX& dq_ref() const { return dq_ref_; }
  /// Pose error of the reference configuration at the last Step.
  const Vector6& task_error() const { return task_error_; }

 private:
  const Model& model_;
  InverseKinematicsParams params_;
  Data data_;
  VectorX q_full_, q_ref_, dq_ref_, q_posture_, max_rate_;
  Matrix6X J_full_, J_;
  Vector6 task_error_ = Vector6::Zero();
};

}  // namespace orbitank
