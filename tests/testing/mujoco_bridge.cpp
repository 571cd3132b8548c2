#include "testing/mujoco_bridge.hpp"

#ifdef ORBITANK_HAVE_MUJOCO
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace orbitank::testing {
namespace {

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::string Vec(const Vector3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }
std::string QuatWxyz(const Matrix3& R) {
  Quaternion q(R);
  q.normalize();
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

/// <inertial> with the principal axes computed here (Eigen, accurate to rounding) so that
/// MuJoCo does not need to diagonalize a full inertia itself.
std::string Inertial(const BodyInertia& b) {
  Eigen::SelfAdjointEigenSolver<Matrix3> eig(b.inertia_com);
  Matrix3 V = eig.eigenvectors();
  if (V.determinant() < 0.0) V.col(2) = -V.col(2);
  const Vector3 d = eig.eigenvalues();
  return "<inertial pos=\"" + Vec(b.com) + "\" quat=\"" + QuatWxyz(V) + "\" mass=\"" + Num(b.mass) +
         "\" diaginertia=\"" + Vec(d) + "\"/>";
}

}  // namespace

std::string ToMjcf(const Model& model) {
  std::ostringstream x;
  x << "<mujoco model=\"" << model.name << "\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" boundinertia=\"0\" "
       "settotalmass=\"-1\" balanceinertia=\"false\" autolimits=\"false\"/>\n"
    << "  <option timestep=\"0.001\" gravity=\"" << Vec(model.gravity) << "\">\n"
    << "    <flag contact=\"disable\" constraint=\"disable\" limit=\"disable\" equality=\"disable\" "
       "frictionloss=\"disable\" passive=\"disable\" actuation=\"disable\" sensor=\"disable\"/>\n"
    << "  </option>\n"
    << "  <default><joint damping=\"0\" armature=\"0\" frictionloss=\"0\" stiffness=\"0\" limited=\"false\"/></default>\n"
    << "  <worldbody>\n";
  const int nb = model.nbodies;
  std::vector<std::vector<int>> children(static_cast<std::size_t>(nb));
  for (int i = 1; i < nb; ++i) children[static_cast<std::size_t>(model.parent[static_cast<std::size_t>(i)])].push_back(i);
  std::function<void(int, int)> emit = [&](int i, int depth) {
    const auto k = static_cast<std::size_t>(i);
    const std::string ind(static_cast<std::size_t>(2 * depth + 4), ' ');
    Isometry3 X = Isometry3::Identity();
    if (i == 0) {
      if (!model.floating()) X = model.X_W_base;
    } else {
      X = model.X_PJ[k];
    }
    x << ind << "<body name=\"b" << i << "\" pos=\"" << Vec(X.translation()) << "\" quat=\""
      << QuatWxyz(X.linear()) << "\">\n";
    if (i == 0) {
      if (model.floating()) x << ind << "  <freejoint name=\"root\"/>\n";
    } else {
      x << ind << "  <joint name=\"j" << i << "\" type=\""
        << (model.joint_type[k] == JointType::kRevolute ? "hinge" : "slide") << "\" pos=\"0 0 0\" axis=\""
        << Vec(model.axis[k]) << "\"/>\n";
    }
    x << ind << "  " << Inertial(model.inertia[k]) << "\n";
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
      const Frame& fr = model.frames[f];
      if (fr.body != i) continue;
      x << ind << "  <site name=\"f" << f << "\" pos=\"" << Vec(fr.X_BF.translation()) << "\" quat=\""
        << QuatWxyz(fr.X_BF.linear()) << "\"/>\n";
    }
    for (int c : children[k]) emit(c, depth + 1);
    x << ind << "</body>\n";
  };
  emit(0, 0);
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

MujocoBridge::MujocoBridge(const Model& model) : model_(model) {
  const std::string xml = ToMjcf(model);
  char path[] = "/tmp/orbitank_mjcf_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  {
    std::ofstream out(path);
    out << xml;
  }
  close(fd);
  char err[1000] = "";
  m_ = mj_loadXML(path, nullptr, err, sizeof err);
  std::remove(path);
  if (m_ == nullptr) throw std::runtime_error(std::string("mj_loadXML: ") + err + "\n" + xml);
  d_ = mj_makeData(m_);
  if (m_->nv != model.nv) throw std::runtime_error("MuJoCo nv differs");
  dof_map_.assign(static_cast<std::size_t>(model.nv), -1);
  qpos_map_.assign(static_cast<std::size_t>(model.nq), -1);
  const int off = model.joint_v_offset();
  for (int d = 0; d < off; ++d) dof_map_[static_cast<std::size_t>(d)] = d;
  for (int i = 1; i < model.nbodies; ++i) {
    std::string name = "j";
    name += std::to_string(i);
    const int jid = mj_name2id(m_, mjOBJ_JOINT, name.c_str());
    if (jid < 0) throw std::runtime_error("joint not found: " + name);
    const auto k = static_cast<std::size_t>(i);
    dof_map_[static_cast<std::size_t>(model.idx_v[k])] = m_->jnt_dofadr[jid];
    qpos_map_[static_cast<std::size_t>(model.idx_q[k])] = m_->jnt_qposadr[jid];
  }
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    std::string name = "f";
    name += std::to_string(f);
    sites_.push_back(mj_name2id(m_, mjOBJ_SITE, name.c_str()));
  }
  q_ = model.Neutral();
  v_ = VectorX::Zero(model.nv);
}

MujocoBridge::~MujocoBridge() {
  if (d_ != nullptr) mj_deleteData(d_);
  if (m_ != nullptr) mj_deleteModel(m_);
}

void MujocoBridge::SetState(const VectorX& q, const VectorX& v) {
  q_ = q;
  v_ = v;
  const int jq = model_.joint_q_offset();
  if (model_.floating()) {
    const Quaternion quat = Eigen::Map<const Quaternion>(q.data() + 3).normalized();
    for (int c = 0; c < 3; ++c) d_->qpos[c] = q[c];
    d_->qpos[3] = quat.w();
    d_->qpos[4] = quat.x();
    d_->qpos[5] = quat.y();
    d_->qpos[6] = quat.z();
    const Vector3 lin = quat.toRotationMatrix() * v.head<3>();
    for (int c = 0; c < 3; ++c) {
      d_->qvel[c] = lin[c];
      d_->qvel[3 + c] = v[3 + c];
    }
  }
  for (int j = 0; j < model_.njoints; ++j) {
    d_->qpos[qpos_map_[static_cast<std::size_t>(jq + j)]] = q[jq + j];
  }
  for (int dof = model_.joint_v_offset(); dof < model_.nv; ++dof) {
    d_->qvel[dof_map_[static_cast<std::size_t>(dof)]] = v[dof];
  }
}

MatrixX MujocoBridge::VelocityMap() const {
  const int nv = model_.nv;
  MatrixX T = MatrixX::Zero(nv, nv);
  for (int c = 0; c < nv; ++c) T(dof_map_[static_cast<std::size_t>(c)], c) = 1.0;
  if (model_.floating()) {
    const Matrix3 R = Eigen::Map<const Quaternion>(q_.data() + 3).normalized().toRotationMatrix();
    T.topLeftCorner<3, 3>() = R;
  }
  return T;
}

MatrixX MujocoBridge::MassMatrix() {
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_crb(m_, d_);
  const int nv = model_.nv;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Mmj(nv, nv);
  mj_fullM(m_, Mmj.data(), d_->qM);
  const MatrixX T = VelocityMap();
  return T.transpose() * Mmj * T;
}

VectorX MujocoBridge::Bias() {
  mj_forward(m_, d_);
  const int nv = model_.nv;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Mmj(nv, nv);
  mj_fullM(m_, Mmj.data(), d_->qM);
  const Eigen::Map<const VectorX> bias(d_->qfrc_bias, nv);
  VectorX Tdv = VectorX::Zero(nv);
  if (model_.floating()) {
    const Matrix3 R = Eigen::Map<const Quaternion>(q_.data() + 3).normalized().toRotationMatrix();
    Tdv.head<3>() = R * Vector3(v_.segment<3>(3).cross(v_.head<3>()));
  }
  const MatrixX T = VelocityMap();
  return T.transpose() * (bias + Mmj * Tdv);
}

Matrix6X MujocoBridge::FrameJacobian(int frame) {
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  const int nv = model_.nv;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, nv);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jr(3, nv);
  mj_jacSite(m_, d_, jp.data(), jr.data(), site(frame));
  MatrixX Jmj(6, nv);
  Jmj.topRows<3>() = jp;
  Jmj.bottomRows<3>() = jr;
  return Jmj * VelocityMap();
}

VectorX MujocoBridge::ForwardDynamics(const VectorX& tau) {
  const int nv = model_.nv;
  const MatrixX T = VelocityMap();
  // power: tau . v = tau_mj . v_mj  =>  tau_mj = T^-T tau
  const VectorX tau_mj = T.transpose().fullPivLu().solve(tau);
  for (int i = 0; i < nv; ++i) d_->qfrc_applied[i] = tau_mj[i];
  mj_forward(m_, d_);
  const Eigen::Map<const VectorX> acc(d_->qacc, nv);
  VectorX Tdv = VectorX::Zero(nv);
  if (model_.floating()) {
    const Matrix3 R = Eigen::Map<const Quaternion>(q_.data() + 3).normalized().toRotationMatrix();
    Tdv.head<3>() = R * Vector3(v_.segment<3>(3).cross(v_.head<3>()));
  }
  const VectorX out = T.fullPivLu().solve(acc - Tdv);
  for (int i = 0; i < nv; ++i) d_->qfrc_applied[i] = 0.0;
  return out;
}

}  // namespace orbitank::testing
#endif
