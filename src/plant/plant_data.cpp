#include "plant_data.hpp"

namespace orbitank::plant {
namespace {

void SizeStage(const PlantModel& m, StageState* s) {
  s->q.setZero(m.nq);
  s->v.setZero(m.nv);
  s->theta.setZero(m.n);
  s->dtheta.setZero(m.n);
  s->z.setZero(m.n);
  s->bodies.assign(m.bodies.size(), BodyState{});
}

}  // namespace

PlantData::PlantData(const PlantModel& m)
    : data(m.model()),
      attitude(m.options.base_attitude_control),
      rk4(m.layout.dim, m.pose_blocks),
      stage_data(m.model()),
      sensors(m.options.sensors, m.options.seed, m.n, m.ft_frame >= 0) {
  const int n = m.n;
  tau.setZero(n);
  tau_f.setZero(n);
  bodies.assign(m.bodies.size(), BodyState{});
  u.setZero(n);
  locked.assign(static_cast<std::size_t>(n), 0);
  SizeStage(m, &origin);
  SizeStage(m, &stage);
  slip.setZero(n);
  tau_s.setZero(n);
  tauf_s.setZero(n);
  ddth_s.setZero(n);
  zdot_s.setZero(n);
  tau_gen.setZero(m.nv);
  sites.resize(m.sites.size());
  for (SiteWrench& s : sites) s.J.setZero(6, m.nv);
  body_wrench.assign(m.bodies.size(), Vector6::Zero());
  last_ddq.setZero(m.nv);
  last_ddth.setZero(n);
  SizeSlowTerms(m, &slow);
  x_mid.setZero(m.layout.dim);
  site_p.assign(m.sites.size(), Vector3::Zero());
  ideal.Resize(n);
  last_sample.Resize(n);
}

void BodiesFromState(const PlantState& s, std::vector<BodyState>* bodies) {
  if (bodies->empty()) return;
  BodyState& target = (*bodies)[0];
  target.p = s.target_position_W;
  target.R = s.target_attitude.toRotationMatrix();
  target.V = s.target_twist;
}

void BodiesToState(const std::vector<BodyState>& bodies, PlantState* s) {
  if (bodies.empty()) return;
  const BodyState& target = bodies[0];
  s->target_position_W = target.p;
  s->target_attitude = Quaternion(target.R);
  s->target_attitude.normalize();
  s->target_twist = target.V;
}

}  // namespace orbitank::plant
