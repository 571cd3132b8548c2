#include "orbitank/model/data.hpp"

#include "orbitank/spatial/joint_placement.hpp"

namespace orbitank {

Data::Data(const Model& model)
    : X_WB(static_cast<std::size_t>(model.nbodies), Isometry3::Identity()),
      X_WF(model.frames.size(), Isometry3::Identity()),
      V_B(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      M(MatrixX::Zero(model.nv, model.nv)),
      nle(VectorX::Zero(model.nv)),
      tau(VectorX::Zero(model.nv)),
      ddq(VectorX::Zero(model.nv)),
      M_sigma(MatrixX::Zero(model.njoints, model.njoints)),
      J_gen(Matrix6X::Zero(6, model.njoints)),
      body_inertia(static_cast<std::size_t>(model.nbodies)),
      X_PJ(static_cast<std::size_t>(model.nbodies)),
      axis_kind(static_cast<std::size_t>(model.nbodies), -1),
      dof_parent(static_cast<std::size_t>(model.nv), -1),
      X_PB(static_cast<std::size_t>(model.nbodies)),
      X_W(static_cast<std::size_t>(model.nbodies)),
      J_scratch(Matrix6X::Zero(6, model.nv)),
      A_B(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      F_B(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      I_C(static_cast<std::size_t>(model.nbodies)),
      U_tmp(static_cast<std::size_t>(model.nbodies), Matrix6::Zero()),
      aba_U(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      aba_Dinv(VectorX::Zero(model.nv)),
      aba_u(VectorX::Zero(model.nv)),
      S(static_cast<std::size_t>(model.nbodies), Vector6::Zero()),
      v_last(VectorX::Zero(model.nv)),
      tmp_nv(VectorX::Zero(model.nv)),
      tmp_nvnv(MatrixX::Zero(model.nv, model.nv)),
      Mbinv_Mc(Matrix6X::Zero(6, model.njoints)),
      Y_n6(MatrixX::Zero(model.njoints, 6)),
      llt_Mb(6),
      llt_sigma(model.njoints),
      ldlt_lambda(6) {
  RefreshModelConstants(model);
}

void Data::RefreshModelConstants(const Model& model) {
  const int nb = model.nbodies;
  for (int i = 0; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    body_inertia[k] = spatial::Inertia::FromBody(model.inertia[k]);
    if (i == 0) continue;
    X_PJ[k] = Pose::FromIsometry(model.X_PJ[k]);
    axis_kind[k] = spatial::ClassifyAxis(model.axis[k]);
    S[k].setZero();
    if (model.joint_type[k] == JointType::kRevolute) {
      S[k].tail<3>() = model.axis[k];
    } else {
      S[k].head<3>() = model.axis[k];
    }
  }
  // dof tree: the 6 base dofs form a chain; a joint's parent dof is the last dof of its parent body.
  const int off = model.joint_v_offset();
  for (int d = 0; d < off; ++d) dof_parent[static_cast<std::size_t>(d)] = d - 1;
  for (int i = 1; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.parent[k];
    int pd = -1;
    if (p > 0) {
      pd = model.idx_v[static_cast<std::size_t>(p)];
    } else if (p == 0) {
      pd = off - 1;  // -1 for a fixed base
    }
    dof_parent[static_cast<std::size_t>(model.idx_v[k])] = pd;
  }
}

}  // namespace orbitank
