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
      locked_base_(model.floating() && law == CartesianLaw::kFixedBaseP4_36),
      data_(model_),
      b_theta_(shaped_motor_inertia) {
  ORBITANK_THROW_UNLESS(frame >= 0 && frame < static_cast<int>(model.frames.size()),
                        "task drift: TCP frame index ", frame, " out of range (model '", model.name,
                        "' has ", model.frames.size(), " frames)");
  ORBITANK_THROW_UNLESS(shaped_motor_inertia.size() == n_, "task drift: shaped motor inertia has size ",
                        shaped_motor_inertia.size(), ", expected ", n_, " (model '", model.name, "')");
  ORBITANK_THROW_UNLESS(shaped_motor_inertia.allFinite() && shaped_motor_inertia.minCoeff() >= 0.0,
                        "task drift: shaped motor inertia must be finite and >= 0 (model '",
                        model.name, "')");
  const int nv = model_.nv;
  const int nm = locked_base_ ? n_ : nv;  // size of the inertia that is inverted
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
  if (locked_base_) v_eff_.head<6>().setZero();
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
  // M' = M_s + diag(0_6, B_theta) (22), or M + B_theta under P.4 (30).
  if (locked_base_) {
    M_eff_ = M_s.bottomRightCorner(n_, n_);
    M_eff_.diagonal() += b_theta_;
    rhs_ = -b.tail(n_);
  } else {
    M_eff_ = M_s;
    M_eff_.diagonal().tail(n_) += b_theta_;
    rhs_ = -b;
  }
  llt_.compute(M_eff_);
  ok_ = llt_.info() == Eigen::Success;
  if (ok_) {
    // v_dot0 = -(M')^-1 C v: the acceleration at tau = 0.
    llt_.solveInPlace(rhs_);
    if (locked_base_) {
      vdot0_.head<6>().setZero();
      vdot0_.tail(n_) = rhs_;
      // x_dd0 = J_m q_dd0 + J_dot q_dot (P.4: x_dd0 = J_dot q_dot - J M^-1 C q_dot, (20))
      xdd0_.noalias() = J_.rightCols(n_) * vdot0_.tail(n_);
    } else {
      vdot0_ = rhs_;
      xdd0_.noalias() = J_ * vdot0_;  // (18) at tau = 0
    }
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
  if (model_.floating() && !locked_base_) {
    // Block inverse of M' = [M_b M_c; M_c^T M + B_theta] (22):
    // J (M')^-1 = [J_b M_b^-1 - J_gen M_sigma^-1 M_c^T M_b^-1,  J_gen M_sigma^-1].
    Vector6 y = b.head<6>();
    data.llt_Mb.solveInPlace(y);                              // M_b^-1 b_b
    tmp_n_ = b.tail(n_);
    tmp_n_.noalias() -= data.Mbinv_Mc.transpose() * b.head<6>();  // b_m - M_c^T M_b^-1 b_b
    xdd0_.noalias() = -(J_full.leftCols<6>() * y);
    xdd0_.noalias() -= JMinv * tmp_n_;
  } else {
    // Held or fixed base: x_dd0 = -J_m (M + B_theta)^-1 C q_dot + J_dot q_dot (20)
    xdd0_.noalias() = -(JMinv * b.tail(n_));
  }
  xdd0_ += jdot_v;
  ok_ = xdd0_.allFinite();
  vdot0_.setZero();  // not formed on this path
  if (!ok_) xdd0_.setZero();
  return xdd0_;
}

}  // namespace orbitank
