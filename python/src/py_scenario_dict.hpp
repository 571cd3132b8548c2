#pragma once
// Scenarios and controller sections from Python dicts, through the scenario schema: a dict holds
// the keys of a scenario file (docs/scenarios.md), read by the same YamlReader and checked by
// the same Validate, so a dict and a file are rejected with the same messages ("<dict>: key: ...").
#include <set>
#include <string>

#include "orbitank/scenario/scenario.hpp"
#include "py_common.hpp"

namespace orbitank::python {

/// A scenario from a dict of scenario keys (None: the defaults). `extends: NAME_OR_PATH` starts
/// from a built-in scenario or a file (its first variant). When `allowed` is non-empty, other
/// top-level keys raise ConfigError (e.g. a plant dict has no trajectory).
Scenario ScenarioFromDict(py::handle dict, const std::set<std::string>& allowed = {});

/// The `controller:` section from a dict of its keys (type, rate_hz and the type's parameters),
/// validated for a robot of `njoints` joints.
ControllerSection ControllerFromDict(py::handle dict, int njoints);

}  // namespace orbitank::python
