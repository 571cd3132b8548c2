// Total spatial momentum about the world origin, centre of mass, kinetic energy.
#include "orbitank/dynamics/algorithms.hpp"
#include "detail.hpp"

namespace orbitank {

void ComputeMomentumAndEnergy(const Model& model, Data& data, ConstRefVectorX q, ConstRefVectorX v) {
  ForwardKinematics(model, data, q, v);
  Vector3 lin = Vector3::Zero();
  Vector3 ang = Vector3::Zero();
  Vector3 first_moment = Vector3::Zero();
  double mass = 0.0;
  double twice_energy = 0.0;
  const int nb = model.nbodies;
  for (int i = 0; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const spatial::Inertia& I = data.body_inertia[k];
    const Pose& X = data.X_W[k];
    const Vector6& V = data.V_B[k];
    Vector3 hl;
    Vector3 ha;
    I.Apply(V.head<3>(), V.tail<3>(), hl, ha);  // body momentum about the body origin, body axes
    twice_energy += V.head<3>().dot(hl) + V.tail<3>().dot(ha);
    const Vector3 hl_W = X.R * hl;
    lin += hl_W;
    ang += X.R * ha + X.p.cross(hl_W);  // shift the moment point to the world origin
    mass += I.m;
    first_moment += I.m * X.p + X.R * I.h;
  }
  data.h_W.head<3>() = lin;
  data.h_W.tail<3>() = ang;
  data.mass_total = mass;
  data.com_W = mass > 0.0 ? Vector3(first_moment / mass) : Vector3::Zero();
  data.kinetic_energy = 0.5 * twice_energy;
}

}  // namespace orbitank
