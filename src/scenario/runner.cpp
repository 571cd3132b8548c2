#include "orbitank/scenario/runner.hpp"

#include <Eigen/Eigenvalues>

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/log/csv_recorder.hpp"
#include "orbitank/plant/modal_frequency.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"
#include "orbitank/scenario/motion_check.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "orbitank/scenario/trajectory.hpp"
#include "orbitank/scenario/verdict.hpp"
#include "passivity_probe.hpp"
#include "scenario_build.hpp"

namespace orbitank {

namespace fs = std::filesystem;

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kInterrupted: return "interrupted";
    case RunStatus::kDiverged: return "diverged";
  }
  return "?";
}

bool RunResult::all_checks_pass() const {
  for (const auto& c : checks)
    if (!c.pass) return false;
  return true;
}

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

Vector3 RotationVector(const Quaternion& q) {
  Eigen::AngleAxisd aa(q.normalized());
  double a = aa.angle();
  Vector3 axis = aa.axis();
  if (a > M_PI) {
    a -= 2.0 * M_PI;
  }
  return axis * a;
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  ORBITANK_THROW_UNLESS(static_cast<bool>(out), path, ": cannot write");
  out << text;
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

}  // namespace

Trajectory PlanTrajectory(const Scenario& s, const Robot& robot) {
  const Model& model = robot.model;
  VectorX q_full0 = model.Neutral();
  q_full0.segment(model.joint_q_offset(), model.njoints) = robot.q_home;
  Data data0(model);
  ForwardKinematics(model, data0, q_full0);
  const Isometry3 X_tcp0 = data0.X_WF[static_cast<std::size_t>(model.tcp_frame)];
  const VectorX limit = robot.SoftVelocityLimit() * s.trajectory.joint_velocity_scale;
  return Trajectory::Build(s.trajectory, X_tcp0, [&](const Trajectory& t) {
    return JointSpeedRatio(robot, q_full0, limit, t);
  });
}

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  RunResult result;
  result.scenario = scenario;
  const Scenario& s = result.scenario;

  // --- setup (may throw ConfigError) -----------------------------------------------------------
  const Robot robot = BuildRobot(s);
  const Model& model = robot.model;
  const int n = model.njoints;
  const int tcp = model.tcp_frame;
  result.njoints = n;

  // Start pose of the TCP on the nominal model at rest.
  VectorX q_full0 = model.Neutral();
  q_full0.segment(model.joint_q_offset(), n) = robot.q_home;
  Data data0(model);
  ForwardKinematics(model, data0, q_full0);
  const Isometry3 X_tcp0 = data0.X_WF[static_cast<std::size_t>(tcp)];

  Robot plant_robot = robot;
  ApplyRandomPerturbation(s, &plant_robot);
  PlantOptions plant_options = MakePlantOptions(s, robot, X_tcp0);
  ChooseSubsteps(s, plant_robot, &plant_options, &result);
  Plant plant(plant_robot, plant_options);
  plant.Reset(plant.RestState(robot.q_home));

  // The controller by name (controller.type); the cascade's reference and diagnostics feed the
  // log, another controller logs empty diagnostics.
  const std::unique_ptr<Controller> controller = MakeController(s, robot);
  auto* cascade = dynamic_cast<ControlCascade*>(controller.get());
  const CascadeDiagnostics no_diagnostics;

  const Trajectory traj = PlanTrajectory(s, robot);
  RequireExecutableMotion(s, robot, traj);
  if (s.thresholds.allow_unexecutable_motion) result.motion_problem = MotionProblem(s, robot, traj);
  result.trajectory_stretch = traj.stretch();
  result.trajectory_end = traj.end_time();

  StepInfo step;
  if (traj.is_step()) {
    step.active = true;
    step.t_step = traj.segments().front().t0;
    step.p_from = traj.segments().front().p0;
    step.p_to = traj.segments().front().p1;
  }
  MetricsAccumulator metrics(s.metrics, step);
  PassivityBook passivity;
  const CascadeParams* cascade_params = CascadeOf(s);  // the torque loop (11) of the cascade
  const VectorX one_plus_kt =
      VectorX::Ones(n) + (cascade_params ? cascade_params->torque.k_T : VectorX::Zero(n));
  const PassivityProbe probe(
      robot.MotorInertia().cwiseQuotient(one_plus_kt),
      (cascade_params ? cascade_params->torque.k_S : VectorX::Zero(n)).cwiseQuotient(one_plus_kt),
      plant.robot().Stiffness());

  // --- outputs -------------------------------------------------------------------------------
  CsvRecorder csv;
  const std::vector<std::string> xyz = {"x", "y", "z"}, xyzw = {"x", "y", "z", "w"},
                                 w6 = {"fx", "fy", "fz", "tx", "ty", "tz"},
                                 e6 = {"x", "y", "z", "rx", "ry", "rz"};
  const int c_t = csv.AddColumn("t");
  const int c_pd = csv.AddColumns("p_des", xyz), c_qd = csv.AddColumns("quat_des", xyzw);
  const int c_pdr = csv.AddColumns("p_des_rel", xyz), c_pr = csv.AddColumns("p_rel", xyz);
  const int c_p = csv.AddColumns("p", xyz), c_q = csv.AddColumns("quat", xyzw);
  const int c_ep = csv.AddColumns("e_p", xyz), c_er = csv.AddColumns("e_rot", xyz);
  const int c_epn = csv.AddColumn("e_p_norm"), c_ern = csv.AddColumn("e_rot_angle");
  const int c_ce = csv.AddColumns("ctrl_e", e6), c_ced = csv.AddColumns("ctrl_edot", e6);
  const int c_qj = csv.AddColumns("q", n), c_dq = csv.AddColumns("dq", n);
  const int c_th = csv.AddColumns("theta", n), c_dth = csv.AddColumns("dtheta", n);
  const int c_tau = csv.AddColumns("tau", n), c_u = csv.AddColumns("u", n);
  const int c_taud = csv.AddColumns("tau_d", n), c_tfh = csv.AddColumns("tau_f_hat", n);
  const int c_tf = csv.AddColumns("tau_f", n);
  const int c_T = csv.AddColumn("tank_T"), c_Tin = csv.AddColumn("tank_inflow"),
            c_Tout = csv.AddColumn("tank_outflow"), c_gam = csv.AddColumn("tank_gamma"),
            c_sig = csv.AddColumn("tank_sigma"), c_Ein = csv.AddColumn("tank_E_in"),
            c_Eout = csv.AddColumn("tank_E_out"), c_Edef = csv.AddColumn("tank_deficit");
  const int c_F = csv.AddColumns("F_ext", w6), c_Fc = csv.AddColumns("F_c", w6);
  const int c_bp = csv.AddColumns("base_p", xyz), c_bq = csv.AddColumns("base_quat", xyzw);
  const int c_br = csv.AddColumns("base_rot", xyz), c_bra = csv.AddColumn("base_rot_angle");
  const int c_V1k = csv.AddColumn("V1_kinetic"), c_V1p = csv.AddColumn("V1_potential"),
            c_V = csv.AddColumn("storage"), c_W = csv.AddColumn("port_work"),
            c_pm = csv.AddColumn("passivity_margin"), c_tm = csv.AddColumn("true_energy_margin");
  const int c_Kmin = csv.AddColumn("Kc_eig_min"), c_Kmax = csv.AddColumn("Kc_eig_max"),
            c_KmK = csv.AddColumn("Kc_minus_Kconst_min_eig");
  const int c_Etot = csv.AddColumn("E_plant"), c_Eact = csv.AddColumn("E_actuator_work"),
            c_Efr = csv.AddColumn("E_friction"), c_Eext = csv.AddColumn("E_external_work"),
            c_Eres = csv.AddColumn("E_balance_residual");
  const int c_st = csv.AddColumn("control_status"), c_ct = csv.AddColumn("compute_us");

  if (!options.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    ORBITANK_THROW_UNLESS(!ec, options.out_dir, ": cannot create the output folder: ", ec.message());
    result.out_dir = options.out_dir;
    result.csv_path = (fs::path(options.out_dir) / "timeseries.csv").string();
    result.summary_path = (fs::path(options.out_dir) / "summary.json").string();
    result.scenario_path = (fs::path(options.out_dir) / "scenario.yaml").string();
    // Relative model paths are made absolute, so the copy in out_dir repeats the run from anywhere.
    Scenario resolved = s;
    if (!resolved.model.urdf.empty()) {
      resolved.model.urdf = fs::absolute(ResolvePath(s, s.model.urdf)).string();
      resolved.model.yaml = fs::absolute(ResolvePath(s, s.model.yaml)).string();
    }
    WriteText(result.scenario_path, ScenarioToYaml(resolved));
    csv.Open(result.csv_path);
  }

  // --- loop (no exceptions from here on) ----------------------------------------------------------
  const double dt = plant.control_dt();
  const long ticks = std::lround(s.duration / dt);
  const long log_every = std::max(1L, std::lround(s.controller.rate_hz / s.output.log_rate_hz));
  const long progress_every = std::max(1L, std::lround(0.25 / dt));
  const bool impedance = ImpedanceMode(s);
  const bool tank = ActiveTank(s) != nullptr;

  Measurement meas;
  meas.Resize(n);
  Command cmd;
  cmd.Resize(n);
  plant.Sense(&meas);
  controller->Activate(meas);
  PoseReference ref;
  CartesianReference cref;
  MetricSample sample;
  const Quaternion q_base0(plant.data().X_WB[0].rotation());
  double t_prev = -1.0;

  result.status = RunStatus::kCompleted;
  for (long k = 0; k <= ticks; ++k) {
    const double t = plant.time();
    traj.Evaluate(t, &ref);
    cref.X_WD.linear() = ref.q.toRotationMatrix();
    cref.X_WD.translation() = ref.p;
    cref.V_D = ref.v;
    cref.A_D = ref.a;
    if (cascade != nullptr) cascade->SetCartesianReference(cref);

    plant.Sense(&meas);
    const auto c0 = Clock::now();
    const std::uint32_t cstat = controller->Update(meas, dt, &cmd);
    const double compute = std::chrono::duration<double>(Clock::now() - c0).count();
    const CascadeDiagnostics& d = cascade != nullptr ? cascade->diagnostics() : no_diagnostics;

    // Ground truth at time t.
    const Data& pd = plant.data();
    const Isometry3& X = pd.X_WF[static_cast<std::size_t>(tcp)];
    const Isometry3& X_B = pd.X_WB[0];
    const Vector6 F_ext = plant.ExternalWrenchOnTcp();
    sample.t = t;
    sample.p_des = ref.p;
    sample.q_des = ref.q;
    sample.p = X.translation();
    sample.q = Quaternion(X.rotation());
    sample.u = &cmd.u;
    sample.tau = &plant.joint_torque();
    sample.has_tank = impedance && tank;
    sample.tank_energy = d.tank_energy;
    double storage = 0.0, port = 0.0;
    if (impedance) {
      // (38) with the tank; (31) with the actual K_c(q) without it.
      storage = tank ? d.V1 : d.V1_kinetic + 0.5 * d.e_x.dot(d.K_c * d.e_x);
      port = d.e_dot.dot(F_ext);
    }
    sample.storage = storage;
    sample.port_power = port;
    sample.F_ext = F_ext;
    sample.q_base = Quaternion(X_B.rotation());
    sample.p_base = X_B.translation();
    sample.compute_time = compute;
    sample.reference_jump = false;
    for (const auto& seg : traj.segments())
      if (seg.duration <= 0.0 && t_prev < seg.t0 && seg.t0 <= t) sample.reference_jump = true;
    t_prev = t;
    metrics.Add(sample);
    passivity.Add(probe.Sample(t, impedance, tank, d, plant, ref.v, storage, port,
                               sample.reference_jump));

    const double ep = (sample.p - sample.p_des).norm();
    const bool non_finite = !std::isfinite(ep) || !cmd.u.allFinite();
    CountStatus(cstat, plant.state().q.segment(model.joint_q_offset(), n), model.q_lower.head(n),
                model.q_upper.head(n), non_finite, &result.status_counts);
    if (non_finite || ep > 2.0) {
      result.status = RunStatus::kDiverged;
      result.message = "TCP error " + std::to_string(ep) + " m at t = " + std::to_string(t) +
                       " s (runaway or non-finite)";
    }

    if (csv.is_open() && (k % log_every == 0 || result.status != RunStatus::kCompleted)) {
      const auto& st = plant.state();
      csv.Set(c_t, t);
      csv.Set(c_pd, ref.p);
      csv.Set(c_qd, ref.q.coeffs());
      csv.Set(c_p, sample.p);
      csv.Set(c_pdr, ref.p - X_tcp0.translation());
      csv.Set(c_pr, sample.p - X_tcp0.translation());
      csv.Set(c_q, sample.q.coeffs());
      csv.Set(c_ep, sample.p - sample.p_des);
      csv.Set(c_er, RotationVector(sample.q * ref.q.conjugate()));
      csv.Set(c_epn, ep);
      csv.Set(c_ern, RotationAngle(ref.q, sample.q));
      csv.Set(c_ce, d.e_x);
      csv.Set(c_ced, d.e_dot);
      csv.Set(c_qj, st.q.segment(model.joint_q_offset(), n));
      csv.Set(c_dq, st.v.segment(model.joint_v_offset(), n));
      csv.Set(c_th, st.theta);
      csv.Set(c_dth, st.dtheta);
      csv.Set(c_tau, plant.joint_torque());
      csv.Set(c_u, cmd.u);
      if (d.tau_d.size() == n) csv.Set(c_taud, d.tau_d);
      if (d.tau_f_hat.size() == n) csv.Set(c_tfh, d.tau_f_hat);
      csv.Set(c_tf, plant.friction_torque());
      csv.Set(c_T, d.tank_energy);
      csv.Set(c_Tin, d.tank_inflow);
      csv.Set(c_Tout, d.tank_outflow);
      csv.Set(c_gam, d.gamma);
      csv.Set(c_sig, d.sigma);
      csv.Set(c_Ein, d.tank_energy_in);
      csv.Set(c_Eout, d.tank_energy_out);
      csv.Set(c_Edef, d.tank_deficit);
      csv.Set(c_F, F_ext);
      csv.Set(c_Fc, d.F_c);
      csv.Set(c_bp, X_B.translation());
      csv.Set(c_bq, sample.q_base.coeffs());
      const Vector3 br = RotationVector(sample.q_base * q_base0.conjugate());
      csv.Set(c_br, br);
      csv.Set(c_bra, br.norm());
      csv.Set(c_V1k, d.V1_kinetic);
      csv.Set(c_V1p, d.V1_potential);
      csv.Set(c_V, storage);
      csv.Set(c_W, metrics.port_work());
      csv.Set(c_pm, impedance ? metrics.current_margin() : 0.0);
      csv.Set(c_tm, impedance ? passivity.true_margin_now() : 0.0);
      // Eigenvalues for the log only: computed here, outside the real-time control step.
      const Eigen::SelfAdjointEigenSolver<Matrix6> eig_K(d.K_c, Eigen::EigenvaluesOnly);
      const Eigen::SelfAdjointEigenSolver<Matrix6> eig_dK(d.K_c - d.K_c_const, Eigen::EigenvaluesOnly);
      csv.Set(c_Kmin, eig_K.eigenvalues()[0]);
      csv.Set(c_Kmax, eig_K.eigenvalues()[5]);
      csv.Set(c_KmK, eig_dK.eigenvalues()[0]);
      const EnergyLedger& E = plant.energy();
      csv.Set(c_Etot, E.Total());
      csv.Set(c_Eact, E.actuator_work);
      csv.Set(c_Efr, E.friction_dissipation);
      csv.Set(c_Eext, E.external_work);
      csv.Set(c_Eres, E.Residual());
      csv.Set(c_st, static_cast<double>(cstat));
      csv.Set(c_ct, compute * 1e6);
      csv.WriteRow();
    }
    if (result.status != RunStatus::kCompleted) break;
    if (options.progress && k % progress_every == 0)
      options.progress({t, s.duration, std::chrono::duration<double>(Clock::now() - wall0).count()});
    if (options.interrupt != nullptr && options.interrupt->load(std::memory_order_relaxed)) {
      result.status = RunStatus::kInterrupted;
      result.message = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
    if (k == ticks) break;  // the last sample is logged, no step beyond the duration
    const PlantStatus ps = plant.Step(cmd);
    if (ps != PlantStatus::kOk) {
      result.status = RunStatus::kDiverged;
      result.message = std::string("plant: ") + ToString(ps) + ": " + std::string(plant.last_error()) +
                       " (t = " + std::to_string(plant.time()) + " s)";
      break;
    }
  }
  csv.Close();
  result.csv_rows = csv.rows();
  result.metrics = metrics.Result();
  if (!impedance) {
    result.metrics.passivity_margin = Metrics::kNaN;
    result.metrics.min_tank_energy = Metrics::kNaN;
    result.metrics.final_tank_energy = Metrics::kNaN;
  }
  result.passivity = passivity.Result();
  result.checks = EvaluateThresholds(s.thresholds, result.metrics);
  AppendVerdictChecks(s, result.passivity, result.status_counts, result.metrics, &result.checks);
  result.wall_time = std::chrono::duration<double>(Clock::now() - wall0).count();
  if (!result.summary_path.empty()) {
    try {
      WriteText(result.summary_path, SummaryJson(result));
    } catch (const ConfigError& e) {
      if (result.message.empty()) result.message = e.what();
    }
  }
  return result;
}

}  // namespace orbitank
