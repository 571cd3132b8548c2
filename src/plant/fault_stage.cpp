#include "fault_stage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orbitank/common/error.hpp"

namespace orbitank::plant {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class M>
auto& JointValue(M& m, FaultChannel c, int j) {
  switch (c) {
    case FaultChannel::kTheta:
      return m.theta[j];
    case FaultChannel::kDtheta:
      return m.dtheta[j];
    case FaultChannel::kTau:
      return m.tau[j];
    default:
      return m.dtau[j];
  }
}

int StaleIndex(FaultChannel c) { return static_cast<int>(c); }  // theta..dtau = 0..3

// Joints a fault acts on: [first, last).
void JointRange(const Fault& f, int n, int* first, int* last) {
  *first = f.joint == 0 ? 0 : f.joint - 1;
  *last = f.joint == 0 ? n : f.joint;
}

}  // namespace

FaultInjector::FaultInjector(const std::vector<Fault>& faults, int n, bool has_wrench)
    : faults_(faults), n_(n) {
  ORBITANK_THROW_UNLESS(faults.size() <= 64, "faults: at most 64 faults, got ", faults.size());
  int depth = 0;
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const Fault& f = faults[i];
    const ParamPath at = ParamPath().Element("faults", i);
    f.Validate(at, ParamContext{n, 0.0});
    at.Check(has_wrench || IsActuatorFault(f.kind) || f.channel != FaultChannel::kWrench, "channel",
             "the robot reports no wrist F/T sensor");
    at.Check(!f.flag || n <= Measurement::kMaxFlaggedJoints || !IsJointChannel(f.channel), "flag",
             "stale flags name at most ", Measurement::kMaxFlaggedJoints, " joints");
    if (f.kind == FaultKind::kDelay) depth = std::max(depth, f.delay_ticks);
  }
  ring_.resize(static_cast<std::size_t>(depth) + 1);
  for (Measurement& m : ring_) m.Resize(n);
  frozen_.resize(faults.size());
  for (Measurement& m : frozen_) m.Resize(n);
  held_.Resize(n);
  rng_.resize(faults.size());
  was_active_.assign(faults.size(), 0);
  Reset();
}

void FaultInjector::Reset() {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    rng_[i].seed(faults_[i].seed);
    was_active_[i] = 0;
  }
  uniform_.reset();
  normal_.reset();
  primed_ = false;
  head_ = 0;
  active_ = 0;
}

template <class F>
void FaultInjector::ForValues(const Fault& f, Measurement* s, F&& op) const {
  if (IsJointChannel(f.channel)) {
    int first = 0, last = 0;
    JointRange(f, n_, &first, &last);
    for (int j = first; j < last; ++j) op(JointValue(*s, f.channel, j));
  } else if (f.channel == FaultChannel::kNavigation) {
    for (int k = 0; k < 3; ++k) {
      if (f.component == 0 || f.component == k + 1) op(s->X_WB.translation()[k]);
    }
  } else {
    for (int k = 0; k < 6; ++k) {
      if (f.component == 0 || f.component == k + 1) op(s->F_sensor[k]);
    }
  }
}

void FaultInjector::Replace(const Fault& f, const Measurement& src, Measurement* s) const {
  if (IsJointChannel(f.channel)) {
    int first = 0, last = 0;
    JointRange(f, n_, &first, &last);
    for (int j = first; j < last; ++j) JointValue(*s, f.channel, j) = JointValue(src, f.channel, j);
  } else if (f.channel == FaultChannel::kNavigation) {
    s->X_WB = src.X_WB;
    s->V_B = src.V_B;
  } else {
    for (int k = 0; k < 6; ++k) {
      if (f.component == 0 || f.component == k + 1) s->F_sensor[k] = src.F_sensor[k];
    }
  }
}

void FaultInjector::SetNaN(const Fault& f, Measurement* s) const {
  if (f.channel == FaultChannel::kNavigation) {
    s->X_WB.matrix().topRows<3>().setConstant(kNaN);
    s->V_B.setConstant(kNaN);
    return;
  }
  ForValues(f, s, [](double& x) { x = kNaN; });
}

void FaultInjector::MarkStale(const Fault& f, Measurement* s) const {
  if (!f.flag) return;
  if (IsJointChannel(f.channel)) {
    int first = 0, last = 0;
    JointRange(f, n_, &first, &last);
    for (int j = first; j < last; ++j)
      s->stale_joints |= Measurement::StaleBit(j, StaleIndex(f.channel));
  } else if (f.channel == FaultChannel::kNavigation) {
    s->stale_navigation = true;
  } else {
    s->stale_wrench = true;
  }
}

void FaultInjector::ApplyOne(int i, Measurement* s) {
  const Fault& f = faults_[static_cast<std::size_t>(i)];
  switch (f.kind) {
    case FaultKind::kNaN:
      SetNaN(f, s);
      break;
    case FaultKind::kDropout:
      Replace(f, held_, s);
      MarkStale(f, s);
      break;
    case FaultKind::kStuck:
      Replace(f, frozen_[static_cast<std::size_t>(i)], s);
      break;
    case FaultKind::kBias:
      ForValues(f, s, [&](double& x) { x += f.magnitude; });
      break;
    case FaultKind::kSpikes:
      ForValues(f, s, [&](double& x) {
        if (Uniform(i) < f.probability) x += Uniform(i) < 0.5 ? -f.magnitude : f.magnitude;
      });
      break;
    case FaultKind::kNoise:
      ForValues(f, s,
                [&](double& x) { x += f.magnitude * normal_(rng_[static_cast<std::size_t>(i)]); });
      break;
    case FaultKind::kDelay: {
      const int size = static_cast<int>(ring_.size());
      Replace(f, ring_[static_cast<std::size_t>((head_ - f.delay_ticks + size) % size)], s);
      break;
    }
    case FaultKind::kIntermittent:
      if (Uniform(i) < f.probability) {
        Replace(f, held_, s);
        MarkStale(f, s);
      }
      break;
    case FaultKind::kSaturation:
      ForValues(f, s, [&](double& x) { x = std::clamp(x, -f.magnitude, f.magnitude); });
      break;
    default:
      break;  // actuator faults: ApplyActuators
  }
}

void FaultInjector::ApplySensors(Measurement* s) {
  s->stale_joints = 0;
  s->stale_navigation = s->stale_wrench = false;
  if (faults_.empty()) return;
  const int size = static_cast<int>(ring_.size());
  if (!primed_) {
    for (Measurement& m : ring_) m = *s;
    held_ = *s;
    primed_ = true;
  }
  head_ = (head_ + 1) % size;
  ring_[static_cast<std::size_t>(head_)] = *s;  // the sample before any fault
  const Measurement& now = ring_[static_cast<std::size_t>(head_)];
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (IsActuatorFault(f.kind)) continue;
    const bool on = f.ActiveAt(s->t);
    if (on && !was_active_[i]) frozen_[i] = now;  // onset
    was_active_[i] = on;
    const FaultMask bit = FaultMask{1} << i;
    active_ = on ? (active_ | bit) : (active_ & ~bit);
    if (on) ApplyOne(static_cast<int>(i), s);
  }
  held_ = *s;
}

void FaultInjector::ApplyActuators(double t, RefVectorX u, std::vector<std::uint8_t>* locked) {
  std::fill(locked->begin(), locked->end(), std::uint8_t{0});
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!IsActuatorFault(f.kind)) continue;
    const bool on = f.ActiveAt(t);
    const FaultMask bit = FaultMask{1} << i;
    active_ = on ? (active_ | bit) : (active_ & ~bit);
    if (!on) continue;
    int first = 0, last = 0;
    JointRange(f, n_, &first, &last);
    for (int j = first; j < last; ++j) {
      switch (f.kind) {
        case FaultKind::kLock:
          (*locked)[static_cast<std::size_t>(j)] = 1;
          break;
        case FaultKind::kLimp:
          u[j] = 0.0;
          break;
        case FaultKind::kTorqueLimit:
          u[j] = std::clamp(u[j], -f.magnitude, f.magnitude);
          break;
        case FaultKind::kTorqueScale:
          u[j] *= f.magnitude;
          break;
        default:
          break;
      }
    }
  }
}

}  // namespace orbitank::plant
