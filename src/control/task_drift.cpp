// TCP drift acceleration x_dd0 at zero joint torque and the operational-space Coriolis term
// Phi = -Lambda x_dd0 of (20)/(26)/(27)/(36); derivation in task_drift.hpp and docs/controllers.md.
#include "orbitank/control/task_drift.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {
namespace {

Model GravityFree(const Model& model) {
  Model m = model;
  m.gravity.setZero();
  return m;
}

}  // namespace

TaskDrift::TaskDrift(const Model& model, int frame, ConstRefVectorX shaped_motor_inertia,
                     CartesianLaw law)
    : model_(GravityFree(model)),
      frame_(frame),
      n_(model.njoints),
      law_(law),
      law_model_(MakeCartesianLaw(law, model)),
      held_(law_model_->held_dofs()),
      data_(model_),
      b_theta_(shaped_motor_inertia) {
  ORBITANK_THROW_UNLESS(frame >= 0 && frame < static_cast<int>(model.frames.size()),
                        "task drift: TCP frame index ", frame, " out of range (model '", model.name,
                        "' has ", model.frames.size(), " frames)");
  ORBITANK_THROW_UNLESS(shaped_motor_inertia.size() == n_,
                        "task drift: shaped motor inertia has size ", shaped_motor_inertia.size(),
                        ", expected ", n_, " (model '", model.name, "')");
  ORBITANK_THROW_UNLESS(shaped_motor_inertia.allFinite() && shaped_motor_inertia.minCoeff() >= 0.0,
                        "task drift: shaped motor inertia must be finite and >= 0 (model '",
                        model.name, "')");
  const int nv = model_.nv;
  const int nm = nv - held_;  // size of the inertia that is inverted
  v_eff_.setZero(nv);
  J_.setZero(6, nv);
  M_eff_ = MatrixX::Identity(nm, nm);
  llt_.compute(M_eff_);
  rhs_.setZero(nm);
  tmp_n_.setZero(n_);
  vdot0_.setZero(nv);
}

const Vector6& TaskDrift::Compute(ConstRefVectorX q, ConstRefVectorX v) {
  Crba(model_, data_, q);
  return Finish(q, v, data_.M);
}

const Vector6& TaskDrift::Compute(ConstRefVectorX q, ConstRefVectorX v, const MatrixX& M_s) {
  return Finish(q, v, M_s);
}

Vector6 TaskDrift::BiasAndJdotV(Data& data, ConstRefVectorX v) {
  // P.4 (29): x_b const, base twist and acceleration zero -> the arm on a held base.
  v_eff_ = v;
  v_eff_.head(held_).setZero();
  // C_s(q, v) v of (16), gravity left out, at the placements of the caller's last kinematics
  // pass; this pass also leaves the body twists that J_dot v (18) needs (frame axes -> world).
  VelocityProductsAtLastPose(model_, data, v_eff_);
  const Vector6 local = FrameJdotV(model_, data, frame_, ReferenceFrame::kLocal);
  const Matrix3& R_WF = data.X_WF[static_cast<std::size_t>(frame_)].linear();
  Vector6 out;
  out.head<3>().noalias() = R_WF * local.head<3>();
  out.tail<3>().noalias() = R_WF * local.tail<3>();
  return out;
}

const Vector6& TaskDrift::Finish(ConstRefVectorX q, ConstRefVectorX v, const MatrixX& M_s) {
  ForwardKinematics(model_, data_, q);
  FrameJacobian(model_, data_, frame_, ReferenceFrame::kWorld, J_);
  const Vector6 jdot_v = BiasAndJdotV(data_, v);
  const VectorX& b = data_.nle;
  // M' = M_s + diag(0_6, B_theta) (22), or M + B_theta under P.4 (30): the rows the law does
  // not hold.
  const int nm = model_.nv - held_;
  M_eff_ = M_s.bottomRightCorner(nm, nm);
  M_eff_.diagonal().tail(n_) += b_theta_;
  rhs_ = -b.tail(nm);
  llt_.compute(M_eff_);
  ok_ = llt_.info() == Eigen::Success;
  if (ok_) {
    // v_dot0 = -(M')^-1 C v: the acceleration at tau = 0 (held base rows zero).
    llt_.solveInPlace(rhs_);
    vdot0_.head(held_).setZero();
    vdot0_.tail(nm) = rhs_;
    // (18) at tau = 0; under P.4 x_dd0 = J_dot q_dot - J M^-1 C q_dot (20).
    xdd0_.noalias() = J_.rightCols(nm) * vdot0_.tail(nm);
    xdd0_ += jdot_v;
    ok_ = xdd0_.allFinite();
  }
  if (!ok_) {
    xdd0_.setZero();
    vdot0_.setZero();
  }
  return xdd0_;
}

const Vector6& TaskDrift::Compute(Data& data, ConstRefVectorX v, const Matrix6X& J_full,
                                  const Matrix6X& JMinv) {
  // C_s v and J_dot v on the caller's Data at its last pose (no second placement pass).
  const Vector6 jdot_v = BiasAndJdotV(data, v);
  const VectorX& b = data.nle;
  law_model_->BiasDrift(data, b, J_full, JMinv, tmp_n_, xdd0_);  // (27) or (20)
  xdd0_ += jdot_v;
  ok_ = xdd0_.allFinite();
  vdot0_.setZero();  // not formed on this path
  if (!ok_) xdd0_.setZero();
  return xdd0_;
}

}  // namespace orbitank
