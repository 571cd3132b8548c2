#include "py_scenario_dict.hpp"

#include <map>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "py_params.hpp"

namespace orbitank::python {

Scenario ScenarioFromDict(py::handle dict, const std::set<std::string>& allowed) {
  Scenario s;
  if (dict.is_none()) return s;
  if (!py::isinstance<py::dict>(dict))
    throw py::type_error("scenario: expected a dict, got " +
                         py::str(dict.get_type().attr("__name__")).cast<std::string>());
  py::dict rest = py::reinterpret_borrow<py::dict>(dict).attr("copy")();
  std::map<std::string, std::string> origins;
  s.source = kDictSource;
  if (rest.contains("extends")) {
    const py::object base = rest.attr("pop")("extends");
    if (!py::isinstance<py::str>(base))
      throw ConfigError(std::string(kDictSource) + ": extends: expected a scenario name or path");
    s = LoadScenario(base.cast<std::string>()).front();
    origins = s.origins;
  }
  for (const auto& [k, v] : rest) {
    const std::string key = py::str(k).cast<std::string>();
    if (!allowed.empty() && allowed.count(key) == 0) {
      std::string known;
      for (const auto& a : allowed) known += (known.empty() ? "" : ", ") + a;
      throw ConfigError(std::string(kDictSource) + ": " + key +
                        ": not a key here (known here: " + known + ")");
    }
  }
  ReadParams(
      rest, "", [&s](ParamVisitor& v) { s.Visit(v); }, &origins);
  s.origins = std::move(origins);
  ValidateScenario(s);
  return s;
}

ControllerSection ControllerFromDict(py::handle dict, int njoints) {
  ControllerSection c;
  std::map<std::string, std::string> origins;
  ReadParams(
      dict, "controller", [&c](ParamVisitor& v) { c.Visit(v); }, &origins);
  c.Validate(DictPath("controller", origins), ParamContext{njoints, 0.0});
  return c;
}

}  // namespace orbitank::python
