// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a controller reports besides its command, for logs and metrics only (never fed back):
// the standard quantities the passivity metrics need, and named channels for the run log.
// The runner reads them after every Update, outside the control step; a controller without
// telemetry (Controller::telemetry() == nullptr) runs too, its metrics then have no storage.
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

/// Where a channel's columns go in the run log (timeseries.csv), next to related columns.
enum class TelemetryGroup {
  kTaskError,    ///< after the TCP errors (e.g. the controller's own pose and twist error)
  kJointTorque,  ///< after the motor torques u (e.g. desired torque, friction estimate)
  kTank,         ///< after the plant's friction torque (energy tank state and flows)
  kTaskWrench,   ///< after the external wrench (e.g. the commanded Cartesian wrench)
  kStorage,      ///< before the storage column (parts of the storage function)
  kStiffness,    ///< after the passivity margin (e.g. eigenvalues of the stiffness)
  kOther         ///< at the end of the row
};

/// One named block of log values: columns "<name>_<suffix>" (or "<name>_1".."<name>_<size>"
/// without suffixes; just "<name>" for a scalar).
struct TelemetryChannel {
  std::string name;
  int size = 1;
  std::vector<std::string> suffixes;  ///< empty, or size entries
  TelemetryGroup group = TelemetryGroup::kOther;
  /// SI unit of the columns for the log's sidecar ("1" if dimensionless): one for all, or size
  /// entries.
  std::vector<std::string> units;
};

/// The standard quantities of the last Update.
struct TelemetrySample {
  /// The controller has a storage function V of the port (e_dot, F_ext): the passivity margin
  /// int e_dot^T F_ext dt - (V(t) - V(0)) is defined. Otherwise storage and port are 0.
  bool has_storage = false;
  bool has_tank = false;  ///< an energy tank is active (tank_energy defined)
  double storage = 0.0;   ///< V [J], e.g. V1 of (38) with the tank, V of (31) without
  Vector6 port_velocity = Vector6::Zero();  ///< e_dot: the port power is e_dot^T F_ext [W]
  double tank_energy = 0.0;                 ///< T [J]
  // For the true-energy book (scenario/passivity_margin.hpp); 0 / null without storage:
  double spring_energy = 0.0;  ///< the virtual spring's part of the storage not paid by a tank [J]
  Vector6 task_wrench = Vector6::Zero();    ///< commanded Cartesian wrench F_c (world) [N, Nm]
  const VectorX* desired_torque = nullptr;  ///< tau_d of a joint torque loop (n), or null
  /// The part of task_wrench that the reference feeds forward (e.g. Lambda x_dd_d) [N, Nm].
  Vector6 feedforward_wrench = Vector6::Zero();
  /// The part of desired_torque outside J^T F_c (a null-space torque, n), or null [Nm].
  const VectorX* nullspace_torque = nullptr;
  /// The law and its joint torque loop acted this tick: task_wrench, nullspace_torque and the
  /// loop's shaping were applied (false in a safe hold, where u = -d theta_dot).
  bool law_active = true;
};

class Telemetry {
 public:
  virtual ~Telemetry() = default;
  /// The log channels in order (setup time; may allocate).
  virtual std::vector<TelemetryChannel> Channels() const = 0;
  /// The standard quantities of the last Update. Allocation-free.
  virtual void Sample(TelemetrySample* out) const = 0;
  /// The channel values of the last Update, concatenated in Channels() order into values (as
  /// many as the channels' sizes add up to). Called for logged rows only. Allocation-free.
  virtual void Log(double* values) const = 0;
};

}  // namespace orbitank
