#include "integration.hpp"

#include "actuation.hpp"
#include "check_state.hpp"
#include "forward.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "split_forward.hpp"

namespace orbitank::plant {

namespace {

void StartSubstep(const PlantModel& m, double t0, double h, PlantData* d) {
  const PlantState& s = d->state;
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
  if (m.options.integrator == PlantIntegrator::kMultirate) {
    d->stage.q = s.q;  // the split stages compose only the joint coordinates
  }
}

// out := the state at the local coordinates x around d->origin (the groups as in the stages).
void ApplyLocal(const PlantModel& m, const VectorX& x, PlantData* d, PlantState* out) {
  const StageState& o = d->origin;
  const StateLayout& l = m.layout;
  Integrate(m.model(), o.q, x.segment(l.q, m.nv), out->q);
  out->v = o.v + x.segment(l.v, m.nv);
  out->theta = o.theta + x.segment(l.theta, m.n);
  out->dtheta = o.dtheta + x.segment(l.dtheta, m.n);
  out->friction_z = o.z + x.segment(l.z, m.n);
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    FreeBody::Compose(o.bodies[b], x, l.body(static_cast<int>(b)), &d->stage.bodies[b]);
  }
  BodiesToState(d->stage.bodies, out);
}

}  // namespace

void Substep(const PlantModel& m, double t0, double h, PlantData* d) {
  StartSubstep(m, t0, h, d);
  if (m.options.integrator == PlantIntegrator::kMultirate) {
    SplitOde ode(m, *d);
    d->rk4.Step(ode, t0, h);
  } else {
    PlantOde ode(m, *d);
    d->rk4.Step(ode, t0, h);
  }
  d->in_step = false;
  const VectorX& dx = d->rk4.increment();
  if (m.options.integrator == PlantIntegrator::kMultirate) AdvanceSitePositions(m, t0 + h, dx, d);
  ApplyLocal(m, dx, d, &d->state);
  d->ledger.AddFlows(dx.data() + m.layout.flows);
}

void PredictPeriod(const PlantModel& m, PlantData* d) {
  const double t0 = d->state.t, H = m.control_dt;
  BreakAway(m, H, d);
  StartSubstep(m, t0, H, d);
  SplitOde ode(m, *d);
  d->rk4.Step(ode, t0, H);
  d->rk4.Midpoint(ode, t0, H, &d->x_mid);
  d->in_step = false;
  ApplyLocal(m, d->x_mid, d, &d->predicted_mid);
  d->predicted_mid.t = t0 + 0.5 * H;
  ApplyLocal(m, d->rk4.increment(), d, &d->state);
  d->state.t = t0 + H;
}

PlantStatus Advance(const PlantModel& m, int substeps, bool check, PlantData* d) {
  const double t_tick = d->state.t;
  const double h = m.control_dt / substeps;
  for (int k = 0; k < substeps; ++k) {
    BreakAway(m, h, d);
    const double t0 = t_tick + k * h;
    Substep(m, t0, h, d);
    d->state.t = (k + 1 == substeps) ? t_tick + m.control_dt : t0 + h;
    StickOrSlip(m, d);
    if (!check) continue;
    const PlantStatus fail = CheckState(m, k, t0 + h, d);
    if (fail != PlantStatus::kOk) return fail;
  }
  return PlantStatus::kOk;
}

}  // namespace orbitank::plant
