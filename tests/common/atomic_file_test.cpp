// WriteFileAtomically: the whole file or nothing; a refused write (here a file-size limit, as a
// full disk) is an OutputError that leaves the old file as it was and no temporary behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "orbitank/common/atomic_file.hpp"
#include "orbitank/common/error.hpp"
#include "testing/files.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;


class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orbitank_atomic_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesAndReplaces) {
  const fs::path f = dir_ / "summary.json";
  WriteFileAtomically(f.string(), "first");
  EXPECT_EQ(testing::ReadText(f), "first");
  WriteFileAtomically(f.string(), "second, longer");
  EXPECT_EQ(testing::ReadText(f), "second, longer");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, ARefusedWriteIsAnErrorAndKeepsTheOldFile) {
  const fs::path f = dir_ / "summary.json";
  WriteFileAtomically(f.string(), "old");
  std::string error;
  {
    // A file-size limit of 4 KiB (what a full disk does to a larger file).
    const testing::FileSizeLimit limit(4096);
    try {
      WriteFileAtomically(f.string(), std::string(100000, 'x'));
    } catch (const OutputError& e) {
      error = e.what();
    }
  }
  EXPECT_NE(error.find("summary.json: cannot write: File too large"), std::string::npos) << error;
  EXPECT_EQ(testing::ReadText(f), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1)
      << "temporary left behind";
}

TEST_F(AtomicFile, AMissingFolderIsAnError) {
  EXPECT_THROW(WriteFileAtomically((dir_ / "no" / "such.json").string(), "x"), OutputError);
}

}  // namespace
}  // namespace orbitank
