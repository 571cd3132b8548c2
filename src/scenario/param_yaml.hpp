#pragma once
// Internal: the three ParamVisitor implementations behind scenario files. YamlReader reads a YAML
// map onto a parameter struct (strict: unknown keys, wrong types and bad enum names are errors
// naming file, line and key path), YamlWriter writes one (every key, units as comments),
// SchemaLister lists every key with type, default, unit and doc (orbitank schema).
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

/// Where a piece of YAML came from: the file (or "--set ...") and a key-path prefix.
struct Layer {
  std::string file;
  std::string prefix;  ///< e.g. "variants.position." for a variant's overrides
};

std::string Where(const Layer& layer, const YAML::Node& node);
[[noreturn]] void Fail(const Layer& layer, const YAML::Node& node, const std::string& path,
                       const std::string& problem);
/// "a list", "a map", "nothing (null)" or the quoted scalar.
std::string Describe(const YAML::Node& n);
/// Shortest decimal text that reads back as exactly v.
std::string FormatDouble(double v);

class YamlReader final : public ParamVisitor {
 public:
  /// origins (may be null) receives "key.path" -> "file:line:col" of every key read.
  YamlReader(const YAML::Node& node, std::string path, const Layer& layer,
             std::map<std::string, std::string>* origins);

  void Field(const ParamInfo& info, double& v) override;
  void Field(const ParamInfo& info, int& v) override;
  void Field(const ParamInfo& info, std::uint64_t& v) override;
  void Field(const ParamInfo& info, bool& v) override;
  void Field(const ParamInfo& info, std::string& v) override;
  void Field(const ParamInfo& info, std::optional<double>& v) override;
  void Field(const ParamInfo& info, VectorX& v) override;
  void Fixed(const ParamInfo& info, double* v, int n) override;
  void Enum(const ParamInfo& info, const char* const* names, int count, int& index) override;
  void Group(const ParamInfo& info, ParamGroup& group) override;
  void List(const ParamInfo& info, ParamList& list) override;
  [[noreturn]] void Reject(const char* key, const std::string& problem) override;
  bool Applies(const char* key, bool applies, const char* why) override;

  /// Throws on keys that no field consumed.
  void CheckUnknown() const;

 private:
  /// The child node of key (undefined if absent); records the key as known and its origin.
  YAML::Node Child(const char* key, std::string* path);
  double Number(const YAML::Node& n, const std::string& p) const;

  YAML::Node node_;
  std::string path_;
  const Layer& layer_;
  std::map<std::string, std::string>* origins_;
  std::vector<std::string> known_;
};

class YamlWriter final : public ParamVisitor {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  void Field(const ParamInfo& info, double& v) override;
  void Field(const ParamInfo& info, int& v) override;
  void Field(const ParamInfo& info, std::uint64_t& v) override;
  void Field(const ParamInfo& info, bool& v) override;
  void Field(const ParamInfo& info, std::string& v) override;
  void Field(const ParamInfo& info, std::optional<double>& v) override;
  void Field(const ParamInfo& info, VectorX& v) override;
  void Fixed(const ParamInfo& info, double* v, int n) override;
  void Enum(const ParamInfo& info, const char* const* names, int count, int& index) override;
  void Group(const ParamInfo& info, ParamGroup& group) override;
  void List(const ParamInfo& info, ParamList& list) override;

 private:
  void Key(const ParamInfo& info);
  void Unit(const ParamInfo& info);
  YAML::Emitter& out_;
};

struct SchemaRow {
  std::string path, type, def, unit, doc;
};

class SchemaLister final : public ParamVisitor {
 public:
  SchemaLister(std::string prefix, std::vector<SchemaRow>* rows)
      : prefix_(std::move(prefix)), rows_(rows) {}

  void Field(const ParamInfo& info, double& v) override { Add(info, "number", v); }
  void Field(const ParamInfo& info, int& v) override { Add(info, "integer", v); }
  void Field(const ParamInfo& info, std::uint64_t& v) override { Add(info, "integer", v); }
  void Field(const ParamInfo& info, bool& v) override { Add(info, "bool", v); }
  void Field(const ParamInfo& info, std::string& v) override { Add(info, "string", v); }
  void Field(const ParamInfo& info, std::optional<double>& v) override {
    Add(info, "number or null", v);
  }
  void Field(const ParamInfo& info, VectorX& v) override { Add(info, "list of numbers", v); }
  void Fixed(const ParamInfo& info, double* v, int n) override;
  void Enum(const ParamInfo& info, const char* const* names, int count, int& index) override;
  void Group(const ParamInfo& info, ParamGroup& group) override;
  void List(const ParamInfo& info, ParamList& list) override;
  bool Applies(const char*, bool, const char*) override { return true; }  // every key

 private:
  std::string Path(const ParamInfo& info) const;
  template <class T>
  void Add(const ParamInfo& info, const std::string& type, T& value) {
    rows_->push_back({Path(info), type, Emit(info, value), info.unit, info.doc});
  }
  /// The default as the writer writes it.
  template <class T>
  static std::string Emit(const ParamInfo& info, T& value) {
    YAML::Emitter e;
    e << YAML::BeginMap;
    YamlWriter w(e);
    w.Field(ParamInfo{"v", "", info.doc}, value);
    e << YAML::EndMap;
    const std::string s = e.c_str();
    return s.size() > 3 ? s.substr(3) : s;  // strip "v: "
  }

  std::string prefix_;
  std::vector<SchemaRow>* rows_;
};

}  // namespace orbitank
