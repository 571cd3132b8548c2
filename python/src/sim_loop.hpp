#pragma once
// The closed (or open) loop of the batch and rollout APIs, in C++ without the GIL: per tick
// sense -> [reference] -> controller update (or the given command) -> log -> plant step, like the
// scenario runner's loop. The log goes into preallocated row-major buffers (numpy arrays owned by
// the caller), one row per tick; rows after a failure are NaN.
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/plant/plant.hpp"

namespace orbitank::python {

/// The logged signals: name and width (columns per tick) for a robot with nq, nv, n.
struct SignalSpec {
  std::string name;
  int width;
  const char* doc;
};
std::vector<SignalSpec> Signals(const Model& model);

/// Per-tick inputs, each optional (nullptr): row-major (steps x n) motor torques for an open loop,
/// (steps x ref_width) Cartesian references [p (3), quat xyzw (4), V_D (6), A_D (6)] (width 7, 13
/// or 19) for the controller (Controller::SetCartesianReference).
struct TickInputs {
  const double* commands = nullptr;
  const double* reference = nullptr;
  int ref_width = 0;
};

/// One buffer per entry of Signals(model), each steps x width doubles.
using SignalBuffers = std::vector<double*>;

struct LoopOutcome {
  long ticks = 0;  ///< ticks logged
  PlantStatus status = PlantStatus::kOk;
  std::string message;       ///< "" when every tick ran
  bool interrupted = false;  ///< stopped by the interrupt flag
};

/// Rows [from, steps) of every signal NaN.
void FillNan(const std::vector<SignalSpec>& spec, long from, long steps, const SignalBuffers& out);

/// Runs `steps` ticks from the plant's current state. `controller` may be null (open loop:
/// inputs.commands required); `cascade` is the same object when it is a ControlCascade (its
/// diagnostics are logged). Allocation-free after
/// the first tick; never throws. A set `interrupt` stops it before the next tick.
LoopOutcome RunLoop(Plant& plant, Controller* controller, ControlCascade* cascade,
                    Measurement& meas, Command& cmd, const TickInputs& inputs, long steps,
                    const SignalBuffers& out, const std::atomic<bool>* interrupt = nullptr);

}  // namespace orbitank::python
