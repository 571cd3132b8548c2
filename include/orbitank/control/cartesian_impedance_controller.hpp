// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Cartesian impedance law on the floating base (Sec. 4.2/4.3 of the paper), outer loop of Fig. 2.
// Output: the desired link torque tau_d for the torque controller (11).
//
// The applied wrench, the same for both laws (docs/controllers.md, docs/interpretation.md):
//   F_c = Lambda x_dd_d + Phi - D_c e_d - A^T K_c_const e_x + gamma F_var,
//   F_var = -A^T (K_c - K_c_const) e_x   (= w x_t of (35)),   gamma = tank valve,
//   Phi = -Lambda x_dd0 (20)/(26) (task_drift.hpp),
// which gives (33) exactly: Lambda e_dd + D_c e_d + A^T K_c_const e_x - gamma F_var = F_ext.
// The kinetic storage then changes by 1/2 e_d^T Lambda_dot e_d, which (34) moves into the
// damping (D_var = D_c - Lambda_dot/2); the tank port books it. coriolis_feedforward = false
// keeps the plant's Coriolis term in the loop instead (docs/controllers.md). With the tank
// disabled gamma = 1: K_c(q) is applied directly (the paper's "cannot ensure passivity" case).
//
// The law decides the task model (M, J, Lambda, the drift's base coupling), chosen once in the
// constructor (cartesian_law.hpp):
//  kFloatingBase27 - the full floating-base law (27) (floating_base_law.hpp): M_sigma (22),
//    J_gen, Lambda_sigma (24), projector N (23). The paper's Psi (below (26)) is garbled; in the
//    zero-momentum reduction the null-space coupling term vanishes because J_gen M_sigma^-1 N = 0,
//    and its Phi terms are -Lambda_sigma x_dd0 (task_drift.hpp).
//  kFixedBaseP4_36 (default) - the tank law (36) under assumption P.4 (fixed_base_law.hpp): base
//    treated as fixed, arm Jacobian J, M + (I+K_T)^-1 B, Lambda (30).
// The tank (32)-(35) with all its bookings is the port energy_tank_port.hpp: the law asks it for
// gamma and reports the applied wrenches, once per tick.
//
// Both: tau_d = J^T F_c + N tau_n (13a), tau_n by (14). e_x, A: orientation_error.hpp;
// e_d = V - V_d, V = J_full v the TCP twist from the full measured state (base twist from
// navigation). Singularity robustness: the eigenvalues of J M^-1 J^T, made dimensionless with the
// robot's own scale at its home pose, are floored (task_inertia.hpp; bounded Lambda, P, Q, N);
// the wrench is clamped to
// max_force / max_moment. Model terms (M, J, Lambda, P/Q, K_c, D_c, N) are updated by
// UpdateModel (every 3rd tick by default, docs/interpretation.md) and held in between; the pose
// and twist every tick.
#include <cstdint>
#include <memory>

#include <Eigen/Cholesky>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/control/cartesian_law.hpp"
#include "orbitank/control/energy_tank_port.hpp"
#include "orbitank/control/impedance_gains.hpp"
#include "orbitank/control/nullspace.hpp"
#include "orbitank/control/orientation_error.hpp"
#include "orbitank/control/task_drift.hpp"
#include "orbitank/control/task_inertia.hpp"
#include "orbitank/interface/reference.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

struct CartesianImpedanceParams {
  CartesianLaw law = CartesianLaw::kFixedBaseP4_36;
  ImpedanceGainParams gains;
  NullspaceParams nullspace;
  EnergyTankParams tank;
  /// Floor of the eigenvalues of J M^-1 J^T normalized at the home pose (task_inertia.hpp): no
  /// apparent inertia beyond 1/floor times the home pose's largest (docs/controllers.md).
  double singularity_floor = 0.25;
  double max_force = 200.0;              ///< |F_c translational| limit [N]
  double max_moment = 60.0;              ///< |F_c rotational| limit [Nm]
  bool acceleration_feedforward = true;  ///< Lambda x_dd_d term
  /// Phi of (27)/(36) (operational-space Coriolis/centrifugal, task_drift.hpp), at the model rate.
  /// On: the closed loop is (33) exactly and the tank books 1/2 e_d^T Lambda_dot e_d (34).
  /// Off: the plant's Coriolis term stays in the loop (passive by Lambda_dot - 2 mu skew, up to
  /// mu x_dot_d); see docs/controllers.md.
  bool coriolis_feedforward = true;

  void Visit(ParamVisitor& v) {
    v("law", law, "", "p4 = simplified tank law (36) under P.4, full = floating-base law (27)");
    gains.Visit(v);
    v("singularity_floor", singularity_floor, "",
      "floor of eig(J M^-1 J^T) normalized at the home pose (0 < floor < 1)");
    v("max_force", max_force, "N", "limit of the Cartesian force F_c");
    v("max_moment", max_moment, "Nm", "limit of the Cartesian moment F_c");
    v("acceleration_feedforward", acceleration_feedforward, "", "Lambda x_dd_d term");
    v("coriolis_feedforward", coriolis_feedforward, "",
      "Phi = -Lambda x_dd0 of (27)/(36); the tank then books Lambda_dot/2 (34)");
    nullspace.Visit(v);
    v("tank", tank, "", "energy tank");
  }
  /// The nested structs (tank under "tank"), floor and limits > 0.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// Everything the law computed in the last tick (for the cascade's diagnostics).
struct CartesianImpedanceState {
  Isometry3 X_WT = Isometry3::Identity();  ///< TCP pose estimate (base from navigation, q_hat)
  Vector6 V_T = Vector6::Zero();           ///< TCP twist estimate, world
  PoseError error;                         ///< e_x and its rate map
  Vector6 e_dot = Vector6::Zero();         ///< twist error V - V_D
  Vector6 F_c = Vector6::Zero();           ///< applied wrench (after clamping)
  Vector6 F_ff = Vector6::Zero();          ///< its feed-forward part Lambda x_dd_d + Phi (clamped)
  Vector6 F_var = Vector6::Zero();         ///< variable-stiffness wrench before the valve
  Matrix6 Lambda = Matrix6::Identity();    ///< (singularity-robust) task inertia in use
  double lambda_inv_min = 0.0;             ///< smallest eigenvalue of the J M^-1 J^T in use
  double singularity_measure = 1.0;        ///< min eig of the normalized J M^-1 J^T (1 at home)
  int eigen_sweeps = 0;                    ///< Jacobi sweeps of the last model update (warm start)
  bool kconst_below_kc = true;             ///< K_c - K_c_const is positive definite (bound holds)
  double V1_kinetic = 0.0, V1_potential = 0.0;  ///< 1/2 e_d^T Lambda e_d, 1/2 e_x^T K_c_const e_x
  double power_applied = 0.0;                   ///< e_d^T F_c [W]
  bool singular = false;                        ///< the singularity floor was active
  bool wrench_clamped = false;
  bool model_ok = true;  ///< the last model update was finite / SPD
};

class CartesianImpedanceController {
 public:
  /// model: the controller's own nominal model (by reference, must outlive this); frame: TCP
  /// frame index; shaped_motor_inertia: (I+K_T)^-1 B (size n); q_reference: the configuration
  /// (model.nq, e.g. the robot's home) that sets the singularity floor's scale. Throws
  /// ConfigError (also for a singular q_reference).
  CartesianImpedanceController(const Model& model, int frame, ConstRefVectorX shaped_motor_inertia,
                               const CartesianImpedanceParams& params, ConstRefVectorX q_reference);

  /// Kinematics every tick: FK, full TCP Jacobian, pose and twist at (q, v) (full floating-base
  /// coordinates, model.nq / model.nv). Allocation-free.
  void UpdateKinematics(ConstRefVectorX q, ConstRefVectorX v);
  /// Model terms at the model rate (after UpdateKinematics): M, J, Lambda, P/Q, K_c, D_c, N.
  /// Returns false if a model value is not finite (the previous terms are kept). Allocation-free.
  bool UpdateModel();
  /// Activation at the current state: model update, gains fixed at q0 (interpretation.md#table-2),
  /// tank (T = T(0) unless keep_tank) and null-space reset. Returns false if the model is not
  /// usable.
  bool Activate(bool keep_tank = false);
  /// The law -> tau_d (size n), tank integration over dt. dq: joint rates (q_hat_dot) for (14).
  /// Returns ControlStatus bits. Allocation-free.
  std::uint32_t Compute(const CartesianReference& ref, ConstRefVectorX q_joints, ConstRefVectorX dq,
                        double dt, RefVectorX tau_d);

  /// Online change of the desired stiffness and damping ratio (a timed event): the gains ramp
  /// to the new ones over ramp_time, fixed at the current Lambda (impedance_gains.hpp); the tank
  /// pays the change as variable stiffness. False (no change) for invalid values.
  /// Allocation-free.
  bool RetargetGains(const Vector6& stiffness, const Vector6& damping_ratio, double ramp_time) {
    return gains_.Retarget(stiffness, damping_ratio, Lambda_, Lambda_sqrt_, ramp_time);
  }
  /// Energy tank on/off online (energy_tank_port.hpp). Allocation-free.
  void SetTankEnabled(bool on) { tank_.SetEnabled(on); }
  /// Rate of the joint deflection, theta_dot - q_hat_dot (n), before Compute: the law's torque
  /// does its work on the motors, so the tank books it at the motor rate (default 0: the link
  /// rate; docs/interpretation.md#tank-port-rate). Allocation-free.
  void SetDeflectionRate(ConstRefVectorX rate) { deflection_rate_ = rate; }
  /// Joints left out of the task (failed drives, docs/controllers.md#supervisor): their column
  /// of J and their row and column of M are removed (M keeps its diagonal entry), so Lambda, N
  /// and tau_d are those of the remaining joints; tau_d is 0 on them. Takes effect at the next
  /// UpdateModel. Allocation-free.
  void SetJointMask(const Eigen::Array<bool, Eigen::Dynamic, 1>& masked) { masked_ = masked; }
  const CartesianImpedanceState& state() const { return state_; }
  const ImpedanceGainScheduler& gains() const { return gains_; }
  const EnergyTank& tank() const { return tank_.tank(); }
  const EnergyTankPort& tank_port() const { return tank_; }
  const CartesianLawModel& law() const { return *law_; }
  NullspaceTask& nullspace() { return nullspace_; }
  const Matrix6X& task_jacobian() const { return J_; }  ///< J_gen (27) or J (36), 6 x n
  const MatrixX& task_inertia() const { return M_; }    ///< M_sigma (22) or M + B_theta
  /// The plant's joint-space inertia with the shaped motor inertia: M_sigma (22) on a floating
  /// base whatever the law (P.4 simplifies the law (36), not the plant the position loop's
  /// feed-forward acts on; docs/interpretation.md#position-inertia), M + B_theta on a fixed one.
  /// At the configuration of the last UpdateModel; not masked. Allocation-free.
  const MatrixX& PlantJointInertia();
  const MatrixX& nullspace_projector() const { return N_; }  ///< N (23)
  /// N tau_n of (13a) applied at the last Compute (n).
  const VectorX& nullspace_torque() const { return tau_null_; }
  const Data& data() const { return data_; }
  const CartesianImpedanceParams& params() const { return params_; }
  int frame() const { return frame_; }

 private:
  bool ModelFailed();        // marks the model unusable and drops the eigen warm start
  bool UpdateTaskInertia();  // (24) Lambda, Lambda^1/2 with the singularity floor
  bool UpdateTaskModel();    // M, J, M^-1 J^T at q_ (false: not finite / not SPD)
  Vector6 FeedForward(const CartesianReference& ref) const;  // Lambda x_dd_d + Phi
  Vector6 OutputScale(const Vector6& F);                     // per-axis factor of the wrench clamp

  const Model& model_;
  int frame_;
  int n_;
  CartesianImpedanceParams params_;
  std::unique_ptr<const CartesianLawModel> law_;  // (27) or (36), chosen in the constructor
  Data data_;
  VectorX b_theta_;
  ImpedanceGainScheduler gains_;
  EnergyTankPort tank_;
  NullspaceTask nullspace_;
  TaskDrift drift_;
  CartesianImpedanceState state_;
  // Model-rate terms (held between updates).
  Matrix6X J_full_, J_, JMinv_;
  MatrixX M_, N_;
  Eigen::Matrix<double, Eigen::Dynamic, 6> MinvJt_;  // M^-1 J^T
  Eigen::LLT<MatrixX> llt_;
  Eigen::LLT<Matrix6> kconst_llt_;
  TaskInertia inertia_;  // (24) with the singularity floor, warm-started between model updates
  Matrix6 Lambda_ = Matrix6::Identity(), Lambda_sqrt_ = Matrix6::Identity();
  Vector6 Phi_ = Vector6::Zero();  // -Lambda x_dd0, held
  // Scratch.
  VectorX q_, v_, tau_n_, tau_null_, deflection_rate_;
  Matrix6X scratch_;
  Eigen::Array<bool, Eigen::Dynamic, 1> masked_;  // joints left out of the task
};

}  // namespace orbitank
