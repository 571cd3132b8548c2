#include "integration.hpp"

#include "forward.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank::plant {

void Substep(const PlantModel& m, double t0, double h, PlantData* d) {
  PlantState& s = d->state;
  StageState& o = d->origin;
  o.q = s.q;
  o.v = s.v;
  o.theta = s.theta;
  o.dtheta = s.dtheta;
  o.z = s.friction_z;
  BodiesFromState(s, &o.bodies);
  d->slip = s.slip;

  d->in_step = true;
  d->t0_step = t0;
  d->h_step = h;
  PlantOde ode(m, *d);
  d->rk4.Step(ode, t0, h);
  d->in_step = false;

  // Apply the increment on the groups.
  const VectorX& dx = d->rk4.increment();
  const StateLayout& l = m.layout;
  Integrate(m.model(), o.q, dx.segment(l.q, m.nv), s.q);
  s.v += dx.segment(l.v, m.nv);
  s.theta += dx.segment(l.theta, m.n);
  s.dtheta += dx.segment(l.dtheta, m.n);
  s.friction_z += dx.segment(l.z, m.n);
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    FreeBody::Compose(o.bodies[b], dx, l.body(static_cast<int>(b)), &d->stage.bodies[b]);
  }
  BodiesToState(d->stage.bodies, &s);
  d->ledger.AddFlows(dx.data() + l.flows);
}

}  // namespace orbitank::plant
