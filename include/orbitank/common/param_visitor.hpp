// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The parameter schema. A parameter struct lists its fields once,
//
//   void Visit(ParamVisitor& v) {
//     v("epsilon", epsilon, "J", "epsilon of (35): no extraction below");
//   }
//
// (key, unit, doc; the type follows from the field), and checks its values once,
//
//   void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
//
// naming the failing key by its full path. The YAML reader and writer, `--set`, the schema table
// (`orbitank schema`, docs/scenarios.md) and the validation of scenarios all go through these two
// functions, so a value has one name, one default, one unit and one rule. A struct may visit a
// nested struct inline (its keys then appear at the same level) or as a group (`v("tank", tank,
// "", "doc")`, keys under "tank.").
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"
#include "orbitank/common/error.hpp"

namespace orbitank {

class ParamVisitor;

/// What the schema says about one key.
struct ParamInfo {
  const char* key;
  const char* unit;  ///< "" if dimensionless or not a number
  const char* doc;
};

/// A nested map of keys (a struct with Visit).
class ParamGroup {
 public:
  virtual void VisitFields(ParamVisitor& v) = 0;

 protected:
  ~ParamGroup() = default;
};

/// A list of maps (std::vector of a struct with Visit).
class ParamList {
 public:
  virtual std::size_t size() const = 0;
  virtual void resize(std::size_t n) = 0;
  virtual void VisitElement(std::size_t i, ParamVisitor& v) = 0;
  /// A default-constructed element (for the schema of an empty list).
  virtual void VisitPrototype(ParamVisitor& v) = 0;

 protected:
  ~ParamList() = default;
};

template <class T>
concept ParamStruct = requires(T& t, ParamVisitor& v) {
  t.Visit(v);
};
template <class T>
struct IsParamList : std::false_type {};
template <ParamStruct T>
struct IsParamList<std::vector<T>> : std::true_type {};

/// Implemented by the YAML reader, the YAML writer and the schema lister.
class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;

  virtual void Field(const ParamInfo& info, double& v) = 0;
  virtual void Field(const ParamInfo& info, int& v) = 0;
  virtual void Field(const ParamInfo& info, std::uint64_t& v) = 0;
  virtual void Field(const ParamInfo& info, bool& v) = 0;
  virtual void Field(const ParamInfo& info, std::string& v) = 0;
  virtual void Field(const ParamInfo& info, std::optional<double>& v) = 0;
  /// A list of numbers of any length (empty allowed), e.g. one value per joint.
  virtual void Field(const ParamInfo& info, VectorX& v) = 0;
  /// Exactly n numbers (one number sets all of them).
  virtual void Fixed(const ParamInfo& info, double* v, int n) = 0;
  /// One of `names` (count of them); index is the current one and receives the new one.
  virtual void Enum(const ParamInfo& info, const char* const* names, int count, int& index) = 0;
  virtual void Group(const ParamInfo& info, ParamGroup& group) = 0;
  virtual void List(const ParamInfo& info, ParamList& list) = 0;
  /// A struct rejects a value while it is visited (e.g. an unknown controller type); the reader
  /// names the file and line of the key.
  [[noreturn]] virtual void Reject(const char* key, const std::string& problem);
  /// A key that applies only to some values of the keys visited before it (e.g. `channel` to a
  /// sensor fault, not to a locked joint); returns whether to visit it. The reader refuses the
  /// key where it does not apply (the problem `why`, with file, line and key path) instead of
  /// ignoring it, the writer leaves it out, the schema lists it.
  virtual bool Applies(const char* key, bool applies, const char* why);

  template <class T>
  void operator()(const char* key, T& value, const char* unit, const char* doc) {
    const ParamInfo info{key, unit, doc};
    if constexpr (NamedEnum<T>) {
      VisitEnum(info, value);
    } else if constexpr (std::is_same_v<T, Vector3> || std::is_same_v<T, Vector6>) {
      Fixed(info, value.data(), static_cast<int>(value.size()));
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      VectorX x = Eigen::Map<const VectorX>(value.data(), static_cast<Eigen::Index>(value.size()));
      Field(info, x);
      value.assign(x.data(), x.data() + x.size());
    } else if constexpr (ParamStruct<T>) {
      GroupOf<T> g(value);
      Group(info, g);
    } else if constexpr (IsParamList<T>::value) {
      ListOf<typename T::value_type> l(value);
      List(info, l);
    } else {
      Field(info, value);
    }
  }

 private:
  template <class E>
  void VisitEnum(const ParamInfo& info, E& value) {
    constexpr auto table = EnumNamesOf(E{});
    const char* names[table.size()];
    int index = 0;
    for (std::size_t i = 0; i < table.size(); ++i) {
      names[i] = table[i].first;
      if (table[i].second == value) index = static_cast<int>(i);
    }
    Enum(info, names, static_cast<int>(table.size()), index);
    value = table[static_cast<std::size_t>(index)].second;
  }
  template <class T>
  struct GroupOf final : ParamGroup {
    explicit GroupOf(T& t) : t_(t) {}
    void VisitFields(ParamVisitor& v) override { t_.Visit(v); }
    T& t_;
  };
  template <class T>
  struct ListOf final : ParamList {
    explicit ListOf(std::vector<T>& l) : l_(l) {}
    std::size_t size() const override { return l_.size(); }
    void resize(std::size_t n) override { l_.assign(n, T{}); }
    void VisitElement(std::size_t i, ParamVisitor& v) override { l_[i].Visit(v); }
    void VisitPrototype(ParamVisitor& v) override {
      T t{};
      t.Visit(v);
    }
    std::vector<T>& l_;
  };
};

/// What a Validate may check against besides the values: the robot and the control rate
/// (unknown = not checked, e.g. before the robot is loaded).
struct ParamContext {
  int njoints = -1;              ///< joints of the robot; < 0: unknown
  double control_rate_hz = 0.0;  ///< rate the controller runs at [Hz]; 0: unknown
  /// Whether the robot has a frame of this name; empty: unknown.
  std::function<bool(const std::string&)> has_frame = nullptr;
};

/// Where a parameter struct sits in the schema ("controller.tank"), for messages that name the
/// failing key: "<file>:<line>:<col>: controller.tank.epsilon: must be > 0 J, got 0".
class ParamPath {
 public:
  /// Where a full key path was set ("file:line:col" or the scenario file); may be empty.
  using Locator = std::function<std::string(const std::string& path)>;

  ParamPath() = default;
  explicit ParamPath(std::string path, Locator locate = nullptr)
      : path_(std::move(path)), locate_(std::move(locate)) {}

  /// The nested struct at `key` ("controller" / "tank" -> "controller.tank").
  ParamPath operator/(const std::string& key) const { return ParamPath(Full(key), locate_); }
  /// Element i of the list at `key` ("contacts", 0 -> "contacts[0]").
  ParamPath Element(const std::string& key, std::size_t i) const {
    return ParamPath(Full(key) + "[" + std::to_string(i) + "]", locate_);
  }
  std::string Full(const std::string& key) const {
    return path_.empty() ? key : key.empty() ? path_ : path_ + "." + key;
  }
  /// "<where>: <full key>" (or just the full key).
  std::string Name(const std::string& key) const;

  /// Throws ConfigError "<Name(key)>: <message...>" unless ok.
  template <class... Args>
  void Check(bool ok, const std::string& key, const Args&... message) const {
    if (!ok) throw ConfigError(Name(key) + ": " + detail::Concat(message...));
  }
  /// Every value in [lo, hi] (closed bounds; use Positive for > 0).
  void CheckAtLeast(const std::string& key, double v, double lo) const;
  void CheckPositive(const std::string& key, double v) const;
  /// Every entry of a per-joint list: its size (if ctx.njoints is known) and finiteness.
  void CheckPerJoint(const std::string& key, const VectorX& v, const ParamContext& ctx,
                     bool optional = false) const;

 private:
  std::string path_;
  Locator locate_;
};

}  // namespace orbitank
