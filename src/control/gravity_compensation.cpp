// Gravity compensation of the link-side estimate; see gravity_compensation.hpp.
#include "orbitank/control/gravity_compensation.hpp"

#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {

GravityCompensation::GravityCompensation(const Model& model)
    : model_(model), data_(model), active_(model.gravity.squaredNorm() > 0.0) {
  zero_v_.setZero(model.nv);
  g_.setZero(model.njoints);
}

void GravityCompensation::Update(ConstRefVectorX q) {
  if (!active_) return;
  // (4) at zero velocity: the RNEA bias is g(q) alone.
  const VectorX& nle = NonLinearEffects(model_, data_, q, zero_v_);
  g_ = nle.segment(model_.joint_v_offset(), model_.njoints);
}

}  // namespace orbitank
