#pragma once
// Fault stage (docs/scenarios.md#faults): the injected faults of plant/fault_injection.hpp.
// Sensor faults act on the sample the sensor model produced (after noise, quantization and the
// common delay), actuator faults on the held motor torque after saturation and rate limit.
// Sized and validated by the constructor; Reset, ApplySensors and ApplyActuators allocate nothing.
#include <cstdint>
#include <random>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/interface/measurement.hpp"
#include "orbitank/plant/fault_injection.hpp"

namespace orbitank::plant {

class FaultInjector {
 public:
  FaultInjector() = default;
  /// Validates every fault for n joints (throws ConfigError naming faults[i]); a wrench fault
  /// needs a reported F/T sensor. At most 64 faults.
  FaultInjector(const std::vector<Fault>& faults, int n, bool has_wrench);

  bool empty() const { return faults_.empty(); }
  const std::vector<Fault>& faults() const { return faults_; }
  /// Restarts the random draws from the seeds; the next sample primes the held values.
  void Reset();
  /// The sensor faults active at s->t, in place on the sample (stale bits set as configured).
  void ApplySensors(Measurement* s);
  /// The actuator faults active at time t on the held torque u (n); locked[j] = 1 for a
  /// braked motor, else 0.
  void ApplyActuators(double t, RefVectorX u, std::vector<std::uint8_t>* locked);
  /// Faults active in the last ApplySensors / ApplyActuators (bit i: faults()[i]).
  FaultMask active() const { return active_; }

 private:
  void ApplyOne(int i, Measurement* s);
  void Replace(const Fault& f, const Measurement& src, Measurement* s) const;
  void SetNaN(const Fault& f, Measurement* s) const;
  void MarkStale(const Fault& f, Measurement* s) const;
  template <class F>
  void ForValues(const Fault& f, Measurement* s, F&& op) const;
  double Uniform(int i) { return uniform_(rng_[static_cast<std::size_t>(i)]); }

  std::vector<Fault> faults_;
  int n_ = 0;
  std::vector<std::mt19937_64> rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Measurement> ring_;    ///< the last samples before the faults (extra delay)
  std::vector<Measurement> frozen_;  ///< per fault: the sample at its onset (stuck)
  std::vector<std::uint8_t> was_active_;
  Measurement held_;  ///< the last output (dropout, intermittent)
  int head_ = 0;
  bool primed_ = false;
  FaultMask active_ = 0;
};

}  // namespace orbitank::plant
