// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Controllers chosen by name. A scenario's `controller.type` names an entry of the registry; the
// entry makes the controller's parameter struct (read from the other `controller.` keys through
// its Visit, checked by its Validate) and creates the controller from the robot and those
// parameters. The scenario holds the parameters type-erased (ControllerParams), so the scenario
// layer does not depend on any controller. Built in: "cascade" (ControlCascade, Fig. 2).
//
// Adding a controller that a scenario can run (docs/adding_a_controller.md):
//   class JointPd : public Controller { public: JointPd(const Robot&, const JointPdParams&); ... };
//   static const ControllerRegistration<JointPd, JointPdParams> kReg("joint_pd", "joint PD");
// where JointPdParams has Visit(ParamVisitor&) and Validate(const ParamPath&, const ParamContext&).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orbitank/common/param_visitor.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

/// A controller's parameter struct behind the schema interface.
class ControllerParams {
 public:
  virtual ~ControllerParams() = default;
  virtual void Visit(ParamVisitor& v) = 0;
  virtual void Validate(const ParamPath& at, const ParamContext& ctx) const = 0;
  virtual std::unique_ptr<ControllerParams> Clone() const = 0;
};

/// The ControllerParams of a concrete struct P.
template <class P>
class ControllerParamsOf final : public ControllerParams {
 public:
  P value;

  void Visit(ParamVisitor& v) override { value.Visit(v); }
  void Validate(const ParamPath& at, const ParamContext& ctx) const override {
    value.Validate(at, ctx);
  }
  std::unique_ptr<ControllerParams> Clone() const override {
    return std::make_unique<ControllerParamsOf<P>>(*this);
  }
};

struct ControllerType {
  std::string name;  ///< the value of controller.type
  std::string doc;   ///< one line for the schema
  std::function<std::unique_ptr<ControllerParams>()> make_params;  ///< defaults
  std::function<std::unique_ptr<Controller>(const Robot&, const ControllerParams&)> create;
};

class ControllerRegistry {
 public:
  /// The registry scenarios use (the built-in controllers are registered in it).
  static ControllerRegistry& Global();

  /// Throws ConfigError if the name is taken.
  void Add(ControllerType type);
  /// Registers controller C constructed as C(const Robot&, const P&).
  template <class C, class P>
  void Add(const std::string& name, const std::string& doc) {
    Add(ControllerType{
        name, doc, [] { return std::make_unique<ControllerParamsOf<P>>(); },
        [](const Robot& robot, const ControllerParams& params) -> std::unique_ptr<Controller> {
          return std::make_unique<C>(robot, dynamic_cast<const ControllerParamsOf<P>&>(params).value);
        }});
  }
  /// nullptr if unknown.
  const ControllerType* Find(const std::string& name) const;
  /// Throws ConfigError "unknown controller type 'x' (known: ...)".
  const ControllerType& Get(const std::string& name) const;
  std::vector<std::string> Names() const;

 private:
  std::vector<ControllerType> types_;
};

/// The registration line of a controller (a static object in the controller's .cpp file).
template <class C, class P>
struct ControllerRegistration {
  ControllerRegistration(const std::string& name, const std::string& doc) {
    ControllerRegistry::Global().Add<C, P>(name, doc);
  }
};

}  // namespace orbitank
