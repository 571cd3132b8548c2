#pragma once
// The Python-side controller object: a controller of the registry (controller.type) with its
// control rate and its own Command, so update(m) needs no dt and allocates nothing.
#include <cstdint>
#include <memory>
#include <string>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank::python {

struct PyController {
  virtual ~PyController() = default;  // polymorphic: pybind11 hands out a PyCascade as one
  std::unique_ptr<Controller> controller;
  ControlCascade* cascade = nullptr;  ///< the same object when it is the cascade
  std::string type;                   ///< controller.type
  double rate_hz = 4000.0;
  Command cmd;
  std::uint32_t status = 0;  ///< ControlStatus bits of the last update
};

/// A cascade-typed PyController (Python class ControlCascade).
struct PyCascade : PyController {};

/// The controller of `section` (controller.type from the registry) for `robot`: a PyCascade
/// when it is the cascade.
std::unique_ptr<PyController> MakePyController(const Robot& robot,
                                               const ControllerSection& section);
/// The same around a controller already built from `section`.
std::unique_ptr<PyController> WrapController(std::unique_ptr<Controller> controller,
                                             const ControllerSection& section, const Robot& robot);

}  // namespace orbitank::python
