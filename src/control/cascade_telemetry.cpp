// ControlCascade's telemetry: the storage of (38) / (31) and the port for the passivity metrics,
// and its log channels (task error, desired torque, tank (32)-(35), wrench, stiffness). Read by
// the runner after Update; the eigenvalues are computed here, for logged rows only, outside the
// real-time control step.
#include <Eigen/Eigenvalues>
#include <bit>
#include <cmath>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/model/joint_units.hpp"

namespace orbitank {

namespace {

const std::vector<std::string> kPose = {"x", "y", "z", "rx", "ry", "rz"};
const std::vector<std::string> kWrench = {"fx", "fy", "fz", "tx", "ty", "tz"};
const std::vector<std::string> kPoseUnits = {"m", "m", "m", "rad", "rad", "rad"};
const std::vector<std::string> kTwistUnits = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"};
const std::vector<std::string> kWrenchUnits = {"N", "N", "N", "Nm", "Nm", "Nm"};

void Put(double** p, double v) { *(*p)++ = v; }

template <class Derived>
void Put(double** p, const Eigen::MatrixBase<Derived>& v, int size) {
  if (v.size() == size)  // not yet sized: the columns keep their values
    for (Eigen::Index i = 0; i < size; ++i) (*p)[i] = v(i);
  *p += size;
}

}  // namespace

std::vector<TelemetryChannel> ControlCascade::Channels() const {
  using G = TelemetryGroup;
  const auto effort = JointUnits(robot_.model, JointQuantity::kEffort);
  std::vector<TelemetryChannel> c = {{"ctrl_e", 6, kPose, G::kTaskError, kPoseUnits},
                                     {"ctrl_edot", 6, kPose, G::kTaskError, kTwistUnits},
                                     {"tau_d", n_, {}, G::kJointTorque, effort},
                                     {"tau_f_hat", n_, {}, G::kJointTorque, effort}};
  for (const auto& [tank, unit] :
       std::vector<std::pair<const char*, const char*>>{{"tank_T", "J"},
                                                        {"tank_inflow", "W"},
                                                        {"tank_outflow", "W"},
                                                        {"tank_gamma", "1"},
                                                        {"tank_sigma", "1"},
                                                        {"tank_E_in", "J"},
                                                        {"tank_E_out", "J"},
                                                        {"tank_deficit", "J"}})
    c.push_back({tank, 1, {}, G::kTank, {unit}});
  c.push_back({"F_c", 6, kWrench, G::kTaskWrench, kWrenchUnits});
  c.push_back({"V1_kinetic", 1, {}, G::kStorage, {"J"}});
  c.push_back({"V1_potential", 1, {}, G::kStorage, {"J"}});
  // Eigenvalues of the 6x6 K_c, whose blocks are in N/m, N/rad and Nm/rad.
  for (const char* k : {"Kc_eig_min", "Kc_eig_max", "Kc_minus_Kconst_min_eig"})
    c.push_back({k, 1, {}, G::kStiffness, {"N/m or Nm/rad"}});
  // Principal values of the translation and rotation blocks of K_c(q) (7), ascending: the axes
  // of the stiffness ellipsoids (the blocks alone; their coupling is in the 6x6 eigenvalues).
  c.push_back({"Kc_trans", 3, {"1", "2", "3"}, G::kStiffness, {"N/m"}});
  c.push_back({"Kc_rot", 3, {"1", "2", "3"}, G::kStiffness, {"Nm/rad"}});
  // The fault supervisor (docs/controllers.md#supervisor): its state (0 nominal, 1 degraded,
  // 2 safe hold), the failed drives (bit j-1 for joint j) and the readings bridged this tick.
  c.push_back({"supervisor_state", 1, {}, G::kOther, {"1"}});
  c.push_back({"failed_drives", 1, {}, G::kOther, {"bits"}});
  c.push_back({"bridged_readings", 1, {}, G::kOther, {"count"}});
  return c;
}

void ControlCascade::Sample(TelemetrySample* out) const {
  const CascadeDiagnostics& d = diag_;
  const bool impedance = mode_ == ControlMode::kImpedance;
  const bool tank = impedance_->tank_port().enabled();  // a timed event may switch it
  out->has_storage = impedance;
  out->has_tank = impedance && tank;
  out->tank_energy = d.tank_energy;
  // (38) with the tank; (31) with the actual K_c(q) without it.
  out->storage = !impedance ? 0.0 : tank ? d.V1 : d.V1_kinetic + 0.5 * d.e_x.dot(d.K_c * d.e_x);
  out->port_velocity = impedance ? d.e_dot : Vector6::Zero();
  // The virtual spring: K_c_const of (38) with the tank (its variable part is paid from T),
  // the applied K_c(q) of (31) without.
  out->spring_energy = !impedance ? 0.0 : tank ? d.V1_potential : 0.5 * d.e_x.dot(d.K_c * d.e_x);
  out->task_wrench = d.F_c;
  out->feedforward_wrench = d.F_ff;
  out->nullspace_torque = d.tau_null.size() == n_ ? &d.tau_null : nullptr;
  out->desired_torque = d.tau_d.size() == n_ ? &d.tau_d : nullptr;
  out->law_active = !d.safe_hold;
}

void ControlCascade::Log(double* values) const {
  const CascadeDiagnostics& d = diag_;
  double* p = values;
  Put(&p, d.e_x, 6);
  Put(&p, d.e_dot, 6);
  Put(&p, d.tau_d, n_);
  Put(&p, d.tau_f_hat, n_);
  for (double v : {d.tank_energy, d.tank_inflow, d.tank_outflow, d.gamma, d.sigma, d.tank_energy_in,
                   d.tank_energy_out, d.tank_deficit})
    Put(&p, v);
  Put(&p, d.F_c, 6);
  Put(&p, d.V1_kinetic);
  Put(&p, d.V1_potential);
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig_K(d.K_c, Eigen::EigenvaluesOnly);
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig_dK(d.K_c - d.K_c_const, Eigen::EigenvaluesOnly);
  Put(&p, eig_K.eigenvalues()[0]);
  Put(&p, eig_K.eigenvalues()[5]);
  Put(&p, eig_dK.eigenvalues()[0]);
  const Matrix3 K_t = d.K_c.topLeftCorner<3, 3>(), K_r = d.K_c.bottomRightCorner<3, 3>();
  Put(&p, Eigen::SelfAdjointEigenSolver<Matrix3>(K_t, Eigen::EigenvaluesOnly).eigenvalues(), 3);
  Put(&p, Eigen::SelfAdjointEigenSolver<Matrix3>(K_r, Eigen::EigenvaluesOnly).eigenvalues(), 3);
  const FaultSupervisor& sup = supervisor_;
  Put(&p, static_cast<double>(sup.state()));
  double failed = 0.0;
  for (int j = 0; j < n_ && j < 52; ++j) failed += sup.failed()[j] ? std::ldexp(1.0, j) : 0.0;
  Put(&p, failed);
  Put(&p, std::popcount(sup.bridged_joints()) + (sup.navigation_bridged() ? 1 : 0));
}

void ControlCascade::FillTankDiagnostics(bool flowing) {
  CascadeDiagnostics& d = diag_;
  const CartesianImpedanceState& s = impedance_->state();
  const EnergyTank& tank = impedance_->tank();
  d.tank_energy = tank.energy();
  d.tank_state = tank.state();
  d.tank_inflow = flowing ? tank.last_inflow() : 0.0;
  d.tank_outflow = flowing ? tank.last_outflow() : 0.0;
  d.tank_deficit = tank.deficit();
  d.tank_energy_in = tank.energy_in();
  d.tank_energy_out = tank.energy_out();
  d.gamma = tank.last_gamma();
  d.sigma = tank.last_sigma();
  d.V1_kinetic = s.V1_kinetic;
  d.V1_potential = s.V1_potential;
  d.V1 = s.V1_kinetic + s.V1_potential + (tank.params().enabled ? tank.energy() : 0.0);
  d.power_applied = s.power_applied;
}

}  // namespace orbitank
