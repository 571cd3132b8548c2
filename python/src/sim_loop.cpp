#include "sim_loop.hpp"

#include <algorithm>
#include <limits>

namespace orbitank::python {

std::vector<SignalSpec> Signals(const Model& model) {
  const int n = model.njoints;
  return {
      {"t", 1, "time [s]"},
      {"q", model.nq, "link configuration (nq), ground truth"},
      {"v", model.nv, "link velocity (nv), ground truth"},
      {"theta", n, "motor positions [rad]"},
      {"dtheta", n, "motor rates [rad/s]"},
      {"tau", n, "link torques of eq. (3) [Nm]"},
      {"u", n, "commanded motor torques [Nm]"},
      {"tcp", 7, "TCP pose [p (3), quat xyzw (4)], world, ground truth"},
      {"F_ext", 6, "external wrench on the TCP [force; torque], world"},
      {"control_status", 1, "ControlStatus bits"},
      {"tank_energy", 1, "tank energy T [J] (cascade; NaN otherwise)"},
      {"position_error", 1, "controller's |p - p_d| [m] (cascade; NaN otherwise)"},
      {"tau_d", n, "desired link torques [Nm] (cascade; NaN otherwise)"},
  };
}

namespace {

void SetReference(const TickInputs& in, long k, Controller* controller) {
  if (in.reference == nullptr) return;
  const double* r = in.reference + k * in.ref_width;
  CartesianReference ref;
  ref.X_WD.translation() = Vector3(r[0], r[1], r[2]);
  ref.X_WD.linear() = Quaternion(r[6], r[3], r[4], r[5]).toRotationMatrix();  // unit: checked
  if (in.ref_width >= 13) ref.V_D = Eigen::Map<const Vector6>(r + 7);
  if (in.ref_width >= 19) ref.A_D = Eigen::Map<const Vector6>(r + 13);
  controller->SetCartesianReference(ref);  // ignored by a controller without one
}

/// Writes row k of every signal.
void LogRow(const Plant& plant, const Command& cmd, std::uint32_t status,
            const ControlCascade* cascade, long k, const std::vector<SignalSpec>& spec,
            const SignalBuffers& out) {
  const Model& model = plant.model();
  const PlantState& st = plant.state();
  const Isometry3& X = plant.data().X_WF[static_cast<std::size_t>(model.tcp_frame)];
  const Quaternion quat(X.rotation());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto put = [&](std::size_t i, const auto& values) {
    double* row = out[i] + k * spec[i].width;
    for (int j = 0; j < spec[i].width; ++j) row[j] = values[j];
  };
  const double t = st.t, stat = static_cast<double>(status);
  put(0, &t);
  put(1, st.q);
  put(2, st.v);
  put(3, st.theta);
  put(4, st.dtheta);
  put(5, plant.joint_torque());
  put(6, cmd.u);
  const double tcp[7] = {X.translation().x(),
                         X.translation().y(),
                         X.translation().z(),
                         quat.x(),
                         quat.y(),
                         quat.z(),
                         quat.w()};
  put(7, tcp);
  put(8, plant.ExternalWrenchOnTcp());
  put(9, &stat);
  const CascadeDiagnostics* d = cascade != nullptr ? &cascade->diagnostics() : nullptr;
  const double tank = d ? d->tank_energy : nan, ep = d ? d->position_error : nan;
  put(10, &tank);
  put(11, &ep);
  double* tau_d = out[12] + k * spec[12].width;
  for (int j = 0; j < spec[12].width; ++j)
    tau_d[j] = d && d->tau_d.size() == spec[12].width ? d->tau_d[j] : nan;
}

}  // namespace

LoopOutcome RunLoop(Plant& plant, Controller* controller, ControlCascade* cascade,
                    Measurement& meas, Command& cmd, const TickInputs& inputs, long steps,
                    const SignalBuffers& out, const std::atomic<bool>* interrupt) {
  const std::vector<SignalSpec> spec = Signals(plant.model());
  const int n = plant.model().njoints;
  const double dt = plant.control_dt();
  LoopOutcome outcome;
  for (long k = 0; k < steps; ++k) {
    if (interrupt != nullptr && interrupt->load(std::memory_order_relaxed)) {
      outcome.interrupted = true;
      outcome.message = "interrupted at t = " + std::to_string(plant.time()) + " s";
      break;
    }
    plant.Sense(&meas);
    std::uint32_t status = 0;
    if (controller != nullptr) {
      SetReference(inputs, k, controller);
      status = controller->Update(meas, dt, &cmd);
    } else {
      cmd.u = Eigen::Map<const VectorX>(inputs.commands + k * n, n);
    }
    LogRow(plant, cmd, status, cascade, k, spec, out);
    outcome.ticks = k + 1;
    const PlantStatus ps = plant.Step(cmd);
    if (ps != PlantStatus::kOk) {
      outcome.status = ps;
      outcome.message = std::string(ToString(ps)) + ": " + std::string(plant.last_error()) +
                        " (t = " + std::to_string(plant.time()) + " s)";
      break;
    }
  }
  FillNan(spec, outcome.ticks, steps, out);
  return outcome;
}

void FillNan(const std::vector<SignalSpec>& spec, long from, long steps, const SignalBuffers& out) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < spec.size(); ++i)
    std::fill(out[i] + from * spec[i].width, out[i] + steps * spec[i].width, nan);
}

}  // namespace orbitank::python
