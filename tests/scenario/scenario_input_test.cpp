// Strict scenario input: what yaml-cpp would accept silently is an error (duplicate keys, empty
// files, unclosed quotes), input size is bounded, names cannot leave the output folder, and
// NAME/VARIANT loads one variant (scenario_yaml.hpp).
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& yaml) {
  try {
    LoadScenarioString(yaml, "in.yaml", "");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

std::string LoadError(const std::string& arg, const std::vector<std::string>& sets = {}) {
  try {
    LoadScenario(arg, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for " << arg;
  return "";
}

void ExpectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

/// A scratch folder of this process.
fs::path Scratch() {
  const fs::path dir = fs::temp_directory_path() / ("orbitank_input_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

TEST(ScenarioInput, DuplicateKeysAreErrors) {
  // yaml-cpp keeps the first value: this ran 0.3 s.
  ExpectContains(ErrorOf("name: a\nduration: 0.3\nduration: 2.0\n"),
                 "in.yaml:3:1: duration: duplicate key (first given at line 2)");
  ExpectContains(ErrorOf("name: a\ncontroller: {tank: {epsilon: 0.1, epsilon: 0.2}}\n"),
                 "epsilon: duplicate key");
  ExpectContains(ErrorOf("name: a\nvariants:\n  v: {}\n  v: {duration: 1}\n"), "v: duplicate key");
}

TEST(ScenarioInput, EmptyAndCommentOnlyFilesAreErrors) {
  for (const char* text : {"", "# only a comment\n", "\n\n", "~\n"})
    ExpectContains(ErrorOf(text), "in.yaml: the file has no keys");
  const fs::path f = Scratch() / "empty.yaml";
  std::ofstream(f) << "# nothing here\n";
  ExpectContains(LoadError(f.string()), "the file has no keys");
}

TEST(ScenarioInput, UnclosedQuotesAreSyntaxErrors) {
  // yaml-cpp ran the quote on to the end of the file and reported a bad name.
  ExpectContains(ErrorOf("name: 'abc\nduration: 1\n"),
                 "in.yaml:1:7: YAML syntax error: the quote ' opened here is never closed");
  ExpectContains(ErrorOf("name: a\ndescription: \"abc\nduration: 1\n"), "in.yaml:2:14:");
  // Escaped quotes inside closed ones are fine.
  const auto runs =
      LoadScenarioString("name: a\ndescription: 'it''s \"x\"'\nfigure: \"a \\\" b\"\n", "ok.yaml");
  EXPECT_EQ(runs.front().description, "it's \"x\"");
  EXPECT_EQ(runs.front().figure, "a \" b");
}

TEST(ScenarioInput, InputSizeIsBounded) {
  const std::string big = "name: a\n" + std::string(kMaxScenarioBytes, '#') + "\n";
  ExpectContains(ErrorOf(big), "a scenario file may have at most 256 KiB");
  const fs::path f = Scratch() / "big.yaml";
  std::ofstream(f) << big;
  ExpectContains(LoadError(f.string()), "big.yaml: " + std::to_string(big.size()) + " bytes");
  // A file that is not a regular one (would be read forever) is refused before reading.
  ExpectContains(LoadError("/dev/zero"), "is not a regular file");
}

TEST(ScenarioInput, NamesCannotLeaveTheOutputFolder) {
  for (const char* name : {"'..'", "'.'", "a/b", "'a b'", "-x", "'..\\\\x'", "index.html",
                           "summary.json", "report.md"})
    ExpectContains(ErrorOf(std::string("name: ") + name + "\n"), "in.yaml:1:7: name: must ");
  ExpectContains(ErrorOf("name: " + std::string(65, 'a') + "\n"), "at most 64 characters");
  EXPECT_EQ(LoadScenarioString("name: a.b-c_1\n", "ok.yaml").front().name, "a.b-c_1");
  ExpectContains(ErrorOf("name: a\nvariants:\n  '..': {}\n"),
                 "in.yaml:3:3: variants...: variant name must consist of");
  // An over-long path is a clear message, not a raw filesystem error.
  const std::string e = LoadError(std::string(300, 'a') + ".yaml");
  ExpectContains(e, "File name too long");
  EXPECT_EQ(e.find("filesystem error"), std::string::npos) << e;
  ExpectContains(ErrorOf("extends: " + std::string(300, 'b') + ".yaml\n"), "File name too long");
}

TEST(ScenarioInput, EmptyVariantsSayWhatIsMissing) {
  // Was "expected a map NAME -> overrides, got a map".
  ExpectContains(ErrorOf("name: a\nvariants: {}\n"), "expected at least one variant");
  ExpectContains(ErrorOf("name: a\nvariants: [a]\n"),
                 "expected a map NAME -> overrides, got a list");
}

TEST(ScenarioInput, ExtendsDoesNotCarryThePapersFigure) {
  EXPECT_EQ(LoadBuiltinScenario("point_to_point").front().figure, "Figs. 4, 5");
  EXPECT_EQ(LoadScenarioString("extends: point_to_point\nname: mine\n", "t.yaml").front().figure,
            "");
  EXPECT_EQ(LoadScenarioString("extends: point_to_point\nfigure: again\n", "t.yaml").front().figure,
            "again");
  for (const char* derived : {"full_vs_p4", "robustness", "delay_sweep"})
    EXPECT_EQ(LoadBuiltinScenario(derived).front().figure, "") << derived;
}

TEST(ScenarioInput, OneVariantByName) {
  const auto one = LoadScenario("step_response/all_4khz");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one.front().full_name(), "step_response/all_4khz");
  ExpectContains(LoadError("step_response/nope"),
                 "no variant 'nope' (variants: multi_rate, all_4khz, table1_printed, pi_observer)");
  ExpectContains(LoadError("step_response/all_4khz/x"), "scenario file not found");
  const fs::path f = Scratch() / "two.yaml";
  std::ofstream(f) << "name: two\nvariants:\n  a: {duration: 1}\n  b: {duration: 2}\n";
  const auto b = LoadScenario(f.string() + "/b");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.front().variant, "b");
  EXPECT_EQ(b.front().duration, 2.0);
  ExpectContains(LoadError("tank_depletion/x"), "no variant 'x'");
  ExpectContains(LoadError("tank_worth/x"), "no variant 'x'");
}

}  // namespace
}  // namespace orbitank
