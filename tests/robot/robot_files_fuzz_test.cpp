// Damaged robot files never crash the loader: every truncation or byte mutation of the built-in
// URDF and YAML either loads into a valid model or raises ConfigError (fixed seed).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

// Returns true if it loaded; fails the test on any exception other than ConfigError.
bool LoadsOrConfigError(const std::string& urdf, const std::string& yaml) {
  try {
    const Robot r = LoadRobotFromStrings(urdf, yaml, "fuzz.urdf", "fuzz.yaml");
    r.model.Validate();
    EXPECT_EQ(static_cast<int>(r.drives.size()), r.model.njoints);
    return true;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("fuzz."), std::string::npos) << e.what();
    return false;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "non-ConfigError exception: " << e.what();
    return false;
  }
}

std::string Mutate(std::string s, std::mt19937& rng) {
  const char pool[] = "<>/\\\"'= :-[]{},.#\n\t0123456789abcxyz";
  std::uniform_int_distribution<int> what(0, 3);
  std::uniform_int_distribution<std::size_t> pick(0, sizeof(pool) - 2);
  const int edits = 1 + what(rng);
  for (int e = 0; e < edits; ++e) {
    const std::size_t p = std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
    switch (what(rng)) {
      case 0: s[p] = pool[pick(rng)]; break;                    // replace
      case 1: s.erase(p, 1 + p % 7); break;                      // delete a few bytes
      case 2: s.insert(s.begin() + static_cast<std::ptrdiff_t>(p), pool[pick(rng)]); break;
      default: s = s.substr(0, p); break;                        // truncate
    }
    if (s.empty()) s.push_back(' ');
  }
  return s;
}

TEST(RobotFilesFuzz, DamagedFilesGiveConfigErrorOrLoad) {
  const std::string urdf(*EmbeddedFile("models/caesar_like.urdf"));
  const std::string yaml(*EmbeddedFile("models/caesar_like.yaml"));
  ASSERT_TRUE(LoadsOrConfigError(urdf, yaml));
  std::mt19937 rng(12345);
  int rejected = 0;
  for (int i = 0; i < 300; ++i) rejected += !LoadsOrConfigError(Mutate(urdf, rng), yaml);
  for (int i = 0; i < 300; ++i) rejected += !LoadsOrConfigError(urdf, Mutate(yaml, rng));
  // Most random damage must be detected (a few edits land in comments or change a digit).
  EXPECT_GT(rejected, 300);
}

}  // namespace
}  // namespace orbitank
