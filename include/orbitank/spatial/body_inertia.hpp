// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Mass properties of one rigid body as a model describes it (mass, COM, inertia about the COM),
// and the joint kinds a tree may have. The spatial layer's own vocabulary, so that spatial
// algebra does not depend on the model layer above it.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

enum class JointType { kRevolute, kPrismatic };

/// Mass properties of one body, in its own body frame.
struct BodyInertia {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();          ///< centre of mass in the body frame [m]
  Matrix3 inertia_com = Matrix3::Zero();  ///< rotational inertia about the COM, body axes [kg m^2]
};

}  // namespace orbitank
