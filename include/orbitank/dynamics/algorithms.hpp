// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Public API of the rigid-body algorithms (Featherstone-style, on a Model/Data pair).
// Inputs come first, results are written into Data and returned by const reference.
// None of these allocates or throws once the Data exists; sizes are checked only by assert.
// Each algorithm lives in its own file under src/dynamics/ (kinematics.cpp, jacobian.cpp,
// crba.cpp, rnea.cpp, forward_dynamics.cpp, aba.cpp, momentum.cpp, reduced_dynamics.cpp, configuration.cpp).
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

/// Where a frame Jacobian's rows are expressed.
enum class ReferenceFrame {
  kWorld,   ///< [linear velocity of the frame origin; angular velocity], both in world axes
  kLocal    ///< the same two vectors, expressed in the frame's own axes
};

/// Poses of all bodies and frames: fills data.X_WB and data.X_WF.
void ForwardKinematics(const Model& model, Data& data, ConstRefVectorX q);
/// Poses and body velocities: fills X_WB, X_WF and V_B.
void ForwardKinematics(const Model& model, Data& data, ConstRefVectorX q, ConstRefVectorX v);

/// 6 x nv Jacobian of a named frame (rows [linear; angular]) at the pose of the last
/// ForwardKinematics call; J must be 6 x nv.
void FrameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                   RefMatrix6X J);

/// Jdot * v of a named frame: the frame's classical acceleration [p_dd; omega_d] for zero
/// generalized acceleration, at the state of the last ForwardKinematics(q, v) call.
Vector6 FrameJdotV(const Model& model, Data& data, int frame, ReferenceFrame rf);

/// Joint-space mass matrix M_s (4) by the composite-rigid-body algorithm -> data.M.
const MatrixX& Crba(const Model& model, Data& data, ConstRefVectorX q);

/// C_s(q, v) v + g(q) by RNEA with zero acceleration -> data.nle.
const VectorX& NonLinearEffects(const Model& model, Data& data, ConstRefVectorX q,
                                ConstRefVectorX v);
/// The velocity-product part C(q, v) v of the bias, without gravity, at the q of the last
/// ForwardKinematics / placement pass on `data` (precondition: that pass was at the wanted q):
/// no joint transforms are recomputed. -> data.nle; leaves the body twists for FrameJdotV.
const VectorX& VelocityProductsAtLastPose(const Model& model, Data& data, ConstRefVectorX v);

/// Inverse dynamics M a + C v + g -> data.tau.
const VectorX& Rnea(const Model& model, Data& data, ConstRefVectorX q, ConstRefVectorX v,
                    ConstRefVectorX a);

/// Forward dynamics: the acceleration for generalized force tau (nv; zero on the free-floating
/// base coordinates unless a base wrench acts) -> data.ddq. Uses the articulated-body
/// algorithm (ForwardDynamicsAba), measured faster than ForwardDynamicsCrba for nv = 13.
const VectorX& ForwardDynamics(const Model& model, Data& data, ConstRefVectorX q,
                               ConstRefVectorX v, ConstRefVectorX tau);

/// Forward dynamics by the articulated-body algorithm -> data.ddq (what ForwardDynamics runs).
const VectorX& ForwardDynamicsAba(const Model& model, Data& data, ConstRefVectorX q,
                                  ConstRefVectorX v, ConstRefVectorX tau);
/// The same by CRBA + RNEA + tree-sparse L^T D L solve -> data.ddq; also leaves data.M and
/// data.nle at this state (docs/benchmarks.md compares the two).
const VectorX& ForwardDynamicsCrba(const Model& model, Data& data, ConstRefVectorX q,
                                   ConstRefVectorX v, ConstRefVectorX tau);

/// Total momentum and kinetic energy -> data.h_W, data.com_W, data.mass_total, data.kinetic_energy.
void ComputeMomentumAndEnergy(const Model& model, Data& data, ConstRefVectorX q, ConstRefVectorX v);

/// Floating base only, zero momentum: M_sigma, the generalized Jacobian of `frame`
/// (world-aligned, ReferenceFrame::kWorld) and Lambda_sigma, eqs. (21)-(24), from the current
/// data.M (call Crba first) and the pose of the last ForwardKinematics. `extra_joint_inertia`
/// (size n, may be empty) is added to the diagonal of M before the reduction, which is how the
/// shaped motor inertia (I + K_T)^-1 B of eq. (13)/(22) enters. compute_lambda = false skips
/// (24) (for callers that invert J_gen M_sigma^-1 J_gen^T themselves, e.g. with a floor).
void ComputeReducedDynamics(const Model& model, Data& data, int frame,
                            ConstRefVectorX extra_joint_inertia, bool compute_lambda = true);
/// The same with the frame's world-aligned Jacobian (6 x nv) already computed by the caller.
void ComputeReducedDynamics(const Model& model, Data& data, const Matrix6X& J_world,
                            ConstRefVectorX extra_joint_inertia, bool compute_lambda = true);

// --- configuration space (a Lie group for the floating base) ---------------------------------

/// q_out = q (+) dv: the base moves along the exponential map of its body twist dv[0:6]
/// (quaternion stays unit norm), joints add. q_out may alias q.
void Integrate(const Model& model, ConstRefVectorX q, ConstRefVectorX dv, RefVectorX q_out);
/// dv = q1 (-) q0, the inverse of Integrate: Integrate(q0, Difference(q0, q1)) == q1.
void Difference(const Model& model, ConstRefVectorX q0, ConstRefVectorX q1, RefVectorX dv);
/// Re-normalizes the base quaternion of q in place.
void NormalizeConfiguration(const Model& model, RefVectorX q);

}  // namespace orbitank
