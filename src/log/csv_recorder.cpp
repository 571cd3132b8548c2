#include "orbitank/log/csv_recorder.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "orbitank/common/error.hpp"

namespace orbitank {

CsvRecorder::~CsvRecorder() { Close(); }

namespace {

const std::string& UnitOf(const CsvRecorder::Units& units, std::size_t i, const std::string& name) {
  static const std::string kNone;
  ORBITANK_THROW_UNLESS(units.size() <= 1 || i < units.size(), "CsvRecorder: columns '", name,
                        "' have ", units.size(), " units for more columns");
  return units.empty() ? kNone : units.size() == 1 ? units[0] : units[i];
}

}  // namespace

int CsvRecorder::AddColumn(const std::string& name, const std::string& unit) {
  ORBITANK_THROW_UNLESS(file_ == nullptr, "CsvRecorder: column '", name, "' added after Open()");
  names_.push_back(name);
  units_.push_back(unit);
  values_.push_back(0.0);
  digits_.push_back(kDigits);
  return static_cast<int>(names_.size()) - 1;
}

int CsvRecorder::AddColumns(const std::string& name, int count, int first_index,
                            const Units& units) {
  const int first = static_cast<int>(names_.size());
  for (int i = 0; i < count; ++i)
    AddColumn(name + "_" + std::to_string(first_index + i),
              UnitOf(units, static_cast<std::size_t>(i), name));
  return first;
}

int CsvRecorder::AddColumns(const std::string& name, const std::vector<std::string>& suffixes,
                            const Units& units) {
  const int first = static_cast<int>(names_.size());
  for (std::size_t i = 0; i < suffixes.size(); ++i)
    AddColumn(name + "_" + suffixes[i], UnitOf(units, i, name));
  return first;
}

void CsvRecorder::SetDigits(int first_column, int count, int digits) {
  ORBITANK_THROW_UNLESS(file_ == nullptr, "CsvRecorder: digits set after Open()");
  ORBITANK_THROW_UNLESS(first_column >= 0 && count >= 0 &&
                            static_cast<std::size_t>(first_column + count) <= digits_.size(),
                        "CsvRecorder: digits for columns ", first_column, "..",
                        first_column + count - 1, " of ", digits_.size());
  ORBITANK_THROW_UNLESS(digits >= 1 && digits <= kMaxDigits, "CsvRecorder: ", digits,
                        " significant digits (1..", kMaxDigits, ")");
  for (int i = 0; i < count; ++i) digits_[static_cast<std::size_t>(first_column + i)] = digits;
}

std::string CsvRecorder::UnitsCsv() const {
  std::string out = "column,unit\n";
  for (std::size_t i = 0; i < names_.size(); ++i) out += names_[i] + "," + units_[i] + "\n";
  return out;
}

void CsvRecorder::Open(const std::string& path) {
  Close();
  file_ = std::fopen(path.c_str(), "w");
  ORBITANK_THROW_UNLESS(file_ != nullptr, path,
                        ": cannot create the CSV log: ", std::strerror(errno));
  path_ = path;
  std::string header;
  for (std::size_t i = 0; i < names_.size(); ++i) header += (i ? "," : "") + names_[i];
  header += "\n";
  write_error_.clear();
  if (std::fputs(header.c_str(), file_) < 0) Fail();
  line_.assign(names_.size() * 26 + 2, '\0');  // 24 chars per number at most + separators
  rows_ = 0;
}

void CsvRecorder::WriteRow() {
  if (file_ == nullptr) return;
  char* p = line_.data();
  char* const end = line_.data() + line_.size();
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (i > 0) *p++ = ',';
    const double v = values_[i];
    // std::to_chars(general, d) writes what printf's "%.<d>g" writes, about 5x faster (this loop
    // was about 5 % of a run's time). line_ holds 24 characters per number, as "%.17g" needs.
    if (std::isfinite(v)) {
      p = std::to_chars(p, end, v, std::chars_format::general, digits_[i]).ptr;
    } else {
      std::memcpy(p, "nan", 3);
      p += 3;
    }
  }
  *p++ = '\n';
  const auto size = static_cast<std::size_t>(p - line_.data());
  if (std::fwrite(line_.data(), 1, size, file_) != size) Fail();
  ++rows_;
}

void CsvRecorder::Close() {
  if (file_ != nullptr) {
    if (std::fflush(file_) != 0) Fail();
    if (std::fclose(file_) != 0) Fail();
    file_ = nullptr;
  }
}

void CsvRecorder::Fail() {
  // Allocates once, on the first failure only (the row loop stays allocation-free otherwise).
  if (write_error_.empty()) write_error_ = path_ + ": cannot write: " + std::strerror(errno);
}

}  // namespace orbitank
