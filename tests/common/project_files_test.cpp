// The project's own files: the license is stated where users look for it (LICENSE, README, public
// headers), the version has one source (the CMake project) that CHANGELOG.md lists, and the
// Markdown tables of README and docs/ are not broken by a paragraph between their rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "orbitank/common/version.hpp"
#include "testing/files.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = ORBITANK_SOURCE_DIR;


TEST(ProjectFiles, LicenseIsStated) {
  const std::string license = testing::ReadText(kRoot / "LICENSE");
  EXPECT_NE(license.find("BSD 3-Clause License"), std::string::npos);
  EXPECT_NE(testing::ReadText(kRoot / "README.md").find("[LICENSE](LICENSE)"), std::string::npos);
  EXPECT_NE(testing::ReadText(kRoot / "cmake/orbitankConfig.cmake.in").find("orbitank_LICENSE \"BSD-3-Clause\""),
            std::string::npos);
  int headers = 0;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "include/orbitank")) {
    if (e.path().extension() != ".hpp") continue;
    ++headers;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "// SPDX-License-Identifier: BSD-3-Clause") << e.path();
  }
  EXPECT_GT(headers, 30);
}

TEST(ProjectFiles, VersionIsTheCMakeProjectVersion) {
  std::smatch m;
  const std::string cmake = testing::ReadText(kRoot / "CMakeLists.txt");
  ASSERT_TRUE(std::regex_search(cmake, m, std::regex(R"(project\(orbitank VERSION ([0-9.]+))")));
  EXPECT_EQ(std::string(Version()), m[1].str());
  EXPECT_NE(testing::ReadText(kRoot / "CHANGELOG.md").find("## [" + m[1].str() + "]"), std::string::npos)
      << "CHANGELOG.md has no entry for " << m[1].str();
}

TEST(ProjectFiles, MarkdownTablesAreNotSplit) {
  // A table row right after a paragraph line renders as raw text (README had one).
  std::vector<fs::path> files = {kRoot / "README.md", kRoot / "CHANGELOG.md"};
  for (const auto& e : fs::directory_iterator(kRoot / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line, prev;
    bool fence = false;
    for (int n = 1; std::getline(in, line); ++n, prev = line) {
      if (line.starts_with("```")) fence = !fence;
      const bool row = line.starts_with("|") && line.ends_with("|");
      if (fence || !row) continue;
      const bool after_text = !prev.empty() && !prev.starts_with("|");
      EXPECT_FALSE(after_text) << f << ":" << n << ": table row after a paragraph: " << line;
    }
  }
}

}  // namespace
}  // namespace orbitank
