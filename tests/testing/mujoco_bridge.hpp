#pragma once
// Test/benchmark bridge to MuJoCo 2.2.2 (an independent rigid-body engine): turns an orbitank
// Model into MJCF (free joint for a floating base, hinge/slide joints, principal-axis inertials,
// a site per named frame, no contacts/damping/armature/limits), loads it, and maps states and
// results between the two conventions:
//   ours:   q = [p_WB, quat x y z w, joints],  v = [v_B in B, omega_B in B, qdot]
//   MuJoCo: qpos = [p_WB, quat w x y z, joints], qvel = [pdot_WB in W, omega_B in B, qdot]
// so v_mj = T v with T = blockdiag(R_WB, 1, 1) and  dT/dt v = [R_WB (omega_B x v_B); 0; 0].
// Only available when built with ORBITANK_HAVE_MUJOCO.
#ifdef ORBITANK_HAVE_MUJOCO
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank::testing {

/// MJCF text of `model` (bodies named b<i>, joints j<i>, sites named after the frames).
std::string ToMjcf(const Model& model);

class MujocoBridge {
 public:
  /// Loads ToMjcf(model) through a temporary file; throws std::runtime_error on failure.
  explicit MujocoBridge(const Model& model);
  ~MujocoBridge();
  MujocoBridge(const MujocoBridge&) = delete;
  MujocoBridge& operator=(const MujocoBridge&) = delete;

  mjModel* m() const { return m_; }
  mjData* d() const { return d_; }
  int site(int frame) const { return sites_[static_cast<std::size_t>(frame)]; }

  /// Writes our (q, v) into qpos/qvel (and remembers them for the conversions below).
  void SetState(const VectorX& q, const VectorX& v);
  /// M_s in our coordinates: T^T M_mj T (runs mj_kinematics, mj_comPos, mj_crb).
  MatrixX MassMatrix();
  /// C v + g in our coordinates: T^T (qfrc_bias + M_mj Tdot v) (runs mj_forward's position/velocity stages).
  VectorX Bias();
  /// 6 x nv world Jacobian [linear; angular] of a frame in our coordinates: J_mj T.
  Matrix6X FrameJacobian(int frame);
  /// Our generalized acceleration for our generalized force tau (mj_forward with qfrc_applied).
  VectorX ForwardDynamics(const VectorX& tau);

  /// Our dof index -> MuJoCo dof index.
  const std::vector<int>& dof_map() const { return dof_map_; }
  /// v_mj = T v (dense, in MuJoCo dof order for rows, ours for columns).
  MatrixX VelocityMap() const;

 private:
  const Model& model_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<int> dof_map_;
  std::vector<int> qpos_map_;  ///< our joint q index -> qpos index
  std::vector<int> sites_;
  VectorX q_;
  VectorX v_;
};

}  // namespace orbitank::testing
#endif
