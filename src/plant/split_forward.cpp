#include "split_forward.hpp"

#include "actuation.hpp"
#include "contact.hpp"
#include "external_wrenches.hpp"
#include "forward.hpp"

namespace orbitank::plant {

void SplitOde::Compose(const VectorX& x) {
  const StateLayout& l = m_.layout;
  const StageState& o = d_.origin;
  StageState& s = d_.stage;
  const double* xs = x.data();
  const int n = m_.n;
  for (int j = 0; j < n; ++j) {
    s.q[m_.jq + j] = o.q[m_.jq + j] + xs[l.q + m_.jv + j];
    s.theta[j] = o.theta[j] + xs[l.theta + j];
    s.dtheta[j] = o.dtheta[j] + xs[l.dtheta + j];
    s.z[j] = o.z[j] + xs[l.z + j];
  }
  for (int i = 0; i < m_.nv; ++i) s.v[i] = o.v[i] + xs[l.v + i];
  for (std::size_t b = 0; b < m_.bodies.size(); ++b) {
    FreeBody::Compose(o.bodies[b], x, l.body(static_cast<int>(b)), &s.bodies[b]);
  }
}

void SplitOde::SiteJacobians(const double w[3]) {
  const auto& node = d_.slow.node;
  for (std::size_t i = 0; i < m_.sites.size(); ++i) {
    Matrix6X& J = d_.sites[i].J;  // scratch: the Jacobian at the stage time
    if (d_.slow.nodes > 1) {
      J = w[0] * node[0].J[i] + w[1] * node[1].J[i] + w[2] * node[2].J[i];
    } else {
      J = node[0].J[i];
    }
  }
}

WrenchPowers SplitOde::FastForce(double t, const VectorX& x, const double w[3]) {
  WrenchPowers powers;
  VectorX& tau_gen = d_.tau_gen;
  if (!FullInverse(m_)) return powers;  // the stages use tau of (3) alone
  tau_gen.setZero();
  tau_gen.tail(m_.n) = d_.tau_s;
  if (m_.floating) tau_gen.segment<3>(3) = d_.tau_B;  // v = body twist: base-axes torque
  if (m_.sites.empty()) return powers;
  SiteJacobians(w);
  const StageState& s = d_.stage;
  const auto dq = x.segment(m_.layout.q, m_.nv);
  for (std::size_t i = 0; i < m_.sites.size(); ++i) {
    SiteWrench& site = d_.sites[i];
    site.F.setZero();
    // The site's origin to first order in the substep's increment (site_p: at its start).
    site.p = d_.site_p[i] + site.J.topRows<3>() * dq;
    site.v = site.J.topRows<3>() * s.v;
  }
  for (Vector6& bw : d_.body_wrench) bw.setZero();
  const PlantOptions& opt = m_.options;
  ScriptedWrenches(m_, ScriptTime(d_, t), s.v, &d_, &powers);
  for (std::size_t i = 0; i < opt.walls.size(); ++i) {
    SiteWrench& site = d_.sites[m_.wall_site[i]];
    const ContactForce c = WallContactForce(opt.walls[i], site.p, site.v);
    if (!c.active) continue;
    site.F.head<3>() += c.force_W;
    powers.contact_dissipation += c.dissipation;
  }
  for (const SphereContact& sc : m_.spheres) {
    SiteWrench& site = d_.sites[sc.site];
    const BodyState& b = s.bodies[sc.body];
    const ContactForce c = SphereContactForce(sc.law, sc.radius, b.p, b.R * b.V.head<3>(),
                                              b.R * b.V.tail<3>(), site.p, site.v);
    if (!c.active) continue;
    site.F.head<3>() += c.force_W;
    powers.contact_dissipation += c.dissipation;
    Vector6& bw = d_.body_wrench[sc.body];  // the reaction, about the body's COM
    bw.head<3>() -= c.force_W;
    bw.tail<3>() += (site.p - b.p).cross(-c.force_W);
  }
  for (const SiteWrench& site : d_.sites) {
    if (!site.F.isZero(0.0)) tau_gen.noalias() += site.J.transpose() * site.F;
  }
  return powers;
}

void AdvanceSitePositions(const PlantModel& m, double t_end, const VectorX& dx, PlantData* d) {
  if (m.sites.empty()) return;
  double w[3];
  d->slow.Weights(t_end, w);
  const auto dq = dx.segment(m.layout.q, m.nv);
  const auto& node = d->slow.node;
  for (std::size_t i = 0; i < m.sites.size(); ++i) {
    Matrix6X& J = d->sites[i].J;
    if (d->slow.nodes > 1) {
      J = w[0] * node[0].J[i] + w[1] * node[1].J[i] + w[2] * node[2].J[i];
    } else {
      J = node[0].J[i];
    }
    d->site_p[i] += J.topRows<3>() * dq;
  }
}

void SplitOde::Derivative(double t, const VectorX& x, VectorX& dx) {
  const StateLayout& l = m_.layout;
  Compose(x);
  StageState& s = d_.stage;
  const auto qj = s.q.segment(m_.jq, m_.n);
  const auto dqj = s.v.tail(m_.n);
  m_.joint.Torque(s.theta, qj, s.dtheta, dqj, d_.tau_s);  // (3)
  const double p_fric = MotorStage(m_, &d_);              // (1)
  double w[3];
  d_.slow.Weights(t, w);
  const WrenchPowers p_wrench = FastForce(t, x, w);
  VectorX& ddq = d_.last_ddq;  // (2), split
  d_.slow.Acceleration(w, FullInverse(m_) ? d_.tau_gen : d_.tau_s, &ddq);
  double p_base = 0.0;
  if (m_.floating) p_base = d_.tau_B.dot(s.v.segment<3>(3));

  double* out = dx.data();
  for (int i = 0; i < m_.nv; ++i) {
    out[l.q + i] = s.v[i];  // base block: body twist, corrected by the integrator
    out[l.v + i] = ddq[i];
  }
  for (int j = 0; j < m_.n; ++j) {
    out[l.theta + j] = s.dtheta[j];
    out[l.dtheta + j] = d_.ddth_s[j];
    out[l.z + j] = d_.zdot_s[j];
  }
  StageBodiesAndFlows(m_, d_, p_base, p_wrench, p_fric, dx);
}

}  // namespace orbitank::plant
