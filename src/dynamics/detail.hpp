#pragma once
// Passes shared by the algorithms of src/dynamics/ (not public API).
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank::detail {

/// data.X_PB[i] = pose of body i in its parent for i >= 1; data.X_PB[0] = pose of the base in the
/// world (from q for a floating base, model.X_W_base for a fixed base).
void ComputePlacements(const Model& model, Data& data, ConstRefVectorX q);

/// data.X_W from data.X_PB, and the public data.X_WB / data.X_WF.
void ComputeWorldPoses(const Model& model, Data& data);

/// Body velocities data.V_B from data.X_PB and v (base twist for a floating base).
void ComputeVelocities(const Model& model, Data& data, ConstRefVectorX v);

/// Composite-rigid-body pass on data.X_PB: fills data.M (both triangles), data.I_C.
void CrbaPass(const Model& model, Data& data);

/// Recursive Newton-Euler on data.X_PB: out = M a + C v (+ g if with_gravity). `a` may be
/// empty (zero acceleration). Leaves body velocities in data.V_B.
void RneaPass(const Model& model, Data& data, ConstRefVectorX v, const double* a, bool with_gravity,
              RefVectorX out);

}  // namespace orbitank::detail
