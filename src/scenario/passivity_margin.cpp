#include "orbitank/scenario/passivity_margin.hpp"

#include <algorithm>
#include <cmath>

namespace orbitank {

void WorstInterval::Add(double t, double m, const double* tags) {
  if (first_ || m > max_m_) {
    first_ = false;
    max_m_ = m;
    t_max_ = t;
    if (tags)
      for (int i = 0; i < kTags; ++i) tag_at_max_[i] = tags[i];
  }
  if (m - max_m_ < worst_) {
    worst_ = m - max_m_;
    t1_ = t_max_;
    t2_ = t;
    if (tags)
      for (int i = 0; i < kTags; ++i) d_tag_[i] = tags[i] - tag_at_max_[i];
  }
}

void PassivityBook::Add(const PassivitySample& s) {
  const double true_storage =
      s.plant_energy + s.virtual_spring + s.tank_energy + s.gravity_storage + s.torque_loop_storage;
  if (first_) {
    first_ = false;
    t_prev_ = s.t;
    impedance_ = s.impedance;
    ctrl_work_.Start(s.ctrl_port_power);
    ref_work_.Start(s.reference_power);
    base_work_.Start(s.base_reaction_power);
    loop_work_.Start(s.torque_loop_power);
    ffb_work_.Start(s.feedforward_base_power);
    null_work_.Start(s.nullspace_power);
    ctrl_storage_.Start(s.ctrl_storage);
    true_storage_.Start(true_storage);
    port0_ = s.plant_port_work;
  }
  const double dt = s.t - t_prev_;
  t_prev_ = s.t;
  ctrl_work_.Add(s.ctrl_port_power, dt);
  ref_work_.Add(s.reference_power, dt);
  base_work_.Add(s.base_reaction_power, dt);
  loop_work_.Add(s.torque_loop_power, dt);
  ffb_work_.Add(s.feedforward_base_power, dt);
  null_work_.Add(s.nullspace_power, dt);
  ctrl_storage_.Add(s.ctrl_storage, s.reference_jump);
  true_storage_.Add(true_storage, s.reference_jump);

  const double m_ctrl = ctrl_work_.work() - ctrl_storage_.change();
  true_now_ = (s.plant_port_work - port0_) + ref_work_.work() - true_storage_.change();
  ctrl_.Add(s.t, m_ctrl);
  const double loop = loop_work_.work(), base = base_work_.work();
  const double nullspace = null_work_.work();
  ctrl_loop_.Add(s.t, m_ctrl + loop);
  true_.Add(s.t, true_now_);
  // The named ports that generate outside every storage (passivity_margin.hpp).
  const double ports[WorstInterval::kTags] = {loop, base, nullspace};
  explained_.Add(s.t, true_now_ + loop + base + nullspace, ports);
  for (int i = 0; i < WorstInterval::kTags; ++i) port_gen_[i].Add(s.t, -ports[i]);
  max_residual_ = std::max(max_residual_, std::abs(s.ledger_residual));
}

PassivityMargins PassivityBook::Result() const {
  PassivityMargins r;
  r.energy_balance_residual = max_residual_;
  if (first_ || !impedance_) return r;
  r.ctrl_interval = ctrl_.worst();
  r.ctrl_interval_t1 = ctrl_.t_start();
  r.ctrl_interval_t2 = ctrl_.t_end();
  r.true_energy = true_.worst();
  r.true_energy_t1 = true_.t_start();
  r.true_energy_t2 = true_.t_end();
  r.ctrl_interval_loop = ctrl_loop_.worst();
  r.torque_loop_work = loop_work_.work();
  r.true_energy_explained = explained_.worst();
  r.true_energy_explained_t1 = explained_.t_start();
  r.true_energy_explained_t2 = explained_.t_end();
  r.explained_loop = explained_.tag_change(0);
  r.explained_base = explained_.tag_change(1);
  r.explained_nullspace = explained_.tag_change(2);
  r.generation_loop = -port_gen_[0].worst();
  r.generation_base = -port_gen_[1].worst();
  r.generation_nullspace = -port_gen_[2].worst();
  r.base_reaction_work = base_work_.work();
  r.feedforward_base_work = ffb_work_.work();
  r.nullspace_work = null_work_.work();
  r.reference_work = ref_work_.work();
  return r;
}

}  // namespace orbitank
