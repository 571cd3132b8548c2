#pragma once
// Internal: one tick of the plant and the controller's telemetry as the passivity books see it
// (orbitank/scenario/passivity_margin.hpp). Used by the runner; not installed.
#include "orbitank/control/gravity_compensation.hpp"
#include "orbitank/interface/telemetry.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/scenario/passivity_margin.hpp"

namespace orbitank {

class PassivityProbe {
 public:
  /// b: the plant's motor inertia B (n); b_theta: the torque-shaped motor inertia B_theta = (I +
  /// K_T)^-1 B of (11) (n); d_s: the torque loop's tau_dot gain D_s = (I + K_T)^-1 K_S [s] (n); k:
  /// joint stiffness K. plant_model: the plant's model (its gravity; must outlive the probe).
  /// world_anchored: the law ignores the base motion (36, P.4), so the spring's reaction on a
  /// floating base is a port; law (27) contains it.
  PassivityProbe(const Model& plant_model, const VectorX& b, const VectorX& b_theta,
                 const VectorX& d_s, const VectorX& k, bool world_anchored)
      : b_(b),
        b_theta_(b_theta),
        d_s_k_(d_s.cwiseProduct(k)),
        k_inv_(k.cwiseInverse()),
        gravity_(plant_model),
        base_port_(world_anchored && plant_model.floating()) {}
  /// ts: the controller's telemetry of the tick (its storage and port: the controller book);
  /// ctrl_port_power: e_dot^T F_ext; V_D: the reference twist (world). Allocates nothing.
  PassivitySample Sample(double t, const TelemetrySample& ts, const Plant& plant,
                         const Vector6& V_D, double ctrl_port_power, bool reference_jump) const;

 private:
  /// The torque loop's shaping storage and its port power into the links (while it runs).
  void LoopStorageAndPower(const Plant& plant, PassivitySample* s) const;

  VectorX b_, b_theta_, d_s_k_, k_inv_;
  mutable GravityCompensation gravity_;  ///< g(q) of the plant (a cache: Sample is const)
  bool base_port_ = false;
};

}  // namespace orbitank
