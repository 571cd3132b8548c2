// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Configuration-time errors. Hot paths (dynamics, plant step, control update) never throw;
// they report through return codes and status flags instead.
#include <sstream>
#include <stdexcept>
#include <string>

namespace orbitank {

/// Thrown for invalid user input at load / configure time (bad file, bad size, bad gain).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown when an output cannot be written (disk full, file-size limit, permissions): the run's
/// results are incomplete, so the run fails (orbitank exits with 3).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
template <typename... Args>
std::string Concat(const Args&... args) {
  std::ostringstream os;
  (os << ... << args);
  return os.str();
}
}  // namespace detail

}  // namespace orbitank

/// Throws orbitank::ConfigError with the concatenated message unless cond holds.
#define ORBITANK_THROW_UNLESS(cond, ...)                                   \
  do {                                                                     \
    if (!(cond)) throw ::orbitank::ConfigError(::orbitank::detail::Concat(__VA_ARGS__)); \
  } while (0)
