#pragma once
// Internal to the runner: the run's time series (timeseries.csv). The columns are the ground
// truth of the plant, the reference, the metrics' running values and the controller's
// telemetry channels (interface/telemetry.hpp), each group at its place. Declared at setup;
// Write allocates nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "orbitank/interface/telemetry.hpp"
#include "orbitank/log/csv_recorder.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/scenario/metrics.hpp"
#include "orbitank/scenario/trajectory.hpp"

namespace orbitank {

/// One control tick as the metrics and the log see it.
struct RunTick {
  PoseReference ref;
  MetricSample sample;
  bool has_storage = false;  ///< the controller's storage is defined (passivity margin)
  double true_margin = 0.0;  ///< running margin of the true-energy book [J] (0 without storage)
  std::uint32_t status = 0;  ///< ControlStatus bits of the controller's Update
  int events = 0;            ///< timed events applied up to this tick
};

class RunLog {
 public:
  /// Columns for the model's joints and the channels of telemetry (may be null).
  /// X_tcp0: the TCP's start pose (relative positions), q_base0: the base's start attitude.
  /// target: the plant has a floating target body (its pose gets columns target_p_*,
  /// target_quat_*).
  RunLog(const Model& model, const Telemetry* telemetry, const Isometry3& X_tcp0,
         const Quaternion& q_base0, int nfaults = 0, bool target = false);

  /// Creates the CSV and writes the header (ConfigError if it cannot be created).
  void Open(const std::string& path) { csv_.Open(path); }
  /// The units sidecar: "column,unit" for every column (CsvRecorder::UnitsCsv).
  std::string UnitsCsv() const { return csv_.UnitsCsv(); }
  bool is_open() const { return csv_.is_open(); }
  /// One row. Allocation-free.
  void Write(const RunTick& tick, const Plant& plant, const MetricsAccumulator& metrics);
  void Close() { csv_.Close(); }
  long rows() const { return csv_.rows(); }
  /// "" or the CSV's first refused write (CsvRecorder::write_error).
  const std::string& write_error() const { return csv_.write_error(); }

 private:
  struct Slot {  // a telemetry channel's place in the row
    int column, offset, size;
  };
  void AddChannels(TelemetryGroup group);
  void WriteChannels();

  CsvRecorder csv_;
  const Telemetry* telemetry_;
  std::vector<TelemetryChannel> channels_;
  std::vector<Slot> slots_;
  std::vector<double> values_;  ///< the telemetry's last values, in Channels() order
  int n_, nfaults_;
  Isometry3 X_tcp0_;
  Quaternion q_base0_;
  // First column of each group of the row.
  int c_t_, c_pd_, c_qd_, c_pdr_, c_pr_, c_p_, c_q_, c_ep_, c_er_, c_epn_, c_ern_;
  int c_qj_, c_dq_, c_th_, c_dth_, c_tau_, c_u_, c_tf_, c_F_;
  int c_bp_, c_bq_, c_br_, c_bra_, c_h_, c_L_, c_tp_ = -1, c_V_, c_W_, c_pm_, c_tm_;
  int c_Etot_, c_Eact_, c_Efr_, c_Eext_, c_Eres_, c_st_, c_ev_, c_ct_, c_fault_ = -1;
};

}  // namespace orbitank
