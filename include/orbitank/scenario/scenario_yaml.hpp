// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Reading and writing scenarios as YAML (yaml-cpp).
//
// A scenario file is a map with the keys of Scenario::Visit (scenario.hpp) plus two optional ones:
//   extends: NAME_OR_PATH   start from a built-in scenario (or another file) and override it
//   variants:               map NAME -> overrides; the file then stands for one run per variant
//                           (e.g. impedance vs position mode, tank vs no tank)
// Every key is optional (defaults in scenario.hpp). Overrides "key.path=value" (CLI --set) are
// applied last, to every variant. Unknown keys, wrong types, impossible values and missing files
// throw ConfigError "<file>[:line:col]: <key.path>: <problem>".
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// Loads a scenario file; returns one Scenario per variant (or one if it has none).
/// `overrides` are "key.path=yaml_value" strings applied last.
std::vector<Scenario> LoadScenarioFile(const std::string& path,
                                       const std::vector<std::string>& overrides = {});

/// Same from text; `name` is used in messages, `base_dir` resolves relative paths.
std::vector<Scenario> LoadScenarioString(std::string_view yaml, const std::string& name,
                                         const std::string& base_dir = "",
                                         const std::vector<std::string>& overrides = {});

/// A built-in scenario by name (embedded scenarios/NAME.yaml).
std::vector<Scenario> LoadBuiltinScenario(const std::string& name,
                                          const std::vector<std::string>& overrides = {});

/// A path to a file, or else the name of a built-in scenario; either may be followed by
/// "/VARIANT" to load that variant alone (e.g. "step_response/multi_rate").
std::vector<Scenario> LoadScenario(const std::string& path_or_name,
                                   const std::vector<std::string>& overrides = {});

/// Largest scenario file (or text) read: the largest built-in one has 5 KiB; a 50 MB list would
/// take yaml-cpp minutes and gigabytes.
constexpr std::size_t kMaxScenarioBytes = 256 * 1024;

/// Longest scenario or variant name (each names an output folder).
constexpr std::size_t kMaxOutputName = 64;

/// "" if name can name an output folder inside --out, else the problem: 1 to kMaxOutputName
/// letters, digits, '_', '-' or '.', starting with a letter or digit, and not one of the
/// report's own files (index.html, report.md, summary.json).
std::string OutputNameProblem(const std::string& name);

/// Names of the built-in scenarios, in the order of the default run (Sec. 5 first).
std::vector<std::string> BuiltinScenarioNames();

/// Names of the built-in robot models (usable as model.builtin).
std::vector<std::string> BuiltinModelNames();

/// Checks value ranges and file existence through each section's Validate; throws ConfigError
/// naming where the key was set and its path. The loaders call it without a robot; `orbitank
/// check` and RunScenario call it again with the robot's joint count (ctx.njoints), so both reject
/// the same scenarios with the same messages. Call it again after editing a Scenario in code.
void ValidateScenario(const Scenario& scenario, const ParamContext& ctx = {});

/// The root of the scenario's key paths, naming keys by where they were set (Scenario::origins).
/// Valid while the scenario lives.
ParamPath ScenarioPath(const Scenario& scenario);

/// The fully resolved scenario as YAML (every key, units as comments); loading it gives back the
/// same scenario (the variant becomes part of the name-less values, `variant:` is not written).
std::string ScenarioToYaml(const Scenario& scenario);

/// v as YAML text that reads back as exactly v (shortest such decimal), e.g. for `--set`.
std::string YamlNumber(double v);

/// Every key with type, default, unit and description, as a Markdown table.
std::string ScenarioSchemaMarkdown();

}  // namespace orbitank
