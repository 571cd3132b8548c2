#pragma once
// CheckState stage, after every substep: the state must be finite, and no speed or joint
// deflection may exceed PlantOptions::max_speed / max_deflection (divergence). On failure the
// message names the substep or the joint and the time the state will be rolled back to.
#include "orbitank/plant/plant.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// kOk, or kNonFinite / kDiverged with d->error set. substep is 0-based, t_end its end time.
PlantStatus CheckState(const PlantModel& m, int substep, double t_end, PlantData* d);

}  // namespace orbitank::plant
