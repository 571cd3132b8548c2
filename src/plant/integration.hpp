#pragma once
// Integration stage: one RK4 substep (Runge-Kutta-Munthe-Kaas, integrator.hpp) of the robot and
// the free bodies from the current state, in local coordinates around it; the increment is then
// applied on the groups (the base through Integrate, each body through its SE(3) chart) and the
// integrated energy flows are booked. The stages are forward.hpp's full right-hand side (kRk4)
// or split_forward.hpp's stiff part on the slow nodes (kMultirate, slow_terms.hpp).
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// Advances d->state by h from time t0 (d->state.t is left to the caller). No allocation.
void Substep(const PlantModel& m, double t0, double h, PlantData* d);

/// `substeps` substeps over one control period from d->state, with the stick/slip switches at
/// their boundaries; with `check`, stops at the first failed CheckState and returns its status.
/// No allocation.
PlantStatus Advance(const PlantModel& m, int substeps, bool check, PlantData* d);

/// The multirate predictor: one RK4 step of the split stages over the whole period (the slow
/// terms frozen at node 0) from d->state to its end (d->state, ledger untouched) and, by the
/// step's cubic Hermite interpolant, the state at mid-period (d->predicted_mid). No allocation.
void PredictPeriod(const PlantModel& m, PlantData* d);

}  // namespace orbitank::plant
