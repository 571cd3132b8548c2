#include "check_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace orbitank::plant {
namespace {

bool Finite(const PlantState& s) {
  return s.q.allFinite() && s.v.allFinite() && s.theta.allFinite() && s.dtheta.allFinite() &&
         s.friction_z.allFinite() && s.target_position_W.allFinite() &&
         s.target_twist.allFinite() && s.target_attitude.coeffs().allFinite();
}

}  // namespace

PlantStatus CheckState(const PlantModel& m, int substep, double t_end, PlantData* d) {
  const PlantState& s = d->state;
  char* msg = d->error.data();
  const std::size_t size = d->error.size();
  if (!Finite(s)) {
    std::snprintf(msg, size,
                  "plant: t = %.6f s: the state became non-finite (NaN/Inf) in substep %d; "
                  "state kept at t = %.6f s",
                  t_end, substep + 1, d->backup.t);
    return PlantStatus::kNonFinite;
  }
  const double vmax = std::max(s.v.cwiseAbs().maxCoeff(), s.dtheta.cwiseAbs().maxCoeff());
  double defl = 0.0;
  int jdef = 0;
  for (int j = 0; j < m.n; ++j) {
    const double dd = std::abs(s.theta[j] - s.q[m.jq + j]);
    if (dd > defl) {
      defl = dd;
      jdef = j;
    }
  }
  if (vmax > m.options.max_speed) {
    std::snprintf(msg, size,
                  "plant: t = %.6f s: diverged: a speed of %.3g exceeds max_speed %.3g; state "
                  "kept at t = %.6f s",
                  s.t, vmax, m.options.max_speed, d->backup.t);
    return PlantStatus::kDiverged;
  }
  if (defl > m.options.max_deflection) {
    std::snprintf(msg, size,
                  "plant: t = %.6f s: diverged: joint %d (%s) deflection |theta - q| = %.3g rad "
                  "exceeds max_deflection %.3g; state kept at t = %.6f s",
                  s.t, jdef, m.model().joint_names[jdef].c_str(), defl, m.options.max_deflection,
                  d->backup.t);
    return PlantStatus::kDiverged;
  }
  return PlantStatus::kOk;
}

}  // namespace orbitank::plant
