#pragma once
// Integration stage: one RK4 substep (Runge-Kutta-Munthe-Kaas, integrator.hpp) of the robot and
// the free bodies from the current state, in local coordinates around it; the increment is then
// applied on the groups (the base through Integrate, each body through its SE(3) chart) and the
// integrated energy flows are booked.
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// Advances d->state by h from time t0 (d->state.t is left to the caller). No allocation.
void Substep(const PlantModel& m, double t0, double h, PlantData* d);

}  // namespace orbitank::plant
