#pragma once
// Which Cartesian impedance law (D5): the full floating-base law (27) on the zero-momentum
// reduced model, or the tank law (36) under assumption P.4 (base treated as fixed).
// See cartesian_impedance_controller.hpp.

namespace orbitank {

enum class CartesianLaw { kFloatingBase27, kFixedBaseP4_36 };

}  // namespace orbitank
