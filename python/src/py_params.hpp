#pragma once
// Python dicts onto the one parameter schema (common/param_visitor.hpp). A dict becomes the YAML
// node a scenario file would give, and the scenario module's YamlReader (src/scenario/param_yaml)
// reads it onto the Params struct: the same keys, types, unknown-key and range checks and the same
// messages as a scenario file, located at the source name instead of file:line:col.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

#include "orbitank/common/param_visitor.hpp"
#include "py_common.hpp"

namespace orbitank::python {

/// Name of a dict in messages ("<dict>: controller.tank.epsilon: must be > 0 J, got 0").
inline constexpr const char* kDictSource = "<dict>";

/// The YAML node of a Python value: dict -> map (str keys), list/tuple/1-D or 2-D ndarray ->
/// sequence, bool, int, float (exact decimal), str, None -> null. TypeError names `path` otherwise.
YAML::Node ToYaml(py::handle value, const std::string& path);

/// Reads `dict` (None = nothing) onto the struct visited by `visit`, whose keys sit under `path`
/// ("controller"): unknown keys, wrong types and bad names raise ConfigError. `origins` receives
/// where each key path was set (for the Validate messages, see LocatorOf).
void ReadParams(py::handle dict, const std::string& path,
                const std::function<void(ParamVisitor&)>& visit,
                std::map<std::string, std::string>* origins);

/// The ParamPath at `path` whose messages name the dict.
ParamPath DictPath(const std::string& path, const std::map<std::string, std::string>& origins);

}  // namespace orbitank::python
