// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The ground-truth plant: the free-floating (or fixed-base) rigid arm with elastic joints, motor
// friction, external wrenches, contact and sensors, eqs. (1)-(4) of the paper:
//   (1) u = B theta_dd + tau + tau_f                       motor side, link-side units
//   (2) [-F_b; tau] + [J_b^T; J^T] F_ext = M_s nu_dot + C_s nu   link side (full floating base)
//   (3) tau = K (theta - q) (+ D_j (dtheta - dq), optional)      elastic joint
//   (4) M_s = [M_b M_c; M_c^T M]
// Staged use, one control tick (MuJoCo step1/step2 style):
//   plant.Sense(&m);  controller.Update(m, plant.control_dt(), &cmd);  plant.Step(cmd);
// (RunTick does the three.) Construction validates and allocates; Sense and Step never allocate
// and never throw. Details: docs/plant.md.
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/interface/measurement.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/plant/energy_ledger.hpp"
#include "orbitank/plant/fault_injection.hpp"
#include "orbitank/plant/plant_options.hpp"
#include "orbitank/plant/plant_state.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

namespace plant {
struct PlantModel;
struct PlantData;
}  // namespace plant

enum class PlantStatus {
  kOk = 0,
  kBadCommand,  ///< command of the wrong size or non-finite: rejected, state not advanced
  kNonFinite,   ///< the integration produced NaN/Inf: state kept at the last finite value
  kDiverged,    ///< a speed or joint deflection beyond PlantOptions::max_speed / max_deflection
  kStopped,     ///< an earlier step failed; Reset to continue
};

/// Short name of a status, e.g. "non-finite".
const char* ToString(PlantStatus status);

/// What happened during the last Step (for logging).
struct PlantStepInfo {
  bool torque_saturated = false;       ///< some |u| was clipped to max_motor_torque
  bool rate_limited = false;           ///< some du was clipped to max_torque_rate * dt
  bool base_torque_saturated = false;  ///< attitude control torque clipped
  bool contact = false;      ///< some wall or target contact was active at the end of the step
  int stick_events = 0;      ///< motors that came to rest (stuck) during the step
  int slip_events = 0;       ///< motors that broke away during the step
  bool lugre_stiff = false;  ///< a LuGre bristle rate sigma0 |w| h / g(w) exceeded 2: the
                             ///< step is too coarse for LuGre (raise substeps, docs/plant.md)
};

/// The robot a Plant built from these options simulates: the nominal robot with
/// options.perturbation applied (the random factors first, then the scales). Does not validate.
Robot PlantRobot(const Robot& nominal, const PlantOptions& options);

class Plant {
 public:
  /// Copies the robot (with options.perturbation applied) and sizes every buffer.
  /// Throws ConfigError on bad options (unknown frame name, non-positive rate, ...).
  Plant(const Robot& robot, const PlantOptions& options);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// A state at rest: base at the origin with identity attitude (floating base), joints at
  /// q_joints (size n), motors at the spring equilibrium theta = q (no load in orbit; with
  /// gravity on a fixed base theta = q + K^-1 g(q)), zero velocities, target at its initial pose.
  PlantState RestState(ConstRefVectorX q_joints) const;
  /// Restarts the simulation from s (validated: sizes; throws ConfigError when wrong).
  /// Zeroes the energy ledger, clears the sensor delay line and any failure.
  void Reset(const PlantState& s);

  /// Injected faults (docs/scenarios.md#faults), replacing any earlier ones; configuration time:
  /// validates (ConfigError naming faults[i]) and allocates. Their random draws restart at Reset.
  void SetFaults(const std::vector<Fault>& faults);
  const std::vector<Fault>& faults() const;
  /// The faults active in the last Sense / Step (bit i: faults()[i]).
  FaultMask active_faults() const;

  /// Fills m with the sensor readings at the current time (noise, quantization, delay as
  /// configured). Resizes m only if its size is wrong. Real-time safe.
  void Sense(Measurement* m);
  /// Advances exactly one control period 1/control_rate with zero-order hold of cmd.u (after
  /// saturation and rate limiting). On failure the state stays at the last finite value and
  /// last_error() explains; later calls return kStopped until Reset.
  PlantStatus Step(const Command& cmd);
  /// Sense -> controller.Update -> Step. *control_status receives the controller's bits (may be
  /// null).
  PlantStatus RunTick(Controller& controller, Measurement* m, Command* cmd,
                      std::uint32_t* control_status = nullptr);

  const PlantState& state() const;
  double time() const;
  double control_dt() const;
  int substeps() const;
  const EnergyLedger& energy() const;
  PlantStatus status() const;
  /// Message of the last failure ("" when none).
  std::string_view last_error() const;
  const PlantStepInfo& step_info() const;

  /// Ground-truth kinematics at the current state (ForwardKinematics(q, v) and
  /// ComputeMomentumAndEnergy done): body and frame poses, incl. the TCP X_WF[model.tcp_frame].
  const Data& data() const;
  /// The plant's own robot (perturbation applied). Controllers should use the nominal one.
  const Robot& robot() const;
  const Model& model() const;
  const PlantOptions& options() const;

  /// F_ext [force; torque about the TCP origin] in world axes acting on the robot TCP at the
  /// current state: scripted wrenches on the TCP frame plus contact forces on the TCP.
  Vector6 ExternalWrenchOnTcp() const;
  /// The same for any frame index (0 if nothing acts on it).
  Vector6 ExternalWrenchOnFrame(int frame) const;
  /// Link torques tau of eq. (3) at the current state (n), incl. joint damping.
  const VectorX& joint_torque() const;
  /// Motor friction torques tau_f of eq. (1) at the current state (n) (for observer checks).
  const VectorX& friction_torque() const;
  /// Motor torque applied during the last step (after saturation) (n).
  const VectorX& applied_torque() const;
  /// Total [linear; angular about the world origin] momentum of robot + target, world axes.
  Vector6 TotalMomentum() const;
  /// Pose of the target body (identity if disabled).
  Isometry3 TargetPose() const;

 private:
  std::unique_ptr<const plant::PlantModel> model_;  // immutable after construction
  std::unique_ptr<plant::PlantData> data_;          // state and scratch
};

}  // namespace orbitank
