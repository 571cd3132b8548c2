#include "external_wrenches.hpp"

#include <algorithm>

#include "contact.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank::plant {
namespace {

// Books an active contact force acting on the robot at site s.
void BookContact(const ContactForce& c, SiteWrench* s, WrenchPowers* powers, PlantData* d) {
  d->contact_active = true;
  s->F.head<3>() += c.force_W;
  d->contact_potential += c.potential;
  powers->contact_dissipation += c.dissipation;
}

}  // namespace

double ProfileScale(const ExternalWrenchScript& w, double t) {
  switch (w.kind) {
    case WrenchProfile::kStep:
      return t >= w.start ? 1.0 : 0.0;
    case WrenchProfile::kPulse:
      return (t >= w.start && t < w.start + w.duration) ? 1.0 : 0.0;
    case WrenchProfile::kRamp:
      if (t < w.start) return 0.0;
      if (t >= w.start + w.duration) return 1.0;
      return (t - w.start) / w.duration;
  }
  return 0.0;
}

double ScriptTime(const PlantData& d, double t) {
  // Inside an RK step the scripts are read strictly inside (t0, t0 + h): a step or pulse edge
  // that falls on a substep boundary then belongs wholly to one side (exact impulse).
  if (!d.in_step) return t;
  return d.t0_step + std::clamp(t - d.t0_step, 1e-9 * d.h_step, (1.0 - 1e-9) * d.h_step);
}

void ScriptedWrenches(const PlantModel& m, double t_eval, const VectorX& v, PlantData* d,
                      WrenchPowers* powers) {
  const std::vector<ExternalWrenchScript>& wrenches = m.options.wrenches;
  if (wrenches.empty()) return;
  // One twist per site (several scripts may share it), not one J v per script; a plain
  // column loop (Eigen's dynamic GEMV costs more than the 6 x nv arithmetic).
  const int nv = static_cast<int>(v.size());
  for (SiteWrench& s : d->sites) {
    Vector6 V = Vector6::Zero();
    for (int c = 0; c < nv; ++c) V += s.J.col(c) * v[c];
    s.V = V;
  }
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    const double scale = ProfileScale(wrenches[i], t_eval);
    if (scale == 0.0) continue;
    SiteWrench& s = d->sites[m.wrench_site[i]];
    const Vector6 F = scale * wrenches[i].wrench;
    s.F += F;
    powers->external += F.dot(s.V);  // F^T V_F with V_F = J_F v (world, frame origin)
  }
}

WrenchPowers ExternalWrenches(const PlantModel& m, const Data& kin, double t, const VectorX& v,
                              const std::vector<BodyState>& bodies, PlantData* d, bool scripted) {
  WrenchPowers powers;
  d->contact_potential = 0.0;
  d->contact_active = false;
  for (Vector6& w : d->body_wrench) w.setZero();
  for (std::size_t i = 0; i < m.sites.size(); ++i) {
    FrameJacobian(m.model(), kin, m.sites[i].frame, ReferenceFrame::kWorld, d->sites[i].J);
    d->sites[i].F.setZero();
  }
  const PlantOptions& opt = m.options;
  const double t_eval = ScriptTime(*d, t);
  if (scripted) ScriptedWrenches(m, t_eval, v, d, &powers);
  for (std::size_t i = 0; i < opt.walls.size(); ++i) {
    const int site = m.wall_site[i];
    SiteWrench& s = d->sites[site];
    const Vector3 p = kin.X_WF[m.sites[site].frame].translation();
    const Vector3 vp = s.J.topRows<3>() * v;
    const ContactForce c = WallContactForce(opt.walls[i], p, vp);
    if (c.active) BookContact(c, &s, &powers, d);
  }
  for (const SphereContact& sc : m.spheres) {
    SiteWrench& s = d->sites[sc.site];
    const BodyState& b = bodies[sc.body];
    const Vector3 p = kin.X_WF[m.sites[sc.site].frame].translation();
    const Vector3 vp = s.J.topRows<3>() * v;
    const Vector3 vb_W = b.R * b.V.head<3>();
    const Vector3 wb_W = b.R * b.V.tail<3>();
    const ContactForce c = SphereContactForce(sc.law, sc.radius, b.p, vb_W, wb_W, p, vp);
    if (!c.active) continue;
    BookContact(c, &s, &powers, d);
    // The reaction on the body, about its COM.
    Vector6& w = d->body_wrench[sc.body];
    w.head<3>() += -c.force_W;
    w.tail<3>() += (p - b.p).cross(-c.force_W);
  }
  return powers;
}

}  // namespace orbitank::plant
