#include "orbitank/log/csv_recorder.hpp"

#include <cmath>
#include <cstring>

#include "orbitank/common/error.hpp"

namespace orbitank {

CsvRecorder::~CsvRecorder() { Close(); }

int CsvRecorder::AddColumn(const std::string& name) {
  ORBITANK_THROW_UNLESS(file_ == nullptr, "CsvRecorder: column '", name, "' added after Open()");
  names_.push_back(name);
  values_.push_back(0.0);
  return static_cast<int>(names_.size()) - 1;
}

int CsvRecorder::AddColumns(const std::string& name, int count, int first_index) {
  const int first = static_cast<int>(names_.size());
  for (int i = 0; i < count; ++i) AddColumn(name + "_" + std::to_string(first_index + i));
  return first;
}

int CsvRecorder::AddColumns(const std::string& name, const std::vector<std::string>& suffixes) {
  const int first = static_cast<int>(names_.size());
  for (const auto& s : suffixes) AddColumn(name + "_" + s);
  return first;
}

void CsvRecorder::Open(const std::string& path) {
  Close();
  file_ = std::fopen(path.c_str(), "w");
  ORBITANK_THROW_UNLESS(file_ != nullptr, path, ": cannot create the CSV log: ", std::strerror(errno));
  path_ = path;
  std::string header;
  for (std::size_t i = 0; i < names_.size(); ++i) header += (i ? "," : "") + names_[i];
  header += "\n";
  std::fputs(header.c_str(), file_);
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
    int w;
    if (std::isfinite(v)) {
      w = std::snprintf(p, static_cast<std::size_t>(end - p), "%.9g", v);
    } else {
      w = std::snprintf(p, static_cast<std::size_t>(end - p), "nan");
    }
    p += w;
  }
  *p++ = '\n';
  std::fwrite(line_.data(), 1, static_cast<std::size_t>(p - line_.data()), file_);
  ++rows_;
}

void CsvRecorder::Close() {
  if (file_ != nullptr) {
    std::fflush(file_);
    std::fclose(file_);
    file_ = nullptr;
  }
}

}  // namespace orbitank
