// The one place a Cartesian law is chosen (configuration time).
#include "orbitank/control/cartesian_law.hpp"

#include "orbitank/control/fixed_base_law.hpp"
#include "orbitank/control/floating_base_law.hpp"

namespace orbitank {

std::unique_ptr<const CartesianLawModel> MakeCartesianLaw(CartesianLaw law, const Model& model) {
  if (law == CartesianLaw::kFloatingBase27 && model.floating()) {
    return std::make_unique<FloatingBaseLaw>();
  }
  return std::make_unique<FixedBaseLaw>(model.nv - model.njoints);
}

}  // namespace orbitank
