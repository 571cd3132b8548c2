#pragma once
// Small robots built in code for the plant tests: one elastic joint on a fixed base, with known
// inertias, so analytic references (two-mass frequency, static contact force) apply.
#include <string>

#include "orbitank/robot/robot.hpp"

namespace orbitank::testing {

/// One joint on a fixed base (no gravity): revolute about z (link inertia J about the axis, COM on
/// the axis) or prismatic along x (link mass m = J). Frame "tcp" at the link origin (+ tcp_offset
/// along x for the revolute joint). Motor inertia B, stiffness K, no friction, no damping.
inline Robot OneJointRobot(double J, double B, double K, JointType type = JointType::kRevolute,
                           double tcp_offset = 0.0) {
  Robot r;
  r.name = "one_joint";
  r.source = "tests/plant/plant_test_robots.hpp";
  Model& m = r.model;
  m.name = "one_joint";
  m.base_type = BaseType::kFixed;
  m.nq = m.nv = m.njoints = 1;
  m.nbodies = 2;
  m.body_names = {"base", "link"};
  m.parent = {-1, 0};
  m.joint_type = {JointType::kRevolute, type};
  m.axis = {Vector3::UnitZ(), type == JointType::kRevolute ? Vector3::UnitZ() : Vector3::UnitX()};
  m.X_PJ = {Isometry3::Identity(), Isometry3::Identity()};
  BodyInertia base;
  base.mass = 10.0;
  base.inertia_com = Matrix3::Identity();
  BodyInertia link;
  link.mass = type == JointType::kRevolute ? 1.0 : J;
  link.inertia_com = Vector3(0.5 * J, 0.7 * J, J).asDiagonal();
  m.inertia = {base, link};
  m.idx_q = {-1, 0};
  m.idx_v = {-1, 0};
  m.joint_names = {"joint1"};
  m.q_lower = VectorX::Constant(1, -10.0);
  m.q_upper = VectorX::Constant(1, 10.0);
  m.velocity_limit = VectorX::Constant(1, 10.0);
  m.effort_limit = VectorX::Constant(1, 1000.0);
  Frame tcp;
  tcp.name = "tcp";
  tcp.body = 1;
  tcp.X_BF.translation() = Vector3(tcp_offset, 0.0, 0.0);
  m.frames = {tcp};
  m.tcp_frame = 0;
  JointDrive d;
  d.stiffness = K;
  d.motor_inertia = B;
  d.joint_damping = 0.0;
  d.max_motor_torque = 1e6;
  d.max_torque_rate = 1e9;
  r.drives = {d};
  r.q_home = VectorX::Zero(1);
  return r;
}

}  // namespace orbitank::testing
