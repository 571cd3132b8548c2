// A refused write of the CSV log (a file-size limit, as a full disk) is recorded, not lost: the
// runner turns it into a failed run (orbitank exits 3).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "orbitank/log/csv_recorder.hpp"
#include "testing/files.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

TEST(CsvWriteError, AFileSizeLimitIsRecorded) {
  const fs::path f = fs::temp_directory_path() / ("orbitank_csv_limit_" + std::to_string(getpid()));
  CsvRecorder csv;
  const int c = csv.AddColumns("x", 20);
  csv.Open(f.string());
  EXPECT_EQ(csv.write_error(), "");
  {
    const testing::FileSizeLimit limit(16384);
    for (int row = 0; row < 2000; ++row) {
      csv.Set(c, static_cast<double>(row));
      csv.WriteRow();
    }
    csv.Close();
  }
  EXPECT_NE(csv.write_error().find("cannot write: File too large"), std::string::npos)
      << csv.write_error();
  fs::remove(f);
}

}  // namespace
}  // namespace orbitank
