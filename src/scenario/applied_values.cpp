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

/// An enum as the index of its name in the schema's list of names (EnumNamesOf).
template <NamedEnum E>
double NameIndex(E value) {
  constexpr auto table = EnumNamesOf(E{});
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].second == value) return static_cast<double>(i);
  return kNaN;
}

}  // namespace

const std::vector<std::string>& AppliedValueNames() {
  // The key paths of the scenario schema (docs/scenarios.md), list elements as in its messages.
  static const std::vector<std::string> names = {"plant.perturbation.link_mass_scale",
                                                 "plant.perturbation.base_mass_scale",
                                                 "plant.perturbation.stiffness_scale",
                                                 "plant.perturbation.motor_inertia_scale",
                                                 "plant.perturbation.friction_scale",
                                                 "plant.rate_hz",
                                                 "plant.sensors.delay_ticks",
                                                 "plant.sensors.theta.noise_stddev",
                                                 "plant.sensors.tau.noise_stddev",
                                                 "plant.sensors.base_attitude.noise_stddev",
                                                 "plant.walls[0].stiffness",
                                                 "plant.wrenches[0].start",
                                                 "plant.wrenches[0].wrench[0]",
                                                 "plant.wrenches[0].wrench[1]",
                                                 "plant.wrenches[0].wrench[2]",
                                                 "controller.mode",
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
  const bool wrench = !o.wrenches.empty();
  const std::vector<double> v = {
      MassRatio(nominal, p, 1, nominal.model.nbodies),
      MassRatio(nominal, p, 0, 1),
      DriveRatio(nominal, p, [](const JointDrive& d) { return d.stiffness; }),
      DriveRatio(nominal, p, [](const JointDrive& d) { return d.motor_inertia; }),
      DriveRatio(nominal, p, [](const JointDrive& d) { return d.friction.coulomb; }),
      o.control_rate * plant.substeps(),
      static_cast<double>(s.delay_ticks),
      s.theta.noise_stddev,
      s.tau.noise_stddev,
      s.base_attitude.noise_stddev,
      o.walls.empty() ? kNaN : o.walls.front().law.stiffness,
      wrench ? o.wrenches.front().start : kNaN,
      wrench ? o.wrenches.front().wrench[0] : kNaN,
      wrench ? o.wrenches.front().wrench[1] : kNaN,
      wrench ? o.wrenches.front().wrench[2] : kNaN,
      cascade ? NameIndex(cascade->params().initial_mode) : kNaN,
      tank ? (tank->enabled ? 1.0 : 0.0) : kNaN,
      tank ? tank->epsilon : kNaN,
      tank ? tank->initial_energy : kNaN};
  std::vector<std::pair<std::string, double>> out;
  const auto& names = AppliedValueNames();
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], v[i]);
  return out;
}

}  // namespace orbitank
