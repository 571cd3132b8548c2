#include "log_columns.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

#include "orbitank/common/error.hpp"

namespace orbitank::report {
namespace {

std::vector<std::string> SplitComma(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace

LogColumns ReadLogColumns(const std::string& csv, const std::vector<std::string>& wanted,
                          const std::vector<std::string>& optional, double min_dt) {
  std::ifstream in(csv);
  ORBITANK_THROW_UNLESS(static_cast<bool>(in), csv, ": cannot read the run's log");
  std::string line;
  ORBITANK_THROW_UNLESS(static_cast<bool>(std::getline(in, line)), csv, ": empty log");
  const std::vector<std::string> header = SplitComma(line);
  LogColumns s;
  std::vector<std::pair<std::size_t, std::vector<double>*>> picks;
  const auto pick = [&](const std::string& name, bool required) {
    if (s.has(name)) return;  // named twice
    std::size_t i = 0;
    while (i < header.size() && header[i] != name) ++i;
    ORBITANK_THROW_UNLESS(i < header.size() || !required, csv, ": no column '", name, "'");
    if (i < header.size()) picks.emplace_back(i, &s.columns[name]);
  };
  pick("t", true);
  for (const auto& name : wanted) pick(name, true);
  for (const auto& name : optional) pick(name, false);
  double t_kept = -1e300;
  std::vector<double> row, last;
  while (std::getline(in, line)) {
    row.clear();
    const char* p = line.c_str();
    while (*p != '\0') {
      char* end = nullptr;
      row.push_back(std::strtod(p, &end));
      p = (*end == ',') ? end + 1 : end;
      if (end == p && *p != '\0') break;  // malformed cell: stop the row
    }
    if (row.size() < header.size()) continue;
    if (row[picks.front().first] - t_kept >= min_dt - 1e-9) {
      t_kept = row[picks.front().first];
      for (auto& [i, col] : picks) col->push_back(row[i]);
      last.clear();
    } else {
      last = row;
    }
  }
  if (!last.empty())
    for (auto& [i, col] : picks) col->push_back(last[i]);
  ORBITANK_THROW_UNLESS(s.size() >= 1, csv, ": the log holds no sample");
  return s;
}

}  // namespace orbitank::report
