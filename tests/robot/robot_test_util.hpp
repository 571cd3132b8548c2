#pragma once
// Test-only helpers for the robot tests: an independent forward-kinematics chain product over
// the Model's X_PJ / axis data (no dependency on the dynamics module), and error-message checks.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "orbitank/common/error.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank::testing_util {

/// Pose of body i in the base frame for joint positions qj (size njoints).
inline Isometry3 BodyPoseInBase(const Model& m, const VectorX& qj, int body) {
  std::vector<Isometry3> X(m.nbodies, Isometry3::Identity());
  for (int i = 1; i <= body; ++i) {
    Isometry3 Xj = Isometry3::Identity();
    const double q = qj[i - 1];
    if (m.joint_type[i] == JointType::kRevolute) {
      Xj.linear() = Eigen::AngleAxisd(q, m.axis[i]).toRotationMatrix();
    } else {
      Xj.translation() = q * m.axis[i];
    }
    X[i] = X[m.parent[i]] * m.X_PJ[i] * Xj;
  }
  return X[body];
}

inline Isometry3 FramePoseInBase(const Model& m, const VectorX& qj, int frame) {
  return BodyPoseInBase(m, qj, m.frames[frame].body) * m.frames[frame].X_BF;
}

}  // namespace orbitank::testing_util
