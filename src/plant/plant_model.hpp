#pragma once
// The immutable part of the plant (like Model for the rigid-body algorithms): the perturbed
// robot, the validated options and everything derived from them once, at construction. The
// mutable part (state, scratch) is PlantData (plant_data.hpp); the stages read a PlantModel and
// write a PlantData.
#include <string>
#include <vector>

#include "contact.hpp"
#include "flexible_joint.hpp"
#include "free_body.hpp"
#include "integrator.hpp"
#include "motor_friction.hpp"
#include "orbitank/plant/plant_options.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank::plant {

/// The frame a contact or wrench names: the robot's TCP for "" (-1 if unknown or no TCP).
int ContactFrame(const Model& model, const std::string& name);

/// Chart of the floating base's pose block: Integrate (dynamics/algorithms.hpp) moves the base
/// along the SE(3) exponential of its body twist (tests/plant/integrator_test.cpp checks it).
inline constexpr PoseChart kBaseChart = PoseChart::kSe3;

/// A frame on which external wrenches act (scripted or contact).
struct WrenchSite {
  int frame = -1;
  int body = 0;
  bool distal_to_ft = false;  ///< the wrench is seen by the wrist F/T sensor
};

/// Contact of a robot site with the sphere around a free body's COM.
struct SphereContact {
  int site = 0;
  int body = 0;  ///< index in PlantModel::bodies
  ContactLaw law;
  double radius = 0.0;  ///< sphere radius + tool radius
};

/// Offsets in the local state vector x of one RK step.
struct StateLayout {
  int q = 0, v = 0, theta = 0, dtheta = 0, z = 0, bodies = 0, flows = 0, dim = 0;
  int body(int b) const { return bodies + FreeBody::kLocalSize * b; }
};

struct PlantModel {
  /// Applies options.perturbation to the robot, validates (ConfigError) and derives the rest.
  PlantModel(const Robot& robot, const PlantOptions& options);

  const Model& model() const { return robot.model; }

  Robot robot;           ///< perturbed
  PlantOptions options;  ///< validated; wall normals and the target attitude normalized
  int n = 0, nq = 0, nv = 0, jq = 0, jv = 0;
  bool floating = false;
  double control_dt = 0.0;

  // Actuation and transmission.
  MotorFriction friction;
  FlexibleJoint joint;
  VectorX B;       ///< motor inertia (n)
  VectorX u_max;   ///< |u| limit (n), inf when saturation is off
  VectorX du_max;  ///< |du/dt| limit (n), inf when the rate limit is off

  // Bodies besides the robot (the target) and the places where wrenches act.
  std::vector<FreeBody> bodies;
  std::vector<WrenchSite> sites;       ///< one per distinct frame
  std::vector<int> wrench_site;        ///< per scripted wrench
  std::vector<int> wall_site;          ///< per wall
  std::vector<SphereContact> spheres;  ///< per free body with a contact surface
  int ft_frame = -1;                   ///< wrist F/T sensor frame, -1 when none is reported

  // Integration.
  StateLayout layout;
  std::vector<PoseBlock> pose_blocks;

 private:
  void InitActuation();
  void InitEnvironment();
  void InitLayout();
};

}  // namespace orbitank::plant
