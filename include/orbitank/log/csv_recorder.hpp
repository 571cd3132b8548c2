// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A CSV time-series writer with named columns, for simulation logs. Columns are declared before
// Open(); afterwards Set() + WriteRow() neither allocate nor throw. Every row is written whole
// (one fwrite of a complete line), so a run stopped at any point (Ctrl-C, divergence) leaves a
// valid, truncated CSV; Close() (also called by the destructor) flushes it. Each column may carry
// its unit and its number of significant digits (6 unless set: 1 ppm, more than any plot or
// sensor resolves; poses need more, see RunLog); UnitsCsv() lists them for the log's sidecar
// (timeseries_units.csv), so the CSV itself keeps plain names that pandas, MATLAB and PlotJuggler
// read as they are.
#include <cstdio>
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

class CsvRecorder {
 public:
  CsvRecorder() = default;
  ~CsvRecorder();
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  /// Units of a block of columns: none, one for all, or one per column.
  using Units = std::vector<std::string>;

  /// Declares one column (with its unit, e.g. "m", "Nm", "1"); returns its index. Only before
  /// Open().
  int AddColumn(const std::string& name, const std::string& unit = "");
  /// Declares count columns "<name>_<first_index + i>" (or the given suffixes); returns the first.
  int AddColumns(const std::string& name, int count, int first_index = 1, const Units& units = {});
  int AddColumns(const std::string& name, const std::vector<std::string>& suffixes,
                 const Units& units = {});

  /// Significant digits of a column's values: kDigits unless set (only before Open()).
  static constexpr int kDigits = 6, kMaxDigits = 17;
  void SetDigits(int first_column, int count, int digits);

  /// Creates the file and writes the header; throws ConfigError if it cannot be created.
  void Open(const std::string& path);
  bool is_open() const { return file_ != nullptr; }

  void Set(int column, double value) { values_[static_cast<std::size_t>(column)] = value; }
  template <class Derived>
  void Set(int first_column, const Eigen::MatrixBase<Derived>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      values_[static_cast<std::size_t>(first_column + i)] = v(i);
  }
  /// Writes the current values as one row (values stay as they are). Allocation-free.
  void WriteRow();
  /// Flushes and closes (idempotent).
  void Close();

  long rows() const { return rows_; }
  /// "" while every write succeeded, else the first failure (disk full, file-size limit): the
  /// file then lacks rows and may end in a cut line. Checked by the runner after Close().
  const std::string& write_error() const { return write_error_; }
  const std::vector<std::string>& columns() const { return names_; }
  const std::vector<std::string>& units() const { return units_; }
  /// "column,unit" and one line per column (an undeclared unit is empty).
  std::string UnitsCsv() const;
  const std::string& path() const { return path_; }

 private:
  void Fail();  ///< records the first write error

  std::vector<std::string> names_, units_;
  std::vector<double> values_;
  std::vector<int> digits_;
  std::vector<char> line_;
  std::FILE* file_ = nullptr;
  std::string path_;
  long rows_ = 0;
  std::string write_error_;
};

}  // namespace orbitank
