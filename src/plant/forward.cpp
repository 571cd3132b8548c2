#include "forward.hpp"

#include "actuation.hpp"
#include "external_wrenches.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank::plant {

void StageBodiesAndFlows(const PlantModel& m, PlantData& d, double p_base, const WrenchPowers& p,
                         double p_fric, VectorX& dx) {
  const StateLayout& l = m.layout;
  const StageState& s = d.stage;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    m.bodies[b].Rates(s.bodies[b], d.body_wrench[b], m.model().gravity, dx,
                      l.body(static_cast<int>(b)));
  }
  double* flow = dx.data() + l.flows;
  flow[EnergyLedger::kActuator] = d.u.dot(s.dtheta);
  flow[EnergyLedger::kBaseControl] = p_base;
  flow[EnergyLedger::kExternal] = p.external;
  flow[EnergyLedger::kFriction] = p_fric;
  flow[EnergyLedger::kDamping] = m.joint.DampingPower(s.dtheta, s.v.tail(m.n));
  flow[EnergyLedger::kContact] = p.contact_dissipation;
  d.last_ddth = d.ddth_s;
}

void PlantOde::Compose(const VectorX& x) {
  const StateLayout& l = m_.layout;
  const StageState& o = d_.origin;
  StageState& s = d_.stage;
  Integrate(m_.model(), o.q, x.segment(l.q, m_.nv), s.q);
  s.v = o.v + x.segment(l.v, m_.nv);
  s.theta = o.theta + x.segment(l.theta, m_.n);
  s.dtheta = o.dtheta + x.segment(l.dtheta, m_.n);
  s.z = o.z + x.segment(l.z, m_.n);
  for (std::size_t b = 0; b < m_.bodies.size(); ++b) {
    FreeBody::Compose(o.bodies[b], x, l.body(static_cast<int>(b)), &s.bodies[b]);
  }
}

double PlantOde::GeneralizedForce() {
  VectorX& tau_gen = d_.tau_gen;
  tau_gen.setZero();
  tau_gen.tail(m_.n) = d_.tau_s;
  double p_base = 0.0;
  if (m_.floating) {
    tau_gen.segment<3>(3) = d_.tau_B;  // v = body twist, so a base-axes torque enters directly
    p_base = d_.tau_B.dot(d_.stage.v.segment<3>(3));
  }
  for (const SiteWrench& s : d_.sites) {
    if (s.F.isZero(0.0)) continue;
    tau_gen.noalias() += s.J.transpose() * s.F;
  }
  return p_base;
}

void PlantOde::Derivative(double t, const VectorX& x, VectorX& dx) {
  const Model& model = m_.model();
  const StateLayout& l = m_.layout;
  Compose(x);
  StageState& s = d_.stage;
  // Frame poses are needed only where wrenches act; ForwardDynamics does its own placements.
  if (!m_.sites.empty()) ForwardKinematics(model, d_.stage_data, s.q, s.v);
  const auto qj = s.q.tail(m_.n);
  const auto dqj = s.v.tail(m_.n);
  m_.joint.Torque(s.theta, qj, s.dtheta, dqj, d_.tau_s);  // (3)
  const double p_fric = MotorStage(m_, &d_);              // (1)
  const WrenchPowers p = ExternalWrenches(m_, d_.stage_data, t, s.v, s.bodies, &d_);
  const double p_base = GeneralizedForce();
  const VectorX& ddq = ForwardDynamics(model, d_.stage_data, s.q, s.v, d_.tau_gen);  // (2)

  dx.segment(l.q, m_.nv) = s.v;  // base block: body twist, corrected by the integrator
  dx.segment(l.v, m_.nv) = ddq;
  for (int j = 0; j < m_.n; ++j) dx[l.theta + j] = s.dtheta[j];
  dx.segment(l.dtheta, m_.n) = d_.ddth_s;
  dx.segment(l.z, m_.n) = d_.zdot_s;
  StageBodiesAndFlows(m_, d_, p_base, p, p_fric, dx);
  d_.last_ddq = ddq;
}

}  // namespace orbitank::plant
