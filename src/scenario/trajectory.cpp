#include "orbitank/scenario/trajectory.hpp"
#include <limits>

#include <algorithm>
#include <cmath>

namespace orbitank {

ScalingValue EvaluateScaling(TimeScaling kind, double tau) {
  ScalingValue r;
  if (tau <= 0.0) return r;
  if (tau >= 1.0) {
    r.s = 1.0;
    return r;
  }
  const double t = tau, t2 = t * t, t3 = t2 * t, t4 = t3 * t;
  if (kind == TimeScaling::kQuintic) {
    // s = 10 t^3 - 15 t^4 + 6 t^5: zero velocity and acceleration at both ends.
    r.s = t3 * (10.0 - 15.0 * t + 6.0 * t2);
    r.ds = 30.0 * t2 - 60.0 * t3 + 30.0 * t4;
    r.dds = 60.0 * t - 180.0 * t2 + 120.0 * t3;
    r.ddds = 60.0 - 360.0 * t + 360.0 * t2;
  } else {
    // s = 35 t^4 - 84 t^5 + 70 t^6 - 20 t^7: also zero jerk at both ends (jerk continuous).
    const double t5 = t4 * t, t6 = t5 * t;
    r.s = 35.0 * t4 - 84.0 * t5 + 70.0 * t6 - 20.0 * t6 * t;
    r.ds = 140.0 * t3 - 420.0 * t4 + 420.0 * t5 - 140.0 * t6;
    r.dds = 420.0 * t2 - 1680.0 * t3 + 2100.0 * t4 - 840.0 * t5;
    r.ddds = 840.0 * t - 5040.0 * t2 + 8400.0 * t3 - 4200.0 * t4;
  }
  return r;
}

ScalingPeaks PeakScaling(TimeScaling kind) {
  ScalingPeaks p;
  constexpr int kSamples = 4000;
  for (int i = 0; i <= kSamples; ++i) {
    // Evaluate the polynomial on the closed interval (EvaluateScaling clamps at the ends).
    const double tau = std::clamp(static_cast<double>(i) / kSamples, 1e-12, 1.0 - 1e-12);
    const ScalingValue v = EvaluateScaling(kind, tau);
    p.velocity = std::max(p.velocity, std::abs(v.ds));
    p.acceleration = std::max(p.acceleration, std::abs(v.dds));
    p.jerk = std::max(p.jerk, std::abs(v.ddds));
  }
  return p;
}

namespace {

Vector3 RotvecOf(const Quaternion& q) {
  Eigen::AngleAxisd aa(q.normalized());
  double angle = aa.angle();
  Vector3 axis = aa.axis();
  if (angle > M_PI) {
    angle = 2.0 * M_PI - angle;
    axis = -axis;
  }
  return axis * angle;
}

Quaternion ExpRot(const Vector3& r) {
  const double a = r.norm();
  if (a < 1e-15) return Quaternion::Identity();
  return Quaternion(Eigen::AngleAxisd(a, r / a));
}

/// Smallest duration >= requested for which a move of length L (m) and angle phi (rad) respects
/// the Cartesian limits of cfg.
double MinDuration(const TrajectoryConfig& cfg, const ScalingPeaks& pk, double L, double phi,
                   double requested) {
  double T = requested;
  if (L > 0.0) {
    T = std::max(T, pk.velocity * L / cfg.max_linear_velocity);
    T = std::max(T, std::sqrt(pk.acceleration * L / cfg.max_linear_acceleration));
    T = std::max(T, std::cbrt(pk.jerk * L / cfg.max_linear_jerk));
  }
  if (phi > 0.0) T = std::max(T, pk.velocity * phi / cfg.max_angular_velocity);
  return T;
}

Trajectory::Segment MakeSegment(double t0, double T, const Vector3& p0, const Quaternion& q0,
                                const Vector3& p1, const Quaternion& q1) {
  Trajectory::Segment s;
  s.t0 = t0;
  s.duration = T;
  s.p0 = p0;
  s.p1 = p1;
  s.q0 = q0;
  Quaternion q1n = q1;
  if (q0.dot(q1n) < 0.0) q1n.coeffs() = -q1n.coeffs();  // shortest way
  s.q1 = q1n;
  s.rotvec_W = RotvecOf(q1n * q0.conjugate());
  return s;
}

/// Joint velocity limits: stretches all moving segments of traj uniformly until the ratio is
/// <= 1; each factor also scales *planned_total.
void StretchToJointLimits(const Trajectory& traj, std::vector<Trajectory::Segment>* segments,
                          const Trajectory::JointSpeedRatio& joint_speed_ratio,
                          double* planned_total) {
  for (int iter = 0; iter < 6; ++iter) {
    const double ratio = joint_speed_ratio(traj);
    if (!(ratio > 1.0)) break;
    const double f = ratio * 1.02;
    double shift = 0.0;
    for (auto& s : *segments) {
      s.t0 += shift;
      const double extra = s.duration * (f - 1.0);
      s.duration += extra;
      shift += extra;
    }
    *planned_total *= f;
  }
}

}  // namespace

Trajectory Trajectory::Build(const TrajectoryConfig& cfg, const Isometry3& X_start,
                             const JointSpeedRatio& joint_speed_ratio) {
  Trajectory traj;
  traj.scaling_ = cfg.scaling;
  traj.X_start_ = X_start;
  const Vector3 p_start = X_start.translation();
  const Quaternion q_start(X_start.rotation());
  const Matrix3 R_off =
      cfg.frame == OffsetFrame::kTcp ? Matrix3(X_start.rotation()) : Matrix3::Identity();

  // Goal pose of an offset (position offset and rotation vector in the offset frame).
  auto goal = [&](const Vector3& dp, const Vector3& drot, Vector3* p, Quaternion* q) {
    *p = p_start + R_off * dp;
    *q = (ExpRot(R_off * drot) * q_start).normalized();
  };

  const ScalingPeaks pk = PeakScaling(cfg.scaling);
  double requested_total = 0.0, planned_total = 0.0;
  switch (cfg.kind) {
    case TrajectoryKind::kHold:
      break;
    case TrajectoryKind::kStep: {
      Vector3 p1;
      Quaternion q1;
      goal(cfg.position, cfg.rotation, &p1, &q1);
      traj.segments_.push_back(MakeSegment(cfg.start, 0.0, p_start, q_start, p1, q1));
      traj.is_step_ = true;
      break;
    }
    case TrajectoryKind::kPointToPoint: {
      Vector3 p1;
      Quaternion q1;
      goal(cfg.position, cfg.rotation, &p1, &q1);
      Segment s = MakeSegment(cfg.start, 0.0, p_start, q_start, p1, q1);
      s.duration = MinDuration(cfg, pk, (p1 - p_start).norm(), s.rotvec_W.norm(), cfg.duration);
      requested_total = cfg.duration;
      planned_total = s.duration;
      traj.segments_.push_back(s);
      break;
    }
    case TrajectoryKind::kWaypoints: {
      double t = cfg.start;
      Vector3 p_prev = p_start;
      Quaternion q_prev = q_start;
      for (const auto& w : cfg.waypoints) {
        Vector3 p1;
        Quaternion q1;
        goal(w.position, w.rotation, &p1, &q1);
        Segment s = MakeSegment(t, 0.0, p_prev, q_prev, p1, q1);
        s.duration = MinDuration(cfg, pk, (p1 - p_prev).norm(), s.rotvec_W.norm(), w.duration);
        requested_total += w.duration;
        planned_total += s.duration;
        traj.segments_.push_back(s);
        t += s.duration + w.hold;
        p_prev = p1;
        q_prev = s.q1;
      }
      break;
    }
  }

  if (joint_speed_ratio && !traj.segments_.empty() && !traj.is_step_)
    StretchToJointLimits(traj, &traj.segments_, joint_speed_ratio, &planned_total);
  traj.stretch_ = requested_total > 0.0 ? planned_total / requested_total : 1.0;
  return traj;
}

double Trajectory::end_time() const {
  if (segments_.empty()) return 0.0;
  return segments_.back().t0 + segments_.back().duration;
}

void Trajectory::AddGoal(double t, const Vector3& offset, double duration,
                         const TrajectoryConfig& cfg) {
  const Matrix3 R_off =
      cfg.frame == OffsetFrame::kTcp ? Matrix3(X_start_.rotation()) : Matrix3::Identity();
  PoseReference now;
  Evaluate(t, &now);
  // The plan that goes on under the blend ends where the one in progress at t ends.
  while (!segments_.empty() && segments_.back().t0 > t) segments_.pop_back();
  PoseReference end;
  Evaluate(std::numeric_limits<double>::infinity(), &end);
  Segment s = MakeSegment(t, 0.0, now.p, end.q, X_start_.translation() + R_off * offset, end.q);
  s.blend = true;
  // |p1 - p_prev(t')| stays within the distance to the goal plus what the plan still moves.
  const double L = (s.p1 - now.p).norm() + (end.p - now.p).norm();
  s.duration = MinDuration(cfg, PeakScaling(scaling_), L, 0.0, duration);
  segments_.push_back(s);
}

void Trajectory::StretchGoals(double f) {
  for (auto& s : segments_) {  // each goal keeps its time (a later one blends from it anyway)
    if (s.blend) s.duration *= f;
  }
}

void Trajectory::Evaluate(double t, PoseReference* out) const {
  out->v.setZero();
  out->a.setZero();
  if (segments_.empty() || t < segments_.front().t0) {
    out->p = X_start_.translation();
    out->q = Quaternion(X_start_.rotation());
    return;
  }
  // The segment in progress, or the last one that started.
  std::size_t i = 0;
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    if (segments_[k].t0 <= t) i = k;
  }
  EvaluateSegment(i, t, out);
}

void Trajectory::EvaluateSegment(std::size_t i, double t, PoseReference* out) const {
  const Segment* seg = &segments_[i];
  if (seg->blend) {
    // The plan before the goal, continued (before any segment: the start pose at rest).
    if (i == 0) {
      out->p = X_start_.translation();
      out->q = Quaternion(X_start_.rotation());
      out->v.setZero();
      out->a.setZero();
    } else {
      EvaluateSegment(i - 1, t, out);
    }
    const double T = seg->duration;
    const ScalingValue sv = EvaluateScaling(scaling_, std::min(1.0, (t - seg->t0) / T));
    const double sd = sv.ds / T, sdd = sv.dds / (T * T);
    // p = (1 - s) p_prev + s p1 and its derivatives: C^2 at both ends (s' = s'' = 0 there).
    const Vector3 d = seg->p1 - out->p;
    const Vector3 v_prev = out->v.head<3>();
    out->p += sv.s * d;
    out->a.head<3>() = (1.0 - sv.s) * out->a.head<3>() - 2.0 * sd * v_prev + sdd * d;
    out->v.head<3>() = (1.0 - sv.s) * v_prev + sd * d;
    return;
  }
  out->v.setZero();
  out->a.setZero();
  if (seg->duration <= 0.0 || t >= seg->t0 + seg->duration) {
    out->p = seg->p1;
    out->q = seg->q1;
    return;
  }
  const double T = seg->duration;
  const ScalingValue sv = EvaluateScaling(scaling_, (t - seg->t0) / T);
  const Vector3 dp = seg->p1 - seg->p0;
  out->p = seg->p0 + sv.s * dp;
  out->q = (ExpRot(sv.s * seg->rotvec_W) * seg->q0).normalized();  // slerp with the same s(t)
  const double sd = sv.ds / T, sdd = sv.dds / (T * T);
  out->v.head<3>() = sd * dp;
  out->v.tail<3>() = sd * seg->rotvec_W;  // fixed axis in world: omega = phi * s_dot
  out->a.head<3>() = sdd * dp;
  out->a.tail<3>() = sdd * seg->rotvec_W;
}

}  // namespace orbitank
