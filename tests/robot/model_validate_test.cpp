// Model::Validate rejects inconsistent hand-built models with a message naming the element.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

void ExpectInvalid(const std::function<void(Model&)>& break_it, const std::string& part) {
  Model m = LoadBuiltinRobot().model;
  break_it(m);
  try {
    m.Validate();
    ADD_FAILURE() << "Validate accepted a model broken as: " << part;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ModelValidate, BuiltinIsValid) {
  EXPECT_NO_THROW(LoadBuiltinRobot().model.Validate());
  EXPECT_NO_THROW(LoadBuiltinRobot(BaseType::kFixed).model.Validate());
}

TEST(ModelValidate, Sizes) {
  ExpectInvalid([](Model& m) { m.nq = 13; }, "nq = 13");
  ExpectInvalid([](Model& m) { m.axis.pop_back(); }, "axis has size 7, expected 8");
  ExpectInvalid([](Model& m) { m.q_lower.resize(6); }, "q_lower has size 6");
  ExpectInvalid([](Model& m) { m.njoints = 6; }, "njoints = 6");
}

TEST(ModelValidate, Ordering) {
  ExpectInvalid([](Model& m) { m.parent[3] = 5; }, "body 3 ('iiwa_link_3'): parent 5");
  ExpectInvalid([](Model& m) { m.parent[0] = 0; }, "body 0");
  ExpectInvalid([](Model& m) { m.idx_v[4] = 3; }, "body 4 ('iiwa_link_4'): idx_q");
}

TEST(ModelValidate, AxesAndTransforms) {
  ExpectInvalid([](Model& m) { m.axis[2] = Vector3(0, 0, 2); }, "body 2 ('iiwa_link_2'): joint axis");
  ExpectInvalid([](Model& m) { m.X_PJ[5].linear() *= 1.1; }, "X_PJ is not a rigid transform");
  ExpectInvalid([](Model& m) { m.frames[0].body = 42; }, "body 42 does not exist");
  ExpectInvalid([](Model& m) { m.frames[1].name = m.frames[0].name; }, "not unique");
  ExpectInvalid([](Model& m) { m.tcp_frame = 1000; }, "tcp_frame 1000");
}

TEST(ModelValidate, Inertias) {
  ExpectInvalid([](Model& m) { m.inertia[6].mass = 0.0; }, "body 6 ('iiwa_link_6'): mass 0");
  ExpectInvalid([](Model& m) { m.inertia[6].mass = -1.0; }, "must be > 0");
  ExpectInvalid([](Model& m) { m.inertia[0].mass = 0.0; }, "body 0 ('satellite_bus'): mass 0");
  ExpectInvalid([](Model& m) { m.inertia[2].inertia_com(1, 1) = -0.01; }, "not positive definite");
  ExpectInvalid([](Model& m) { m.inertia[2].inertia_com(0, 1) = 0.01; }, "not symmetric");
  ExpectInvalid([](Model& m) { m.inertia[2].inertia_com(2, 2) = 1.0; }, "triangle inequality");
}

TEST(ModelValidate, Limits) {
  ExpectInvalid([](Model& m) { m.q_lower[1] = 3.0; }, "position limits");
  ExpectInvalid([](Model& m) { m.velocity_limit[1] = 0.0; }, "velocity limit 0");
  ExpectInvalid([](Model& m) { m.joint_names[2] = m.joint_names[1]; }, "not unique");
}

}  // namespace
}  // namespace orbitank
