#include "inertia_math.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank::detail {

std::string InertiaProblem(const Matrix3& I) {
  if (!I.allFinite()) return "inertia has non-finite entries";
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if (!(I - I.transpose()).isZero(1e-9 * scale)) return "inertia matrix is not symmetric";
  Eigen::SelfAdjointEigenSolver<Matrix3> es(0.5 * (I + I.transpose()), Eigen::EigenvaluesOnly);
  const Vector3 l = es.eigenvalues();  // ascending
  if (!(l[0] > 0.0)) {
    return Concat("inertia is not positive definite (principal moments ", l[0], ", ", l[1], ", ",
                  l[2], " kg m^2)");
  }
  // Triangle inequality of principal moments: the largest may not exceed the sum of the others.
  if (l[2] > (l[0] + l[1]) * (1.0 + 1e-9)) {
    return Concat("principal moments ", l[0], ", ", l[1], ", ", l[2],
                  " kg m^2 violate the triangle inequality (no real mass distribution has them)");
  }
  return {};
}

Isometry3 PoseFromXyzRpy(const Vector3& xyz, const Vector3& rpy) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy[2], Vector3::UnitZ()) *
                Eigen::AngleAxisd(rpy[1], Vector3::UnitY()) *
                Eigen::AngleAxisd(rpy[0], Vector3::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

}  // namespace orbitank::detail
