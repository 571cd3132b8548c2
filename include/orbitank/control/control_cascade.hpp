// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The complete control structure of Fig. 2 as one Controller:
//
//   sensors (theta, theta_dot, tau, tau_dot, base pose/twist from navigation)
//     -> q_hat = theta - K^-1 tau, q_hat_dot = theta_dot - K^-1 tau_dot (interpretation.md#sensors)
//     -> [position mode]  joint reference (or Cartesian target -> inverse kinematics at the model
//                         rate) -> joint position controller (integrator, anti-windup) -> tau_d
//        [impedance mode] Cartesian impedance (27) or (36) + null space (13a)/(14)/(23)
//                         + energy tank (32)-(35) -> tau_d
//     -> torque controller (11) + friction observer -> u, (- K_D theta_dot in position mode)
//     -> torque and torque-rate saturation -> Command::u
//
// Rates (interpretation.md#rates): Update runs at the control rate (4 kHz); model terms (M, J, Jdot
// v, Lambda, P/Q, K_c, D_c, N) and the IK step every model_update_period-th tick (3: 4/3 kHz, held
// in between; 1: every tick). Mode switches blend tau_d and the K_D term with a C^1 ramp over
// mode_blend_time, and the position integrator is preloaded (bumpless), so u does not jump.
//
// Safety (docs/controllers.md#supervisor): every reading passes the FaultSupervisor first, which
// bridges implausible, stale or non-finite samples by their prediction (status
// kControlSensorFault, kControlBadInput for non-finite ones), detects locked and limp drives and
// latches a safe hold when bridging lasts too long. A failed drive leaves the Jacobian, the
// null space and the IK (Reconfigure, cascade_reconfigure.cpp); its motor torque ramps to 0.
// Safe hold (latched, or a non-finite model value) -> "hold with damping": u = -hold_damping *
// theta_dot (non-finite entries read as 0), saturated, status kControlBadInput / kControlSafeHold;
// internal states are frozen and re-initialized from the first valid measurement afterwards. Output
// is always finite and within |u| <= max_motor_torque, |du/dt| <= max_torque_rate (the robot's
// drive limits unless overridden). All parameters are validated in the constructor (ConfigError).
// Update allocates nothing, also on model-update ticks.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/control/cartesian_impedance_controller.hpp"
#include "orbitank/control/fault_supervisor.hpp"
#include "orbitank/control/friction_observer.hpp"
#include "orbitank/control/gravity_compensation.hpp"
#include "orbitank/control/inverse_kinematics.hpp"
#include "orbitank/control/joint_position_controller.hpp"
#include "orbitank/control/joint_torque_controller.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

enum class ControlMode { kPosition, kImpedance };
constexpr EnumTable<ControlMode, 2> EnumNamesOf(ControlMode) {
  return {{{"impedance", ControlMode::kImpedance}, {"position", ControlMode::kPosition}}};
}

/// Which link-angle estimate feeds kinematics and the outer loops.
enum class LinkEstimate {
  kDeflectionCorrected,  ///< q_hat = theta - K^-1 tau (interpretation.md#sensors, default)
  kMotor                 ///< q_bar = theta (the DLR motor-position form, g = 0)
};
constexpr EnumTable<LinkEstimate, 2> EnumNamesOf(LinkEstimate) {
  return {{{"deflection_corrected", LinkEstimate::kDeflectionCorrected},
           {"motor", LinkEstimate::kMotor}}};
}

struct CascadeParams {
  JointTorqueControllerParams torque;  ///< Table 1 via interpretation.md#table-1
  FrictionObserverParams friction;     ///< section 1.4
  JointPositionControllerParams
      position;  ///< Table 1 K_D via interpretation.md#table-1, designed K_P/K_I/D_P
  InverseKinematicsParams ik;
  CartesianImpedanceParams impedance;  ///< Table 2 via interpretation.md#table-2, tank defaults
                                       ///< interpretation.md#tank, law (36)
  int model_update_period = 3;  ///< interpretation.md#rates: 3 = 4/3 kHz at 4 kHz, 1 = every tick
  ControlMode initial_mode = ControlMode::kImpedance;
  LinkEstimate link_estimate = LinkEstimate::kDeflectionCorrected;
  double mode_blend_time = 0.05;         ///< [s], >= 0
  double reconfigure_blend_time = 0.05;  ///< [s], >= 0: impedance law across a failed drive
  double hold_damping = 20.0;            ///< safe reaction gain [Nm s/rad], >= 0
  VectorX max_motor_torque;              ///< |u| limits; empty: robot drives
  VectorX max_torque_rate;               ///< |du/dt| limits [Nm/s]; empty: robot drives
  VectorX max_link_torque;               ///< |tau_d| limits; empty: model effort limits
  std::string tcp_frame;                 ///< empty: model.tcp_frame
  SupervisorParams supervisor;  ///< plausibility checks, failure detection (docs/controllers.md)

  /// The keys of `controller:` in a scenario (type cascade), flat as in docs/scenarios.md.
  void Visit(ParamVisitor& v) {
    v("mode", initial_mode, "", "impedance (safe interaction) or position (high accuracy)");
    v("model_divider", model_update_period, "",
      "model terms every n-th tick (3: 4/3 kHz as in Sec. 5)");
    impedance.Visit(v);
    torque.Visit(v);
    position.Visit(v);
    ik.Visit(v);
    friction.Visit(v);
    v("link_estimate", link_estimate, "",
      "deflection_corrected (theta - K^-1 tau) or motor (theta)");
    v("mode_blend_time", mode_blend_time, "s", "blend time of a mode switch");
    v("reconfigure_blend_time", reconfigure_blend_time, "s",
      "impedance mode: the law's torque blends from the last one before a drive failed to the "
      "remaining joints' law over this time (0 = switch in one tick)");
    v("hold_damping", hold_damping, "Nm s/rad", "safe-hold damping on bad measurements");
    v("supervisor", supervisor, "", "fault supervisor: plausibility, bridging, failed drives");
  }
  /// Every nested struct, the model divider in [1, 1000], times and gains >= 0, optional
  /// per-joint limits sized.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// Everything a log needs, refreshed by every Update.
struct CascadeDiagnostics {
  double t = 0.0;
  ControlMode mode = ControlMode::kImpedance;
  double mode_blend = 1.0;     ///< 0..1 progress of the last mode switch
  bool model_updated = false;  ///< model terms were recomputed this tick
  bool safe_hold = false;      ///< u = -d theta_dot: no law, no torque loop (11) this tick
  std::uint32_t status = 0;    ///< ControlStatus bits
  // Pose (as the controller estimates it).
  Isometry3 X_WT = Isometry3::Identity();  ///< TCP pose estimate
  Isometry3 X_WD = Isometry3::Identity();  ///< desired TCP pose
  Vector6 e_x = Vector6::Zero();           ///< [p - p_d; 2 eps]
  Vector6 e_dot = Vector6::Zero();         ///< twist error
  double position_error = 0.0;             ///< |p - p_d| [m]
  double orientation_error = 0.0;          ///< rotation angle of the error [rad]
  // Joint level.
  VectorX q_hat, dq_hat;  ///< link estimate and rate
  VectorX q_ref;          ///< position-mode joint reference (from IK or user)
  VectorX tau_d, u, tau_f_hat;
  // Impedance.
  Vector6 F_c = Vector6::Zero();
  Vector6 F_ff = Vector6::Zero();  ///< the feed-forward part of F_c
  VectorX tau_null;                ///< N tau_n of (13a), impedance share
  Matrix6 K_c = Matrix6::Zero(), D_c = Matrix6::Zero(), K_c_const = Matrix6::Zero();
  bool kconst_below_kc = true;       ///< K_c - K_c_const positive definite (eigenvalues: log side)
  Vector6 K_w = Vector6::Zero();     ///< natural frequencies [rad/s]
  double lambda_inv_min = 0.0;       ///< min eig(J M^-1 J^T) in use [1/kg or 1/(kg m^2)]
  double singularity_measure = 1.0;  ///< min eig of the normalized J M^-1 J^T (1 at home)
  // Tank.
  double tank_energy = 0.0;   ///< T [J]
  double tank_state = 0.0;    ///< x_t
  double tank_inflow = 0.0;   ///< sigma delta P_diss [W] (dissipation in)
  double tank_outflow = 0.0;  ///< P_out [W] (power out to the variable stiffness)
  double tank_deficit = 0.0;  ///< booked outflow the tank could not cover [J] (0 when passive)
  double tank_energy_in = 0.0, tank_energy_out = 0.0;  ///< integrals [J]
  double gamma = 1.0, sigma = 1.0;                     ///< valves
  // Passivity check (39).
  double V1_kinetic = 0.0, V1_potential = 0.0, V1 = 0.0;  ///< V1 = kinetic + potential + T
  double power_applied = 0.0;                             ///< e_dot^T F_c
  // Supervisor.
  SupervisorState supervisor = SupervisorState::kNominal;
  std::uint32_t failed_joints = 0;  ///< bit j: drive j failed (the cascade runs without it)
};

class ControlCascade : public Controller, public Telemetry {
 public:
  /// Copies the robot as its own nominal model. Throws ConfigError for any invalid parameter
  /// (wrong sizes, negative gains, non-SPD matrices, bad rates) or an unknown TCP frame.
  ControlCascade(const Robot& robot, const CascadeParams& params = CascadeParams());
  ~ControlCascade() override;

  void Activate(const Measurement& m) override;
  std::uint32_t Update(const Measurement& m, double dt, Command* cmd) override;
  const char* name() const override { return "control_cascade"; }

  /// Switches mode without a torque jump (blend + bumpless integrator). Real-time safe.
  void SetMode(ControlMode mode);
  ControlMode mode() const { return mode_; }
  /// Desired TCP motion. Impedance mode: x_d of the law; position mode: target of the IK.
  void SetCartesianReference(const CartesianReference& ref) override;
  /// Joint reference for position mode (dq, tau_ff may be empty = 0). Throws ConfigError on
  /// wrong sizes (not real-time: call with the right sizes).
  void SetJointReference(ConstRefVectorX q, ConstRefVectorX dq = VectorX(),
                         ConstRefVectorX tau_ff = VectorX());
  /// Null-space posture q_n of (14).
  void SetNullspacePosture(ConstRefVectorX q_n);
  /// Online changes of a timed event (cascade_change.cpp): stiffness, damping and null-space
  /// gains ramp (impedance_gains.hpp), the tank switches, the mode blends (SetMode).
  std::string ChangeProblem(const ControllerChange& change) const override;
  void ApplyChange(const ControllerChange& change) override;
  /// A drive declared failed (0-based joint; e.g. by a scenario event): from the next Update the
  /// cascade runs without it, as after a detected failure. Real-time safe.
  void DeclareJointFailure(int joint, JointFailure kind);
  const FaultSupervisor& supervisor() const { return supervisor_; }

  /// Telemetry (cascade_telemetry.cpp): the storage of (38) / (31), the port, and the log
  /// channels of the last Update.
  const Telemetry* telemetry() const override { return this; }
  bool TorqueLoopGains(VectorX* k_T, VectorX* k_S) const override {
    *k_T = params_.torque.k_T;
    *k_S = params_.torque.k_S;
    return true;
  }
  bool IgnoresBaseMotion() const override {
    return params_.impedance.law == CartesianLaw::kFixedBaseP4_36;
  }
  std::vector<TelemetryChannel> Channels() const override;
  void Sample(TelemetrySample* out) const override;
  void Log(double* values) const override;

  const CascadeDiagnostics& diagnostics() const { return diag_; }
  const CascadeParams& params() const { return params_; }
  const Robot& robot() const { return robot_; }
  /// The components (read access for tests and logs).
  const JointTorqueController& torque_controller() const { return torque_; }
  const FrictionObserver& friction_observer() const { return friction_; }
  const JointPositionController& position_controller() const { return position_; }
  const CartesianImpedanceController& impedance_controller() const { return *impedance_; }
  const InverseKinematics& inverse_kinematics() const { return *ik_; }

 private:
  bool MeasurementFinite(const Measurement& m) const;
  /// Activate on a supervised reading (keeps the supervisor's failures and state).
  void ActivateFrom(const Measurement& m);
  /// The failed drives leave the task model, the null space and the IK (bumpless).
  void Reconfigure();
  void PreloadAfterReconfigure();
  /// Impedance mode: tau_d_imp_ from the last torque before the reconfiguration to the law of
  /// the remaining joints over reconfigure_blend_time (C^1), so u does not step.
  void BlendAfterReconfigure(double dt);
  /// Zeroes the failed drives' entries of v.
  void MaskFailed(RefVectorX v) const;
  /// Hold with damping (safe reaction); returns the status.
  std::uint32_t SafeHold(const Measurement& m, double dt, Command* cmd);
  /// Re-activation after a safe hold; false while it is not possible.
  bool Reactivate(const Measurement& m);
  void ComputeLinkEstimate(const Measurement& m);
  /// Model-rate terms of the impedance law and the IK step; false if the model is unusable.
  bool UpdateModelTerms(const Measurement& m, double dt);
  /// Position mode with a Cartesian target: q_d, dq_d from the IK, interpolated to this tick.
  void InterpolateIkReference(double dt);
  /// Weight of the position-mode tau_d, advancing the mode blend by dt.
  double PositionWeight(double dt);
  /// tau_d of the outer loop(s), blended and clamped; returns status bits.
  std::uint32_t OuterLoop(double w_pos, double dt);
  /// The friction observer's standstill hold per joint (position mode, control_cascade_position).
  void UpdateObserverHold(double w_pos);
  /// u from tau_d: (11), friction observer, K_D term, saturation; false if not finite.
  bool InnerLoop(const Measurement& m, double w_pos, double dt);
  void Saturate(double dt, RefVectorX u);
  void Emit(Command* cmd);  // u -> cmd, remembered for the rate limit
  void FillDiagnostics(const Measurement& m, double w_pos, bool model_tick, bool impedance_ran);
  void FillTankDiagnostics(bool flowing);  // flowing: the tank integrated this tick
  void EnterPosition();
  /// Places the position loop's poles at the current model; false if a joint failed.
  bool DesignPosition();
  /// At the home pose, in the constructor: throws ConfigError with the reason.
  void RequireStablePositionDesign();
  void EnterImpedance();

  Robot robot_;
  CascadeParams params_;
  int n_ = 0;
  VectorX K_inv_, b_theta_;
  JointTorqueController torque_;
  FrictionObserver friction_;
  JointPositionController position_;
  std::unique_ptr<InverseKinematics> ik_;
  std::unique_ptr<CartesianImpedanceController> impedance_;
  GravityCompensation gravity_;  // g(q_hat) of the model (zero in orbit)
  FaultSupervisor supervisor_;
  int fail_generation_ = 0;  // the supervisor's failure count the task model was built for
  CascadeDiagnostics diag_;

  ControlMode mode_ = ControlMode::kImpedance, prev_mode_ = ControlMode::kImpedance;
  double blend_ = 1.0;
  double reconfigure_blend_ = 1.0;  // progress of the blend after a reconfiguration (1 = done)
  bool active_ = false, need_reactivate_ = false, cartesian_target_ = false;
  bool tank_live_ = false;  // the tank was activated once: re-activations keep its energy
  bool cart_ref_set_ = false, joint_ref_set_ = false, first_tick_ = true, posture_set_ = false;
  long tick_ = 0;
  int ik_age_ = 0;  // control ticks since the last IK step
  bool have_dq_ik_prev_ = false;
  CartesianReference cart_ref_;
  VectorX q_d_, dq_d_, tau_ff_;
  // Scratch / state.
  VectorX theta_, dtheta_, ddq_d_, dq_ik_prev_, tau_ff_pos_;  // motor state, IK feed-forward
  VectorX q_full_, v_full_, q_hat_, dq_hat_, deflection_rate_, tau_d_pos_, tau_d_imp_, tau_d_, u_,
      u_c_, u_prev_, kd_term_, u_max_, du_max_, tau_d_max_, posture_,
      tau_d_imp_held_;  // the impedance torque of the tick before a reconfiguration
  Eigen::Array<bool, Eigen::Dynamic, 1> saturated_, integrator_hold_, observer_hold_;
  JointMask ik_active_;  // the IK's active joints: the drives that have not failed
};

}  // namespace orbitank
