#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

ControllerSection::ControllerSection()
    : params_(ControllerRegistry::Global().Get(type).make_params()) {}

ControllerSection::ControllerSection(const ControllerSection& other)
    : type(other.type), rate_hz(other.rate_hz), params_(other.params_->Clone()) {}

ControllerSection& ControllerSection::operator=(const ControllerSection& other) {
  if (this != &other) {
    type = other.type;
    rate_hz = other.rate_hz;
    params_ = other.params_->Clone();
  }
  return *this;
}

ControllerSection::~ControllerSection() = default;

void ControllerSection::Visit(ParamVisitor& v) {
  const std::string before = type;
  v("type", type, "", "controller by name: cascade (Fig. 2) or one added to the registry");
  if (type != before) {
    const ControllerType* t = ControllerRegistry::Global().Find(type);
    if (t == nullptr) {
      std::string known;
      for (const auto& n : ControllerRegistry::Global().Names())
        known += (known.empty() ? "" : ", ") + n;
      const std::string bad = type;
      type = before;
      v.Reject("type", "unknown controller type '" + bad + "' (known: " + known + ")");
    }
    params_ = t->make_params();  // a new type starts from its own defaults
  }
  v("rate_hz", rate_hz, "Hz", "control rate (torque loop, observer, impedance law)");
  params_->Visit(v);
}

void ControllerSection::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.Check(rate_hz >= 10.0 && rate_hz <= 100000.0, "rate_hz", "must be in [10, 100000] Hz, got ",
           rate_hz);
  params_->Validate(at, ParamContext{ctx.njoints, rate_hz});
}

}  // namespace orbitank
