#pragma once
// Internal: the URDF tree -> rigid-body Model step shared by LoadUrdfModel (URDF alone) and
// LoadRobot (URDF + sidecar, which adds a bus body and moves the root to its mount pose).
#include <string>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"
#include "urdf_reader.hpp"

namespace orbitank::detail {

/// How the base body is formed. The defaults give the URDF alone: the root link is the base.
struct BaseSpec {
  BaseType type = BaseType::kFixed;
  std::string name;                               ///< body 0's name; "" = the root link's
  BodyInertia bus;                                ///< extra base body (base frame); mass 0: none
  Isometry3 X_base_root = Isometry3::Identity();  ///< pose of the URDF root link, base frame
  Vector3 gravity = Vector3::Zero();              ///< world frame [m/s^2]
  Isometry3 X_W_base = Isometry3::Identity();     ///< fixed base only
  std::string mass_hint;                          ///< appended to the "base has no mass" error
};

/// The Model of `tree` with the base of `base`; frames: every URDF link, and body 0's name.
/// `source` names the files in error messages. Does not call Model::Validate.
Model BuildRigidModel(const UrdfTree& tree, const BaseSpec& base, const std::string& model_name,
                      const std::string& source);

/// Reads a whole file; `what` names it in the error message.
std::string ReadTextFile(const std::string& path, const char* what);

}  // namespace orbitank::detail
