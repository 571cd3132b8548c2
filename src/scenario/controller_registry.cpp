#include "orbitank/scenario/controller_registry.hpp"

#include <algorithm>

#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"

namespace orbitank {

ControllerRegistry& ControllerRegistry::Global() {
  static ControllerRegistry* registry = [] {
    auto* r = new ControllerRegistry();
    // The controllers of the library (one line each).
    r->Add<ControlCascade, CascadeParams>("cascade", "the control cascade of Fig. 2");
    return r;
  }();
  return *registry;
}

void ControllerRegistry::Add(ControllerType type) {
  ORBITANK_THROW_UNLESS(Find(type.name) == nullptr, "controller type '", type.name,
                        "' is registered twice");
  types_.push_back(std::move(type));
}

const ControllerType* ControllerRegistry::Find(const std::string& name) const {
  const auto it = std::find_if(types_.begin(), types_.end(),
                               [&](const ControllerType& t) { return t.name == name; });
  return it == types_.end() ? nullptr : &*it;
}

const ControllerType& ControllerRegistry::Get(const std::string& name) const {
  const ControllerType* t = Find(name);
  if (t == nullptr) {
    std::string known;
    for (const auto& n : Names()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown controller type '" + name + "' (known: " + known + ")");
  }
  return *t;
}

std::vector<std::string> ControllerRegistry::Names() const {
  std::vector<std::string> out;
  for (const auto& t : types_) out.push_back(t.name);
  return out;
}

}  // namespace orbitank
