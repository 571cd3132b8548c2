#pragma once
// Sensor model (docs/plant.md, "Sensors"): what a controller may see. The plant computes the ideal
// readings from the ground truth; this class adds white Gaussian noise (seeded), quantization and a
// delay of a whole number of control ticks, per channel (PlantOptions::sensors). Ideal by default.
#include <random>
#include <vector>

#include "orbitank/interface/measurement.hpp"
#include "orbitank/plant/plant_options.hpp"

namespace orbitank::plant {

class SensorModel {
 public:
  SensorModel() = default;
  /// Validates the options (throws ConfigError) and sizes the delay line for n joints; the noise
  /// comes from `seed` (PlantOptions::seed).
  SensorModel(const SensorOptions& options, std::uint64_t seed, int n, bool has_wrench);

  /// Restarts the noise generator from the seed and fills the delay line with `ideal` (corrupted).
  void Reset(const Measurement& ideal);
  /// Takes one sample: corrupts `ideal`, pushes it into the delay line, writes the reading that
  /// was taken delay_ticks samples ago into *out. No allocation if *out is sized.
  void Sample(const Measurement& ideal, Measurement* out);

 private:
  void Corrupt(const Measurement& ideal, Measurement* m);
  double Channel(const SensorChannel& c, double x);

  SensorOptions options_;
  std::uint64_t seed_ = 0;
  bool has_wrench_ = false;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Measurement> line_;  ///< ring buffer of delay_ticks + 1 samples
  int head_ = 0;
};

}  // namespace orbitank::plant
