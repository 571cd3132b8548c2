#pragma once
// Internal to the report library: named columns of a run's CSV log, read once for the replay
// data and the plots' time marks.
#include <map>
#include <string>
#include <vector>

namespace orbitank::report {

/// One vector per column read; every column has a value per kept row.
struct LogColumns {
  std::map<std::string, std::vector<double>> columns;
  const std::vector<double>& operator[](const std::string& name) const { return columns.at(name); }
  bool has(const std::string& name) const { return columns.count(name) > 0; }
  std::size_t size() const { return columns.at("t").size(); }
};

/// Reads the columns `wanted` (ConfigError if one is missing) and those of `optional` the log
/// has, keeping rows at least min_dt apart in `t` (and the last row, where a run ended or
/// stopped). Rows with fewer cells than the header (a cut last line) are skipped.
LogColumns ReadLogColumns(const std::string& csv, const std::vector<std::string>& wanted,
                          const std::vector<std::string>& optional = {}, double min_dt = 0.0);

}  // namespace orbitank::report
