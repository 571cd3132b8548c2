#include "orbitank/robot/robot.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

template <typename Getter>
VectorX Collect(const std::vector<JointDrive>& drives, Getter get) {
  VectorX out(static_cast<Eigen::Index>(drives.size()));
  for (std::size_t j = 0; j < drives.size(); ++j) {
    out[static_cast<Eigen::Index>(j)] = get(drives[j]);
  }
  return out;
}

}  // namespace

VectorX Robot::Stiffness() const {
  return Collect(drives, [](const JointDrive& d) { return d.stiffness; });
}
VectorX Robot::MotorInertia() const {
  return Collect(drives, [](const JointDrive& d) { return d.motor_inertia; });
}
VectorX Robot::JointDamping() const {
  return Collect(drives, [](const JointDrive& d) { return d.joint_damping; });
}
VectorX Robot::GearRatio() const {
  return Collect(drives, [](const JointDrive& d) { return d.gear_ratio; });
}
VectorX Robot::MaxMotorTorque() const {
  return Collect(drives, [](const JointDrive& d) { return d.max_motor_torque; });
}
VectorX Robot::SoftVelocityLimit() const {
  return Collect(drives, [](const JointDrive& d) { return d.soft_velocity_limit; });
}

VectorX Robot::HomeConfiguration() const {
  VectorX q = model.Neutral();
  q.tail(model.njoints) = q_home;
  return q;
}

void RequireDrives(const Robot& robot, const std::string& who) {
  const Model& m = robot.model;
  const std::string name = robot.name.empty() ? m.name : robot.name;
  ORBITANK_THROW_UNLESS(m.njoints >= 1, who, ": robot '", name, "' has no joints");
  ORBITANK_THROW_UNLESS(!robot.drives.empty(), who, ": robot '", name, "' has no drives (a URDF "
                        "alone gives the rigid-body Model only; load the robot with its YAML "
                        "sidecar, docs/robot_files.md)");
  ORBITANK_THROW_UNLESS(static_cast<int>(robot.drives.size()) == m.njoints, who, ": robot '",
                        name, "' has ", robot.drives.size(), " drives for ", m.njoints, " joints");
  for (int j = 0; j < m.njoints; ++j) {
    const JointDrive& d = robot.drives[j];
    const std::string joint =
        j < static_cast<int>(m.joint_names.size()) ? m.joint_names[j] : std::to_string(j);
    ORBITANK_THROW_UNLESS(std::isfinite(d.stiffness) && d.stiffness > 0.0, who, ": drive ", j,
                          " (", joint, "): stiffness must be > 0, got ", d.stiffness);
    ORBITANK_THROW_UNLESS(std::isfinite(d.motor_inertia) && d.motor_inertia > 0.0, who,
                          ": drive ", j, " (", joint, "): motor_inertia must be > 0, got ",
                          d.motor_inertia);
  }
}

}  // namespace orbitank
