#include "passivity_probe.hpp"

namespace orbitank {

PassivitySample PassivityProbe::Sample(double t, bool impedance, bool tank,
                                       const CascadeDiagnostics& d, const Plant& plant,
                                       const Vector6& V_D, double ctrl_storage,
                                       double ctrl_port_power, bool reference_jump) const {
  PassivitySample s;
  s.t = t;
  s.impedance = impedance;
  s.ctrl_storage = ctrl_storage;
  s.ctrl_port_power = ctrl_port_power;
  s.reference_jump = reference_jump;
  const EnergyLedger& E = plant.energy();
  s.plant_energy = E.Total();
  s.plant_port_work = E.external_work + E.base_control_work;
  s.ledger_residual = E.Residual();
  if (!impedance) return s;
  // The virtual spring: K_c_const of (38) with the tank (its variable part is paid from T),
  // the applied K_c(q) of (31) without.
  s.virtual_spring = tank ? d.V1_potential : 0.5 * d.e_x.dot(d.K_c * d.e_x);
  s.tank_energy = tank ? d.tank_energy : 0.0;
  s.reference_power = d.F_c.dot(V_D);
  const Model& model = plant.model();
  const int n = model.njoints;
  const auto dq = plant.state().v.segment(model.joint_v_offset(), n);
  // The drives as the torque loop (11) shapes them: B_theta on the motor, the rest is a port.
  s.drive_energy = E.kinetic_motors + E.spring_potential - 0.5 * dq.dot(b_theta_.cwiseProduct(dq));
  if (d.tau_d.size() == n) s.drive_port_power = (plant.joint_torque() - d.tau_d).dot(dq);
  // (11) makes the motor B_theta theta_dd + tau + D_s tau_dot = tau_d: the link receives
  // -D_s tau_dot, which the rigid model behind V1 does not contain (docs/controllers.md).
  s.torque_loop_power = -dq.dot(d_s_k_.cwiseProduct(plant.state().dtheta - dq));
  if (model.floating()) {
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
    s.base_reaction_power = -d.F_c.dot(V_base);
  }
  return s;
}

}  // namespace orbitank
