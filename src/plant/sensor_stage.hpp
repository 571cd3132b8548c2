#pragma once
// Sensor stage: the ideal readings at the current state (ground truth), then the sensor model
// (sensors.hpp: noise, quantization, delay), then the injected sensor faults (fault_stage.hpp),
// one new sample per control tick.
#include "orbitank/interface/measurement.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// Ground-truth readings at the current state into d->ideal (d->data up to date).
void IdealMeasurement(const PlantModel& m, PlantData* d);
/// The reading of the current tick into *out (resized only if its size is wrong).
void Sense(const PlantModel& m, PlantData* d, Measurement* out);

}  // namespace orbitank::plant
