// C++ exceptions as Python exceptions: ConfigError (bad configuration: file, key, value) becomes
// orbitank.ConfigError, a ValueError subclass with the same message. Other std exceptions keep
// pybind11's mapping (std::invalid_argument -> ValueError, std::runtime_error -> RuntimeError).
#include "orbitank/common/error.hpp"
#include "py_common.hpp"

namespace orbitank::python {

void BindErrors(py::module_& m) {
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError).doc() =
      "Invalid configuration (file, key or value), as orbitank::ConfigError in C++. A subclass of "
      "ValueError; the message names where the value was set and the key path.";
}

}  // namespace orbitank::python
