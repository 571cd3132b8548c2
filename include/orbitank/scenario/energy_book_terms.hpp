// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The two terms every energy book of a run is made of (the controller's margin in metrics.hpp,
// the passivity books in passivity_margin.hpp): the work through a port, integrated from its
// power sample by sample, and the change of a storage since the start, net of the jumps a step
// of the reference x_d puts into it (that energy enters through the reference, not a port).
// Allocation-free.

namespace orbitank {

/// W(t) = int_0^t P ds by the trapezoidal rule over the control tick (as for the port of (39)).
class PortWork {
 public:
  /// The first sample: W = 0 from here.
  void Start(double power) { power_prev_ = power; }
  void Add(double power, double dt) {
    work_ += 0.5 * dt * (power + power_prev_);
    power_prev_ = power;
  }
  double work() const { return work_; }

 private:
  double power_prev_ = 0.0, work_ = 0.0;
};

/// S(t) - S(0), where every jump of S at a step of the reference is moved into S(0).
class StorageChange {
 public:
  void Start(double storage) { storage0_ = storage_prev_ = storage; }
  /// The storage at this sample; reference_jump: x_d stepped since the last sample.
  void Add(double storage, bool reference_jump) {
    if (reference_jump) storage0_ += storage - storage_prev_;
    storage_prev_ = storage;
  }
  /// S(t) - S(0) at the last sample.
  double change() const { return storage_prev_ - storage0_; }

 private:
  double storage0_ = 0.0, storage_prev_ = 0.0;
};

}  // namespace orbitank
