// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rigid multibody model: an immutable kinematic tree with an optional free-floating root.
// All per-call results and scratch live in orbitank::Data (model/data.hpp): Model/Data split.
//
// Conventions (docs/notation.md):
//  - Body 0 is the base (the satellite bus, with the arm's mount merged into it). It is either
//    free-floating (a 6-DOF free joint to the world) or fixed at X_W_base.
//  - Bodies 1..nbodies-1 each hang on one 1-DOF joint (revolute or prismatic) from parent[i] < i.
//  - Floating base: q = [p_WB (3), quaternion of R_WB as x y z w (4), joints (n)], nq = 7 + n;
//                   v = [v_B expressed in B (3), omega_B expressed in B (3), joint rates (n)], nv = 6 + n.
//    (v_B = velocity of the base origin. This is Pinocchio's LOCAL free-flyer convention; MuJoCo's
//    free joint uses [world linear, body angular] instead.)
//  - Fixed base: q = joints, v = joint rates, nq = nv = n.
//  - Spatial 6-vectors are ordered [linear; angular] everywhere (twists and wrenches).
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"
#include "orbitank/spatial/body_inertia.hpp"

namespace orbitank {

enum class BaseType { kFloating, kFixed };
constexpr EnumTable<BaseType, 2> EnumNamesOf(BaseType) {
  return {{{"floating", BaseType::kFloating}, {"fixed", BaseType::kFixed}}};
}

/// A named frame rigidly attached to a body (TCP, sensor, contact point ...).
struct Frame {
  std::string name;
  int body = 0;                                ///< index of the body it is fixed to
  Isometry3 X_BF = Isometry3::Identity();      ///< pose of the frame in the body frame
};

struct Model {
  std::string name;
  BaseType base_type = BaseType::kFloating;
  int nq = 0;        ///< configuration size
  int nv = 0;        ///< velocity size
  int njoints = 0;   ///< number of 1-DOF joints (arm joints), = nbodies - 1
  int nbodies = 0;   ///< number of bodies including the base (body 0)

  // Per body (size nbodies; entry 0 is the base and its joint fields are unused).
  std::vector<std::string> body_names;
  std::vector<int> parent;                 ///< parent body index; parent[0] = -1
  std::vector<JointType> joint_type;       ///< type of the joint connecting body i to parent[i]
  std::vector<Vector3> axis;               ///< joint axis, unit, in body i's frame
  std::vector<Isometry3> X_PJ;             ///< pose of body i's frame in its parent's frame at joint position 0
  std::vector<BodyInertia> inertia;        ///< mass properties of each body
  std::vector<int> idx_q;                  ///< index of body i's joint coordinate in q (-1 for the base)
  std::vector<int> idx_v;                  ///< index of body i's joint rate in v (-1 for the base)

  // Per joint j = 0..njoints-1 (joint j moves body j+1).
  std::vector<std::string> joint_names;
  VectorX q_lower, q_upper;                ///< position limits [rad or m]
  VectorX velocity_limit;                  ///< hard velocity limits [rad/s or m/s]
  VectorX effort_limit;                    ///< link torque limits [Nm or N]

  Vector3 gravity = Vector3::Zero();       ///< gravity in the world frame [m/s^2]; zero in orbit
  Isometry3 X_W_base = Isometry3::Identity();  ///< base pose in the world (fixed base only)

  std::vector<Frame> frames;               ///< named frames
  int tcp_frame = -1;                      ///< index into frames of the tool centre point

  bool floating() const { return base_type == BaseType::kFloating; }
  /// Offset of the first arm joint in v (6 for a floating base, 0 otherwise).
  int joint_v_offset() const { return floating() ? 6 : 0; }
  int joint_q_offset() const { return floating() ? 7 : 0; }
  /// Index of a frame by name, or -1.
  int FrameIndex(const std::string& frame_name) const;
  /// The neutral configuration: base at the origin with identity attitude, joints at 0.
  VectorX Neutral() const;
  /// Checks internal consistency (sizes, parent ordering, positive-definite inertias,
  /// unit axes); throws ConfigError naming the offending element.
  void Validate() const;
};

}  // namespace orbitank
