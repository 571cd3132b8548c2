#include "passivity_probe.hpp"

#include <cstdint>
#include <vector>

namespace orbitank {

namespace {

/// Bit j set: joint j's drive is limp in the plant's last step (an active limp fault: u_j = 0),
/// so the torque loop (11) does not act there - neither its shaping storage nor its port.
std::uint64_t LimpDrives(const Plant& plant, int n) {
  std::uint64_t limp = 0;
  const FaultMask active = plant.active_faults();
  const std::vector<Fault>& faults = plant.faults();
  for (std::size_t i = 0; i < faults.size(); ++i) {
    if (faults[i].kind != FaultKind::kLimp || !(active & (FaultMask{1} << i))) continue;
    const int j = faults[i].joint;
    limp |= j == 0 ? ~std::uint64_t{0} : std::uint64_t{1} << (j - 1);
  }
  return n >= 64 ? limp : limp & ((std::uint64_t{1} << n) - 1);
}

}  // namespace

void PassivityProbe::LoopStorageAndPower(const Plant& plant, PassivitySample* s) const {
  const Model& model = plant.model();
  const int n = model.njoints;
  const auto dq = plant.state().v.segment(model.joint_v_offset(), n);
  const auto& dth = plant.state().dtheta;
  // (11) shapes the motor to B_theta theta_dd + tau + D_s tau_dot = tau_d: the loop itself
  // supplies the kinetic energy 1/2 dtheta^T (B - B_theta) dtheta, so it is a (negative)
  // storage of the controller, not generation (docs/interpretation.md, "True energy book").
  s->torque_loop_storage =
      -(plant.energy().kinetic_motors - 0.5 * dth.dot(b_theta_.cwiseProduct(dth)));
  // The link receives -D_s tau_dot, which the rigid model behind V1 does not contain
  // (docs/controllers.md).
  const auto tau_dot_k = dth - dq;  // K^-1 tau_dot
  s->torque_loop_power = -dq.dot(d_s_k_.cwiseProduct(tau_dot_k));
  // A limp drive has neither: the loop does not act on it.
  const std::uint64_t limp = LimpDrives(plant, n);
  for (int j = 0; limp && j < n; ++j) {
    if (!(limp & (std::uint64_t{1} << j))) continue;
    s->torque_loop_storage += 0.5 * (b_[j] - b_theta_[j]) * dth[j] * dth[j];
    s->torque_loop_power += dq[j] * d_s_k_[j] * tau_dot_k[j];
  }
}

PassivitySample PassivityProbe::Sample(double t, const TelemetrySample& ts, const Plant& plant,
                                       const Vector6& V_D, double ctrl_port_power,
                                       bool reference_jump) const {
  PassivitySample s;
  s.t = t;
  s.impedance = ts.has_storage;
  s.ctrl_storage = ts.has_storage ? ts.storage : 0.0;
  s.ctrl_port_power = ctrl_port_power;
  s.reference_jump = reference_jump;
  const EnergyLedger& E = plant.energy();
  s.plant_energy = E.Total();
  s.plant_port_work = E.external_work + E.base_control_work;
  s.ledger_residual = E.Residual();
  if (!ts.has_storage) return s;
  s.virtual_spring = ts.spring_energy;
  s.tank_energy = ts.has_tank ? ts.tank_energy : 0.0;
  const Model& model = plant.model();
  const int n = model.njoints;
  const auto& dth = plant.state().dtheta;
  if (ts.law_active) {
    s.reference_power = ts.task_wrench.dot(V_D);
    // The loop (11) shapes B to B_theta and adds -D_s tau_dot only while it runs: not in a
    // safe hold (u = -d theta_dot), not on a limp drive (u_j = 0).
    LoopStorageAndPower(plant, &s);
  }
  if (gravity_.active()) {
    // The gravity compensation g(q_hat) (q_hat = theta - K^-1 tau = q) stores
    // -U_g(q) - tau^T K^-1 g + 1/2 g^T K^-1 g: with the plant's U_g and joint springs the arm
    // then stores 1/2 (tau - g)^T K^-1 (tau - g) (docs/interpretation.md, "True energy book").
    gravity_.Update(plant.state().q);
    const VectorX& g = gravity_.torque();
    const auto dtheta_q = plant.state().theta - plant.state().q.segment(model.joint_q_offset(), n);
    const double U_g = -plant.data().mass_total * model.gravity.dot(plant.data().com_W);
    s.gravity_storage = -U_g - dtheta_q.dot(g) + 0.5 * g.dot(k_inv_.cwiseProduct(g));
  }
  if (base_port_ && ts.law_active) {
    // Twist the base motion alone gives the TCP (world axes): the anchor of the virtual spring
    // moves with the base, which the fixed-base law (36) (P.4) leaves out.
    const Isometry3& X_B = plant.data().X_WB[0];
    const Matrix3& R = X_B.linear();
    const Vector3 w = R * plant.state().v.segment<3>(3);
    const Vector3 r = plant.data().X_WF[static_cast<std::size_t>(model.tcp_frame)].translation() -
                      X_B.translation();
    Vector6 V_base;
    V_base.head<3>() = R * plant.state().v.head<3>() + w.cross(r);
    V_base.tail<3>() = w;
    s.base_reaction_power = -ts.task_wrench.dot(V_base);
    s.feedforward_base_power = -ts.feedforward_wrench.dot(V_base);
  }
  // The null-space torque N tau_n of (13a) works on the motors; its posture spring is no
  // storage through the projector N, so its work is a port (passivity_margin.hpp).
  if (ts.nullspace_torque && ts.law_active) s.nullspace_power = ts.nullspace_torque->dot(dth);
  return s;
}

}  // namespace orbitank
