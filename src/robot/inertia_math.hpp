#pragma once
// Internal helpers of the robot loader: moving and combining rigid-body mass properties.
#include <string>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank::detail {

/// The mass properties `b` (given in frame L) expressed in frame A, where X_AL is L's pose in A:
/// com_A = X_AL com_L, I_A = R_AL I_L R_AL^T (still about the COM).
inline BodyInertia TransformInertia(const Isometry3& X_AL, const BodyInertia& b) {
  BodyInertia out;
  out.mass = b.mass;
  out.com = X_AL * b.com;
  const Matrix3 R = X_AL.linear();
  out.inertia_com = R * b.inertia_com * R.transpose();
  out.inertia_com = 0.5 * (out.inertia_com + out.inertia_com.transpose());
  return out;
}

/// Accumulates rigid parts in one frame and returns their combination (parallel-axis theorem).
class InertiaAccumulator {
 public:
  void Add(const BodyInertia& b) {
    if (b.mass == 0.0 && b.inertia_com.isZero(0.0)) return;
    parts_mass_ += b.mass;
    first_moment_ += b.mass * b.com;
    // inertia about the frame origin: I_com + m (|c|^2 1 - c c^T)
    inertia_origin_ += b.inertia_com + b.mass * (b.com.squaredNorm() * Matrix3::Identity() -
                                                 b.com * b.com.transpose());
  }
  BodyInertia Result() const {
    BodyInertia out;
    out.mass = parts_mass_;
    if (parts_mass_ <= 0.0) {
      out.inertia_com = inertia_origin_;
      return out;
    }
    out.com = first_moment_ / parts_mass_;
    out.inertia_com = inertia_origin_ - parts_mass_ * (out.com.squaredNorm() * Matrix3::Identity() -
                                                      out.com * out.com.transpose());
    out.inertia_com = 0.5 * (out.inertia_com + out.inertia_com.transpose());
    return out;
  }

 private:
  double parts_mass_ = 0.0;
  Vector3 first_moment_ = Vector3::Zero();
  Matrix3 inertia_origin_ = Matrix3::Zero();
};

/// Empty if `I` is a physically valid rotational inertia about a COM (symmetric, positive
/// definite, principal moments satisfy the triangle inequality), else a description of the problem.
std::string InertiaProblem(const Matrix3& I);

/// Pose from URDF-style xyz + rpy (fixed-axis roll about x, then pitch about y, then yaw about z:
/// R = Rz(yaw) Ry(pitch) Rx(roll)).
Isometry3 PoseFromXyzRpy(const Vector3& xyz, const Vector3& rpy);

}  // namespace orbitank::detail
