#include "orbitank/robot/robot.hpp"

namespace orbitank {
namespace {

template <typename Getter>
VectorX Collect(const std::vector<JointDrive>& drives, Getter get) {
  VectorX out(static_cast<Eigen::Index>(drives.size()));
  for (std::size_t j = 0; j < drives.size(); ++j) out[static_cast<Eigen::Index>(j)] = get(drives[j]);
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

}  // namespace orbitank
