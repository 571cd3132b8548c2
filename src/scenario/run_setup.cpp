#include "run_setup.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/modal_frequency.hpp"
#include "orbitank/scenario/applied_values.hpp"
#include "orbitank/scenario/motion_check.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "scenario_build.hpp"

namespace orbitank {

namespace {

/// Largest |qdot_i| / limit_i along the trajectory, by damped differential IK on the nominal
/// model with the base held at its start pose (planning-time check, not the controller).
double JointSpeedRatio(const Robot& robot, const VectorX& q_full0, const VectorX& limit,
                       const Trajectory& traj) {
  const Model& model = robot.model;
  Data data(model);
  const int n = model.njoints, off = model.joint_v_offset(), qoff = model.joint_q_offset();
  VectorX q = q_full0;
  Matrix6X J(6, model.nv);
  PoseReference ref;
  double worst = 0.0;
  auto solve = [&](const Vector6& x) {
    const Matrix6X Ja = J.middleCols(off, n);
    Matrix6 A = Ja * Ja.transpose();
    A.diagonal().array() += 1e-6;
    return VectorX(Ja.transpose() * A.ldlt().solve(x));
  };
  for (const auto& seg : traj.segments()) {
    if (seg.duration <= 0.0) continue;
    constexpr int kSamples = 80;
    for (int k = 0; k <= kSamples; ++k) {
      traj.Evaluate(seg.t0 + seg.duration * k / kSamples, &ref);
      for (int it = 0; it < 3; ++it) {  // Newton steps onto the path
        ForwardKinematics(model, data, q);
        FrameJacobian(model, data, model.tcp_frame, ReferenceFrame::kWorld, J);
        const Isometry3& X = data.X_WF[static_cast<std::size_t>(model.tcp_frame)];
        Vector6 e;
        e.head<3>() = ref.p - X.translation();
        const Eigen::AngleAxisd aa(ref.q * Quaternion(X.rotation()).conjugate());
        e.tail<3>() = aa.axis() * aa.angle();
        if (e.norm() < 1e-9) break;
        q.segment(qoff, n) += solve(e);
      }
      ForwardKinematics(model, data, q);
      FrameJacobian(model, data, model.tcp_frame, ReferenceFrame::kWorld, J);
      const VectorX dq = solve(ref.v);
      for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(dq[i]) / limit[i]);
    }
  }
  return worst;
}

/// The plant's step from its stiffest elastic mode (modal_frequency.hpp): raised to
/// plant.max_omega_h if set, else checked (a warning beyond RK4's accurate range).
void ChooseSubsteps(const Scenario& s, const Robot& plant_robot, PlantOptions* o, RunResult* r) {
  r->omega_max = StiffestModalFrequency(plant_robot, plant_robot.q_home);
  if (s.plant.max_omega_h > 0.0)
    o->substeps = SubstepsFor(r->omega_max, o->control_rate, s.plant.max_omega_h, o->substeps);
  r->plant_substeps = o->substeps;
  r->omega_max_h = r->omega_max / (o->control_rate * o->substeps);
  constexpr double kAccurate = 0.3;  // RK4 amplitude error per step (omega h)^6 / 144 < 1e-5
  if (r->omega_max_h > kAccurate) {
    std::ostringstream w;
    w << "plant step: the stiffest elastic mode (" << r->omega_max / (2.0 * M_PI)
      << " Hz) has omega h = " << r->omega_max_h << " > " << kAccurate
      << " at plant.rate_hz = " << o->control_rate * o->substeps
      << " Hz: RK4 damps and shifts it when it is excited (set plant.max_omega_h: 0.25)";
    r->warnings.push_back(w.str());
  }
}

StepInfo StepOf(const Trajectory& traj) {
  StepInfo step;
  if (traj.is_step()) {
    step.active = true;
    step.t_step = traj.segments().front().t0;
    step.p_from = traj.segments().front().p0;
    step.p_to = traj.segments().front().p1;
  }
  return step;
}

Isometry3 TcpAtRest(const Robot& robot, VectorX* q_full0) {
  const Model& model = robot.model;
  *q_full0 = model.Neutral();
  q_full0->segment(model.joint_q_offset(), model.njoints) = robot.q_home;
  Data data0(model);
  ForwardKinematics(model, data0, *q_full0);
  return data0.X_WF[static_cast<std::size_t>(model.tcp_frame)];
}

}  // namespace

Trajectory PlanTrajectory(const Scenario& s, const Robot& robot) {
  VectorX q_full0;
  const Isometry3 X_tcp0 = TcpAtRest(robot, &q_full0);
  const VectorX limit = robot.SoftVelocityLimit() * s.trajectory.joint_velocity_scale;
  auto ratio = [&](const Trajectory& t) { return JointSpeedRatio(robot, q_full0, limit, t); };
  Trajectory traj = Trajectory::Build(s.trajectory, X_tcp0, ratio);
  // Goal events (docs/scenarios.md#events), in time order, each stretched as a segment is.
  std::vector<const EventConfig*> goals;
  for (const EventConfig& e : s.events)
    if (e.goal.size() == 3) goals.push_back(&e);
  std::stable_sort(goals.begin(), goals.end(),
                   [](const EventConfig* a, const EventConfig* b) { return *a->t < *b->t; });
  for (const EventConfig* e : goals)
    traj.AddGoal(*e->t, Eigen::Map<const Vector3>(e->goal.data()), e->goal_duration, s.trajectory);
  for (int iter = 0; iter < 6 && !goals.empty(); ++iter) {
    const double r = ratio(traj);
    if (!(r > 1.0)) break;
    traj.StretchGoals(r * 1.02);
  }
  return traj;
}

std::unique_ptr<Plant> BuildPlant(const Scenario& s, const Robot& robot, RunResult* result) {
  ORBITANK_THROW_UNLESS(robot.model.tcp_frame >= 0, robot.source, ": the robot has no TCP frame");
  ValidateScenario(s, {robot.model.njoints});
  PlantOptions options = MakePlantOptions(s);
  RunResult step;
  ChooseSubsteps(s, PlantRobot(robot, options), &options, result != nullptr ? result : &step);
  auto plant = std::make_unique<Plant>(robot, options);
  plant->Reset(plant->RestState(robot.q_home));
  return plant;
}

RunSetup BuildRunSetup(const Scenario& s, RunResult* result) {
  RunSetup r;
  r.robot = BuildRobot(s);
  const Robot& robot = r.robot;
  VectorX q_full0;
  r.X_tcp0 = TcpAtRest(robot, &q_full0);  // the TCP's start pose on the nominal model at rest

  r.plant = BuildPlant(s, robot, result);
  r.plant->SetFaults(s.faults);  // validated again for the plant's robot (F/T sensor present)

  r.controller = MakeController(s, robot);  // by name (controller.type)
  // What the run really uses, from the built objects (campaigns test it against their draws).
  result->applied = AppliedValues(robot, *r.plant, *r.controller);
  r.events = EventSchedule(s, *r.controller, r.plant->control_dt(), robot.model.njoints);

  r.trajectory = std::make_unique<Trajectory>(PlanTrajectory(s, robot));
  RequireExecutableMotion(s, robot, *r.trajectory);
  if (s.thresholds.allow_unexecutable_motion)
    result->motion_problem = MotionProblem(s, robot, *r.trajectory);
  r.step = StepOf(*r.trajectory);
  return r;
}

void CheckScenario(const Scenario& s) {
  RunResult unused;
  BuildRunSetup(s, &unused);  // robot, plant, controller and motion exactly as a run builds them
}

PassivityProbe MakePassivityProbe(const RunSetup& setup) {
  const int n = setup.robot.model.njoints;
  VectorX k_T = VectorX::Zero(n), k_S = VectorX::Zero(n);  // no torque loop: unshaped drives
  setup.controller->TorqueLoopGains(&k_T, &k_S);
  const VectorX one_plus_kt = VectorX::Ones(n) + k_T;
  const VectorX& b = setup.plant->robot().MotorInertia();
  return PassivityProbe(setup.plant->model(), b, b.cwiseQuotient(one_plus_kt),
                        k_S.cwiseQuotient(one_plus_kt), setup.plant->robot().Stiffness(),
                        setup.controller->IgnoresBaseMotion());
}

}  // namespace orbitank
