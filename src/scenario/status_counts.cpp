#include "orbitank/scenario/status_counts.hpp"

#include "orbitank/interface/controller.hpp"

namespace orbitank {

void CountStatus(std::uint32_t s, ConstRefVectorX q, ConstRefVectorX lower, ConstRefVectorX upper,
                 bool non_finite, StatusCounts* c) {
  ++c->ticks;
  if (s & kControlSaturated) ++c->saturated;
  if (s & kControlSingular) ++c->singular;
  if (s & kControlBadInput) ++c->bad_input;
  if (s & kControlTankEmpty) ++c->tank_empty;
  if (s & kControlTankDeficit) ++c->tank_deficit;
  if (non_finite) ++c->non_finite;
  bool beyond = false;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double excess = std::max(q[i] - upper[i], lower[i] - q[i]);
    if (excess > 0.0) {
      beyond = true;
      if (excess > c->worst_joint_excess) {
        c->worst_joint_excess = excess;
        c->worst_joint = static_cast<int>(i) + 1;
      }
    }
  }
  if (beyond) ++c->joint_limit;
}

}  // namespace orbitank
