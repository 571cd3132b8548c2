// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One row of a campaign's run table: the run's id, seed and drawn values, what the plant and
// controller were built with (read back), its metrics, status and verdict. Written as one JSON
// line (the run log, runs.jsonl) and as one CSV row (runs.csv); numbers with 17 digits, so a row
// read back is the row written, bit for bit.
#include <cstdint>
#include <string>
#include <vector>

#include "orbitank/campaign/campaign_metrics.hpp"
#include "orbitank/campaign/campaign_spec.hpp"
#include "orbitank/campaign/sampling.hpp"

namespace orbitank {

struct RunRow {
  long index = 0;
  std::string id;
  std::uint64_t seed = 0;
  std::vector<RunParameter> params;
  NamedValues applied;  ///< applied_values.hpp
  NamedValues metrics;  ///< campaign_metrics.hpp
  std::string status;   ///< completed, diverged, interrupted or error (rejected configuration)
  bool passed = false;  ///< completed and every threshold met
  std::string message;
  std::vector<std::string> failed_checks;  ///< metric names
  double wall_time = 0.0;                  ///< [s] (the one field that differs between reruns)

  /// NaN if absent.
  double Metric(const std::string& name) const;
  double Applied(const std::string& name) const;
  /// The value of a varied key as a number (NaN if not numeric or not varied).
  double Param(const std::string& key) const;
  std::string ParamText(const std::string& key) const;
  /// FAIL, PASS or the status.
  std::string Verdict() const;
};

std::string ToJsonLine(const RunRow& row);
/// Throws ConfigError naming `where` if the line is not a row.
RunRow RunRowFromJson(const std::string& line, const std::string& where);

std::string CsvHeader(const CampaignSpec& spec);
std::string CsvLine(const CampaignSpec& spec, const RunRow& row);

}  // namespace orbitank
