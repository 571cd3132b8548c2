#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "orbitank/common/error.hpp"
#include "orbitank/log/csv_recorder.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

TEST(CsvRecorder, WritesHeaderAndRowsWithoutAllocating) {
  const std::string path = (std::filesystem::temp_directory_path() / "orbitank_csv_test.csv").string();
  CsvRecorder csv;
  const int t = csv.AddColumn("t");
  const int v = csv.AddColumns("v", 3);
  const int w = csv.AddColumns("w", std::vector<std::string>{"x", "y"});
  csv.Open(path);
  EXPECT_THROW(csv.AddColumn("late"), ConfigError);
  {
    testing::AllocationCounter counter;
    for (int i = 0; i < 100; ++i) {
      csv.Set(t, i * 0.5);
      csv.Set(v, Vector3(1.0 / 3.0, -2e-300, i));
      csv.Set(w, Eigen::Vector2d(std::nan(""), 1e20));
      csv.WriteRow();
    }
    EXPECT_EQ(counter.count(), 0u);
  }
  csv.Close();
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,v_1,v_2,v_3,w_x,w_y");
  std::getline(in, line);
  EXPECT_EQ(line, "0,0.333333333,-2e-300,0,nan,1e+20");
  int rows = 1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 100);
  EXPECT_EQ(csv.rows(), 100);
  std::filesystem::remove(path);
}

TEST(CsvRecorder, UnwritablePathIsAConfigError) {
  CsvRecorder csv;
  csv.AddColumn("t");
  try {
    csv.Open("/nonexistent/dir/x.csv");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.csv: cannot create the CSV log"), std::string::npos);
  }
}

}  // namespace
}  // namespace orbitank
