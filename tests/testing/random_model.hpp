#pragma once
// Models built in code for the dynamics tests: the iiwa-like arm of docs/interpretation.md#robot on
// an 800 kg base, and random kinematic trees with physically valid inertias. Fixed seeds only.
#include <cstdint>
#include <random>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank::testing {

/// Fills nq, nv, njoints, idx_q, idx_v, default limits, from nbodies / parent / joint_type.
void FinalizeModel(Model& model);

/// 7-DOF iiwa 14 kinematics and inertials (drake URDF values, interpretation.md#robot) on an 800 kg
/// base with inertia diag(350, 400, 300), mount link merged, arm at (0.6, 0, 0.8); TCP frame "tcp"
/// at the flange (0, 0, 0.045) of link 7. Floating base: no gravity; fixed base: gravity -9.81 z.
Model MakeIiwaLikeModel(BaseType base);

struct RandomModelOptions {
  int njoints = 7;
  BaseType base = BaseType::kFloating;
  double branch_probability =
      0.3;  ///< chance a body hangs from a random earlier body, not the last one
  double prismatic_probability = 0.2;
  bool gravity = true;
};

/// A random tree: random unit axes (some exactly along +-x/y/z), random offsets and rotations,
/// random masses (0.5-20 kg, base 50-500 kg) and inertias from random boxes rotated randomly
/// (so they satisfy the triangle inequality); a "tcp" frame on the last body.
Model MakeRandomModel(std::uint32_t seed, const RandomModelOptions& options);

/// Random configuration: unit base quaternion, base position within +-1 m, joints in +-pi
/// (prismatic +-0.5 m).
VectorX RandomConfiguration(const Model& model, std::mt19937& rng);
/// Uniform in [-scale, scale]^n.
VectorX RandomVector(int n, std::mt19937& rng, double scale);
/// A random proper rotation.
Matrix3 RandomRotation(std::mt19937& rng);

}  // namespace orbitank::testing
