#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/log/csv_recorder.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

TEST(CsvRecorder, WritesHeaderAndRowsWithoutAllocating) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "orbitank_csv_test.csv").string();
  CsvRecorder csv;
  const int t = csv.AddColumn("t");
  const int v = csv.AddColumns("v", 3);
  const int w = csv.AddColumns("w", std::vector<std::string>{"x", "y"});
  csv.SetDigits(v, 1, 9);  // v_1 with 9 significant digits, the others with the default 6
  EXPECT_THROW(csv.SetDigits(w, 3, 9), ConfigError);  // past the last column
  EXPECT_THROW(csv.SetDigits(t, 1, 0), ConfigError);
  csv.Open(path);
  EXPECT_THROW(csv.SetDigits(t, 1, 9), ConfigError);
  EXPECT_THROW(csv.AddColumn("late"), ConfigError);
  {
    testing::AllocationCounter counter;
    for (int i = 0; i < 100; ++i) {
      csv.Set(t, i * 0.5);
      csv.Set(v, Vector3(1.0 / 3.0, -2e-300, i + 2.0 / 3.0));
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
  EXPECT_EQ(line, "0,0.333333333,-2e-300,0.666667,nan,1e+20");
  int rows = 1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 100);
  EXPECT_EQ(csv.rows(), 100);
  std::filesystem::remove(path);
}

// The row formatter must write what "%.<digits>g" writes (the log's format since the first
// version, 9 digits then, 6 by default now),
// also for the extremes: -0, subnormals, the largest/smallest doubles, ties in the 9th digit,
// values that round up to the next power of ten; non-finite values as "nan".
TEST(CsvRecorder, RowsMatchPrintfG9ForAnyDouble) {
  using L = std::numeric_limits<double>;
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                1e-5,
                                1e-4,
                                123456789.0,
                                1234567890.0,
                                999999999.5,
                                9.999999995e-5,
                                0.5e-300,
                                L::denorm_min(),
                                -L::denorm_min(),
                                L::min(),
                                L::max(),
                                -L::max(),
                                L::epsilon(),
                                1.0 / 3.0,
                                2.0 / 3.0,
                                1e15,
                                1e16,
                                1e21,
                                1e22,
                                123.4565,
                                L::infinity(),
                                -L::infinity(),
                                L::quiet_NaN()};
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 4000; ++i) {
    const std::uint64_t b = bits(rng);
    double x;
    std::memcpy(&x, &b, sizeof x);  // any bit pattern: every exponent
    values.push_back(x);
  }
  std::uniform_real_distribution<double> uni(-10.0, 10.0);
  for (int i = 0; i < 4000; ++i) values.push_back(uni(rng) * std::pow(10.0, i % 40 - 20));
  const std::string path =
      (std::filesystem::temp_directory_path() / "orbitank_csv_g9.csv").string();
  for (const int digits : {CsvRecorder::kDigits, 9}) {  // the default and the poses' digits
    CsvRecorder csv;
    const int c = csv.AddColumns("x", static_cast<int>(values.size()));
    csv.SetDigits(c, static_cast<int>(values.size()), digits);
    csv.Open(path);
    for (std::size_t i = 0; i < values.size(); ++i) csv.Set(c + static_cast<int>(i), values[i]);
    csv.WriteRow();
    csv.Close();
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    std::getline(in, line);
    std::istringstream row(line);
    std::string cell;
    std::size_t i = 0;
    for (; std::getline(row, cell, ','); ++i) {
      ASSERT_LT(i, values.size());
      char expect[64];
      if (std::isfinite(values[i])) {
        std::snprintf(expect, sizeof expect, "%.*g", digits, values[i]);
      } else {
        std::snprintf(expect, sizeof expect, "nan");
      }
      EXPECT_EQ(cell, expect) << "value " << i << ", " << digits << " digits";
    }
    EXPECT_EQ(i, values.size());
  }
  std::filesystem::remove(path);
}

TEST(CsvRecorder, UnwritablePathIsAConfigError) {
  CsvRecorder csv;
  csv.AddColumn("t");
  try {
    csv.Open("/nonexistent/dir/x.csv");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.csv: cannot create the CSV log"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace orbitank
