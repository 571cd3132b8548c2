#include "orbitank/scenario/applied_values.hpp"

#include <cmath>
#include <limits>

#include "orbitank/control/control_cascade.hpp"

namespace orbitank {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Mean over the joints of plant / nominal of a drive field (joints with a zero nominal skipped).
template <class F>
double DriveRatio(const Robot& nominal, const Robot& plant, F field) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < nominal.drives.size() && j < plant.drives.size(); ++j) {
    const double a = field(nominal.drives[j]);
    if (a == 0.0) continue;
    sum += field(plant.drives[j]) / a;
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

double MassRatio(const Robot& nominal, const Robot& plant, int from, int to) {
  double a = 0.0, b = 0.0;
  for (int i = from; i < to && i < nominal.model.nbodies; ++i) {
    a += nominal.model.inertia[static_cast<std::size_t>(i)].mass;
    b += plant.model.inertia[static_cast<std::size_t>(i)].mass;
  }
  return a > 0.0 ? b / a : kNaN;
}

}  // namespace

const std::vector<std::string>& AppliedValueNames() {
  static const std::vector<std::string> names = {"plant.link_mass_scale",
                                                 "plant.base_mass_scale",
                                                 "plant.stiffness_scale",
                                                 "plant.motor_inertia_scale",
                                                 "plant.friction_scale",
                                                 "plant.substeps",
                                                 "sensors.delay_ticks",
                                                 "sensors.theta_noise",
                                                 "sensors.tau_noise",
                                                 "sensors.base_attitude_noise",
                                                 "contact.stiffness",
                                                 "wrench.start",
                                                 "wrench.force",
                                                 "controller.impedance",
                                                 "controller.tank.enabled",
                                                 "controller.tank.epsilon",
                                                 "controller.tank.initial_energy"};
  return names;
}

std::vector<std::pair<std::string, double>> AppliedValues(const Robot& nominal, const Plant& plant,
                                                          const Controller& controller) {
  const Robot& p = plant.robot();
  const PlantOptions& o = plant.options();
  const SensorOptions& s = o.sensors;
  const auto* cascade = dynamic_cast<const ControlCascade*>(&controller);
  const EnergyTankParams* tank = cascade ? &cascade->params().impedance.tank : nullptr;
  const std::vector<double> v = {
      MassRatio(nominal, p, 1, nominal.model.nbodies),
      MassRatio(nominal, p, 0, 1),
      DriveRatio(nominal, p, [](const JointDrive& d) { return d.stiffness; }),
      DriveRatio(nominal, p, [](const JointDrive& d) { return d.motor_inertia; }),
      DriveRatio(nominal, p, [](const JointDrive& d) { return d.friction.coulomb; }),
      static_cast<double>(plant.substeps()),
      static_cast<double>(s.delay_ticks),
      s.theta.noise_stddev,
      s.tau.noise_stddev,
      s.base_attitude.noise_stddev,
      o.walls.empty() ? kNaN : o.walls.front().law.stiffness,
      o.wrenches.empty() ? kNaN : o.wrenches.front().start,
      o.wrenches.empty() ? kNaN : o.wrenches.front().wrench.head<3>().norm(),
      cascade ? (cascade->params().initial_mode == ControlMode::kImpedance ? 1.0 : 0.0) : kNaN,
      tank ? (tank->enabled ? 1.0 : 0.0) : kNaN,
      tank ? tank->epsilon : kNaN,
      tank ? tank->initial_energy : kNaN};
  std::vector<std::pair<std::string, double>> out;
  const auto& names = AppliedValueNames();
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], v[i]);
  return out;
}

}  // namespace orbitank
