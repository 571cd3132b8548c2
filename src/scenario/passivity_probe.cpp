#include "passivity_probe.hpp"

namespace orbitank {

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
  s.reference_power = ts.task_wrench.dot(V_D);
  const Model& model = plant.model();
  const int n = model.njoints;
  const auto dq = plant.state().v.segment(model.joint_v_offset(), n);
  // The drives as the torque loop (11) shapes them: B_theta on the motor, the rest is a port.
  s.drive_energy = E.kinetic_motors + E.spring_potential - 0.5 * dq.dot(b_theta_.cwiseProduct(dq));
  if (ts.desired_torque != nullptr && ts.desired_torque->size() == n)
    s.drive_port_power = (plant.joint_torque() - *ts.desired_torque).dot(dq);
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
    s.base_reaction_power = -ts.task_wrench.dot(V_base);
  }
  return s;
}

}  // namespace orbitank
