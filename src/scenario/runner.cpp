#include "orbitank/scenario/runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "orbitank/common/atomic_file.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "orbitank/scenario/verdict.hpp"
#include "passivity_probe.hpp"
#include "run_log.hpp"
#include "run_setup.hpp"
#include "scenario_build.hpp"

namespace orbitank {

namespace fs = std::filesystem;

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted:
      return "completed";
    case RunStatus::kInterrupted:
      return "interrupted";
    case RunStatus::kDiverged:
      return "diverged";
  }
  return "?";
}

bool RunResult::all_checks_pass() const {
  for (const auto& c : checks)
    if (!c.pass) return false;
  return true;
}

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

void WriteText(const std::string& path, const std::string& text) {
  WriteFileAtomically(path, text);  // OutputError if refused: never a partial file
}

/// Creates out_dir, sets the result's file paths and writes scenario.yaml there.
void PrepareOutputs(const std::string& out_dir, RunResult* result) {
  const Scenario& s = result->scenario;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw OutputError(out_dir + ": cannot create the output folder: " + ec.message());
  // An earlier run's summary next to this run's new CSV would claim its results (a run killed
  // with SIGKILL writes none): it goes first.
  fs::remove(fs::path(out_dir) / "summary.json", ec);
  if (ec) throw OutputError(out_dir + "/summary.json: cannot remove: " + ec.message());
  result->out_dir = out_dir;
  result->csv_path = (fs::path(out_dir) / "timeseries.csv").string();
  result->summary_path = (fs::path(out_dir) / "summary.json").string();
  result->scenario_path = (fs::path(out_dir) / "scenario.yaml").string();
  // Relative model paths are made absolute, so the copy in out_dir repeats the run from anywhere.
  Scenario resolved = s;
  if (!resolved.model.urdf.empty()) {
    resolved.model.urdf = fs::absolute(ResolvePath(s, s.model.urdf)).string();
    resolved.model.yaml = fs::absolute(ResolvePath(s, s.model.yaml)).string();
  }
  WriteText(result->scenario_path, ScenarioToYaml(resolved));
}

/// The loop  Sense -> controller Update -> metrics and log -> Step  at the control rate. Setup
/// (the constructor, Open) may throw; Run does not.
class RunLoop {
 public:
  RunLoop(RunSetup& setup, const Scenario& s, RunResult* result)
      : s_(s),
        setup_(setup),
        plant_(*setup.plant),
        controller_(*setup.controller),
        telemetry_(controller_.telemetry()),
        result_(result),
        metrics_(s.metrics, setup.step),
        probe_(MakePassivityProbe(setup)) {
    const int n = setup.robot.model.njoints;
    meas_.Resize(n);
    cmd_.Resize(n);
    plant_.Sense(&meas_);
    controller_.Activate(meas_);
    const Quaternion q_base0(plant_.data().X_WB[0].rotation());
    log_ = std::make_unique<RunLog>(setup.robot.model, telemetry_, setup.X_tcp0, q_base0,
                                    static_cast<int>(setup.plant->faults().size()),
                                    setup.plant->options().target.enabled);
  }

  /// The CSV and its units sidecar (timeseries_units.csv next to it).
  void OpenLog(const std::string& path) {
    log_->Open(path);
    WriteText((fs::path(path).parent_path() / "timeseries_units.csv").string(), log_->UnitsCsv());
  }
  void Run(const RunOptions& options, Clock::time_point wall0);
  /// Closes the log; the metrics and the passivity margins of the run into the result.
  void Finish();

 private:
  void Observe(double t, double compute);
  void Book();
  void CheckDivergence(double t);
  bool Step();

  const Scenario& s_;
  RunSetup& setup_;
  Plant& plant_;
  Controller& controller_;
  const Telemetry* telemetry_;
  RunResult* result_;
  MetricsAccumulator metrics_;
  PassivityBook passivity_;
  const PassivityProbe probe_;
  std::unique_ptr<RunLog> log_;
  Measurement meas_;
  Command cmd_;
  CartesianReference cref_;
  TelemetrySample telemetry_sample_;
  RunTick tick_;
  double t_prev_ = -1.0;
  bool rebase_ = false;       ///< an event of this tick re-bases the storage
  bool has_storage_ = false;  ///< in any tick
};

void RunLoop::Run(const RunOptions& options, Clock::time_point wall0) {
  const double dt = plant_.control_dt();
  const long ticks = std::lround(s_.duration / dt);
  const long log_every = std::max(1L, std::lround(s_.controller.rate_hz / s_.output.log_rate_hz));
  const long progress_every = std::max(1L, std::lround(0.25 / dt));
  const Trajectory& traj = *setup_.trajectory;
  result_->status = RunStatus::kCompleted;
  for (long k = 0; k <= ticks; ++k) {
    const double t = plant_.time();
    // Timed events first: this tick's Update already runs with the change.
    rebase_ = setup_.events.Apply(k, controller_) > 0 && setup_.events.RebasesStorage(k);
    traj.Evaluate(t, &tick_.ref);
    cref_.X_WD.linear() = tick_.ref.q.toRotationMatrix();
    cref_.X_WD.translation() = tick_.ref.p;
    cref_.V_D = tick_.ref.v;
    cref_.A_D = tick_.ref.a;
    controller_.SetCartesianReference(cref_);

    plant_.Sense(&meas_);
    const auto c0 = Clock::now();
    tick_.status = controller_.Update(meas_, dt, &cmd_);
    Observe(t, Seconds(Clock::now() - c0));
    setup_.events.Observe(k, t, cmd_.u, tick_.sample.p - tick_.sample.p_des);
    tick_.events = setup_.events.applied();
    Book();
    CheckDivergence(t);
    const bool stopped = result_->status != RunStatus::kCompleted;
    // The last tick too: the log ends at the duration whatever the log's rate.
    if (log_->is_open() && (k % log_every == 0 || k == ticks || stopped))
      log_->Write(tick_, plant_, metrics_);
    if (stopped) break;
    if (options.progress && k % progress_every == 0)
      options.progress({t, s_.duration, Seconds(Clock::now() - wall0)});
    if (options.interrupt != nullptr && options.interrupt->load(std::memory_order_relaxed)) {
      result_->status = RunStatus::kInterrupted;
      result_->message = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
    if (k == ticks) break;  // the last sample is logged, no step beyond the duration
    if (!Step()) break;
  }
}

/// The tick as the metrics see it: ground truth of the plant at time t, the command, and the
/// controller's storage and port.
void RunLoop::Observe(double t, double compute) {
  if (telemetry_ != nullptr) telemetry_->Sample(&telemetry_sample_);
  const TelemetrySample& ts = telemetry_sample_;
  const Data& pd = plant_.data();
  const Isometry3& X = pd.X_WF[static_cast<std::size_t>(setup_.robot.model.tcp_frame)];
  const Isometry3& X_B = pd.X_WB[0];
  MetricSample& m = tick_.sample;
  m.t = t;
  m.p_des = tick_.ref.p;
  m.q_des = tick_.ref.q;
  m.p = X.translation();
  m.q = Quaternion(X.rotation());
  m.u = &cmd_.u;
  m.tau = &plant_.joint_torque();
  m.has_tank = ts.has_tank;
  m.tank_energy = ts.tank_energy;
  m.F_ext = plant_.ExternalWrenchOnTcp();
  m.storage = ts.has_storage ? ts.storage : 0.0;
  m.port_power = ts.has_storage ? ts.port_velocity.dot(m.F_ext) : 0.0;
  m.q_base = Quaternion(X_B.rotation());
  m.p_base = X_B.translation();
  m.compute_time = compute;
  m.reference_jump = rebase_;  // a tank switched on/off: the storage changes its definition
  for (const auto& seg : setup_.trajectory->segments())
    if (seg.duration <= 0.0 && t_prev_ < seg.t0 && seg.t0 <= t) m.reference_jump = true;
  t_prev_ = t;
  tick_.has_storage = ts.has_storage;
  has_storage_ = has_storage_ || ts.has_storage;
}

/// The tick into the metrics and the passivity books.
void RunLoop::Book() {
  metrics_.Add(tick_.sample);
  passivity_.Add(probe_.Sample(tick_.sample.t, telemetry_sample_, plant_, tick_.ref.v,
                               tick_.sample.port_power, tick_.sample.reference_jump));
  tick_.true_margin = tick_.has_storage ? passivity_.true_margin_now() : 0.0;
}

/// Counts the tick's exceptional states; a non-finite or runaway TCP error stops the run.
void RunLoop::CheckDivergence(double t) {
  const double ep = (tick_.sample.p - tick_.sample.p_des).norm();
  const bool non_finite = !std::isfinite(ep) || !cmd_.u.allFinite();
  const Model& model = setup_.robot.model;
  const int n = model.njoints;
  CountStatus(tick_.status, plant_.state().q.segment(model.joint_q_offset(), n),
              model.q_lower.head(n), model.q_upper.head(n), non_finite, &result_->status_counts);
  if (non_finite || ep > 2.0) {
    result_->status = RunStatus::kDiverged;
    result_->message = "TCP error " + std::to_string(ep) + " m at t = " + std::to_string(t) +
                       " s (runaway or non-finite)";
  }
}

bool RunLoop::Step() {
  const PlantStatus ps = plant_.Step(cmd_);
  if (ps == PlantStatus::kOk) return true;
  result_->status = RunStatus::kDiverged;
  result_->message = std::string("plant: ") + ToString(ps) + ": " +
                     std::string(plant_.last_error()) + " (t = " + std::to_string(plant_.time()) +
                     " s)";
  return false;
}

void RunLoop::Finish() {
  log_->Close();
  result_->csv_rows = log_->rows();
  result_->output_error = log_->write_error();
  Metrics& m = result_->metrics;
  m = metrics_.Result();
  if (!has_storage_) {  // no storage, no tank: the margin and the tank metrics are undefined
    m.passivity_margin = Metrics::kNaN;
    m.min_tank_energy = Metrics::kNaN;
    m.final_tank_energy = Metrics::kNaN;
  }
  result_->passivity = passivity_.Result();
  result_->events = setup_.events.outcomes();
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  const auto wall0 = Clock::now();
  RunResult result;
  result.scenario = scenario;
  const Scenario& s = result.scenario;

  // --- setup (may throw ConfigError) -----------------------------------------------------------
  RunSetup setup = BuildRunSetup(s, &result);
  result.njoints = setup.robot.model.njoints;
  result.trajectory_stretch = setup.trajectory->stretch();
  result.trajectory_end = setup.trajectory->end_time();
  RunLoop loop(setup, s, &result);
  if (!options.out_dir.empty()) {
    PrepareOutputs(options.out_dir, &result);
    try {
      loop.OpenLog(result.csv_path);
    } catch (const ConfigError& e) {
      throw OutputError(e.what());
    }
  }

  // --- loop (no exceptions from here on) ------------------------------------------------------
  loop.Run(options, wall0);
  loop.Finish();
  result.checks = EvaluateThresholds(s.thresholds, result.metrics);
  AppendVerdictChecks(s, result.passivity, result.status_counts, result.metrics, &result.checks);
  AppendEventChecks(s.thresholds, result.events, &result.checks);
  result.wall_time = Seconds(Clock::now() - wall0);
  if (!result.summary_path.empty()) {
    try {
      WriteText(result.summary_path, SummaryJson(result));
    } catch (const OutputError& e) {
      if (result.output_error.empty()) result.output_error = e.what();
    }
  }
  return result;
}

}  // namespace orbitank
