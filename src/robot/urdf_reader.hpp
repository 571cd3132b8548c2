#pragma once
// Internal: reads a URDF into a tree of rigid bodies with fixed joints already merged.
#include <string>
#include <string_view>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank::detail {

/// One rigid body of the arm = a URDF link moved by a joint, plus all links fixed to it.
/// Index 0 is the URDF root link (with its fixed children); it has no joint.
struct UrdfBody {
  std::string name;                       ///< name of the link that carries the joint
  int parent = -1;                        ///< index of the parent body (< own index)
  std::string joint_name;
  JointType joint_type = JointType::kRevolute;
  Vector3 axis = Vector3::UnitZ();        ///< unit, in this body's frame (= the joint frame)
  Isometry3 X_PJ = Isometry3::Identity(); ///< this body's frame in the parent body's frame, q = 0
  double lower = 0.0, upper = 0.0, velocity = 0.0, effort = 0.0;
  BodyInertia inertia;                    ///< merged mass properties, this body's frame
  std::vector<std::string> merged_links;  ///< links merged into this body (incl. its own)
};

/// A URDF link's frame, on the body it was merged into.
struct UrdfLinkFrame {
  std::string link;
  int body = 0;
  Isometry3 X_BL = Isometry3::Identity();
};

struct UrdfTree {
  std::string robot_name;
  std::vector<UrdfBody> bodies;           ///< depth-first, parent[i] < i, body 0 = root link
  std::vector<UrdfLinkFrame> link_frames; ///< one per URDF link
};

/// Parses and checks `xml`; `file` names the source in error messages. Throws ConfigError.
UrdfTree ReadUrdf(std::string_view xml, const std::string& file);

}  // namespace orbitank::detail
