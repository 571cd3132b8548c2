#pragma once
// Internal: strict, bounded reading of scenario YAML. yaml-cpp alone accepts a repeated key (the
// first value wins), runs an unclosed quote on to the end of the file and parses any size; here
// each of these is a ConfigError naming the file and line, and files are read only up to a limit.
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {

/// "" if path names a readable regular file, else why not ("not found", "is a directory",
/// "File name too long", ...). Never throws.
std::string FileProblem(const std::string& path);

/// The text of a file of at most kMaxScenarioBytes; `what` prefixes the messages.
std::string ReadScenarioText(const std::string& path, const std::string& what);

/// Parses text (name for messages) and rejects duplicate keys, unclosed quotes and text over
/// kMaxScenarioBytes.
YAML::Node ParseStrictYaml(std::string_view text, const std::string& name);

}  // namespace orbitank
