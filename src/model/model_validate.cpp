// Model::Validate: the consistency checks every algorithm relies on (called by the robot loader;
// call it yourself after building a Model by hand).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <set>

#include "orbitank/common/error.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {
namespace {

using detail::Concat;

std::string BodyLabel(const Model& m, int i) {
  const std::string name = i < static_cast<int>(m.body_names.size()) ? m.body_names[i] : "";
  return Concat("body ", i, name.empty() ? "" : Concat(" ('", name, "')"));
}

void CheckSize(const Model& m, std::size_t actual, int expected, const char* field) {
  ORBITANK_THROW_UNLESS(static_cast<int>(actual) == expected, "model '", m.name, "': ", field,
                        " has size ", actual, ", expected ", expected);
}

bool IsRotation(const Matrix3& R) {
  return R.allFinite() && (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
         std::abs(R.determinant() - 1.0) < 1e-9;
}

void CheckInertia(const Model& m, int i) {
  const BodyInertia& b = m.inertia[i];
  const std::string who = Concat("model '", m.name, "': ", BodyLabel(m, i), ": ");
  ORBITANK_THROW_UNLESS(std::isfinite(b.mass) && b.mass > 0.0, who, "mass ", b.mass,
                        " must be > 0");
  ORBITANK_THROW_UNLESS(b.com.allFinite(), who, "centre of mass is not finite");
  const Matrix3& I = b.inertia_com;
  ORBITANK_THROW_UNLESS(I.allFinite(), who, "inertia is not finite");
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  ORBITANK_THROW_UNLESS((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale, who,
                        "inertia is not symmetric");
  Eigen::SelfAdjointEigenSolver<Matrix3> es(I, Eigen::EigenvaluesOnly);
  const Vector3 l = es.eigenvalues();
  ORBITANK_THROW_UNLESS(l[0] > 0.0, who, "inertia is not positive definite (principal moments ",
                        l[0], ", ", l[1], ", ", l[2], ")");
  ORBITANK_THROW_UNLESS(l[2] <= (l[0] + l[1]) * (1.0 + 1e-9), who, "principal moments ", l[0],
                        ", ", l[1], ", ", l[2], " violate the triangle inequality");
}

}  // namespace

void Model::Validate() const {
  const std::string who = Concat("model '", name, "': ");
  ORBITANK_THROW_UNLESS(nbodies >= 1, who, "nbodies = ", nbodies, ", need at least the base");
  ORBITANK_THROW_UNLESS(njoints == nbodies - 1, who, "njoints = ", njoints, " but nbodies = ",
                        nbodies, " (every body but the base has one joint)");
  ORBITANK_THROW_UNLESS(nq == njoints + joint_q_offset() && nv == njoints + joint_v_offset(), who,
                        "nq = ", nq, ", nv = ", nv, " do not match ", njoints, " joints and a ",
                        floating() ? "floating" : "fixed", " base");
  CheckSize(*this, body_names.size(), nbodies, "body_names");
  CheckSize(*this, parent.size(), nbodies, "parent");
  CheckSize(*this, joint_type.size(), nbodies, "joint_type");
  CheckSize(*this, axis.size(), nbodies, "axis");
  CheckSize(*this, X_PJ.size(), nbodies, "X_PJ");
  CheckSize(*this, inertia.size(), nbodies, "inertia");
  CheckSize(*this, idx_q.size(), nbodies, "idx_q");
  CheckSize(*this, idx_v.size(), nbodies, "idx_v");
  CheckSize(*this, joint_names.size(), njoints, "joint_names");
  CheckSize(*this, static_cast<std::size_t>(q_lower.size()), njoints, "q_lower");
  CheckSize(*this, static_cast<std::size_t>(q_upper.size()), njoints, "q_upper");
  CheckSize(*this, static_cast<std::size_t>(velocity_limit.size()), njoints, "velocity_limit");
  CheckSize(*this, static_cast<std::size_t>(effort_limit.size()), njoints, "effort_limit");

  ORBITANK_THROW_UNLESS(parent[0] == -1 && idx_q[0] == -1 && idx_v[0] == -1, who,
                        "body 0 (the base) must have parent -1 and no joint coordinates");
  if (floating()) CheckInertia(*this, 0);
  std::set<std::string> names;
  for (int i = 1; i < nbodies; ++i) {
    const std::string b = Concat(who, BodyLabel(*this, i), ": ");
    ORBITANK_THROW_UNLESS(parent[i] >= 0 && parent[i] < i, b, "parent ", parent[i],
                          " must be in [0, ", i, ") (bodies are ordered parents first)");
    ORBITANK_THROW_UNLESS(idx_q[i] == joint_q_offset() + i - 1 &&
                              idx_v[i] == joint_v_offset() + i - 1,
                          b, "idx_q = ", idx_q[i], ", idx_v = ", idx_v[i], ", expected ",
                          joint_q_offset() + i - 1, " and ", joint_v_offset() + i - 1);
    ORBITANK_THROW_UNLESS(axis[i].allFinite() && std::abs(axis[i].norm() - 1.0) < 1e-9, b,
                          "joint axis (", axis[i].transpose(), ") is not a unit vector");
    ORBITANK_THROW_UNLESS(IsRotation(X_PJ[i].linear()) && X_PJ[i].translation().allFinite(), b,
                          "X_PJ is not a rigid transform (rotation not orthonormal or not finite)");
    CheckInertia(*this, i);
    const int j = i - 1;
    ORBITANK_THROW_UNLESS(!joint_names[j].empty() && names.insert(joint_names[j]).second, b,
                          "joint name '", joint_names[j], "' is empty or not unique");
    ORBITANK_THROW_UNLESS(!std::isnan(q_lower[j]) && !std::isnan(q_upper[j]) &&
                              q_lower[j] <= q_upper[j],
                          b, "position limits [", q_lower[j], ", ", q_upper[j], "] are invalid");
    ORBITANK_THROW_UNLESS(velocity_limit[j] > 0.0 && effort_limit[j] > 0.0, b,
                          "velocity limit ", velocity_limit[j], " and effort limit ",
                          effort_limit[j], " must be > 0");
  }
  ORBITANK_THROW_UNLESS(gravity.allFinite(), who, "gravity is not finite");
  ORBITANK_THROW_UNLESS(IsRotation(X_W_base.linear()) && X_W_base.translation().allFinite(), who,
                        "X_W_base is not a rigid transform");
  std::set<std::string> frame_names;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Frame& fr = frames[f];
    ORBITANK_THROW_UNLESS(!fr.name.empty() && frame_names.insert(fr.name).second, who, "frame ", f,
                          " ('", fr.name, "'): name is empty or not unique");
    ORBITANK_THROW_UNLESS(fr.body >= 0 && fr.body < nbodies, who, "frame '", fr.name,
                          "': body ", fr.body, " does not exist");
    ORBITANK_THROW_UNLESS(IsRotation(fr.X_BF.linear()) && fr.X_BF.translation().allFinite(), who,
                          "frame '", fr.name, "': X_BF is not a rigid transform");
  }
  ORBITANK_THROW_UNLESS(tcp_frame >= -1 && tcp_frame < static_cast<int>(frames.size()), who,
                        "tcp_frame ", tcp_frame, " is not a frame index");
}

}  // namespace orbitank
