#include "param_yaml.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "orbitank/common/error.hpp"

namespace orbitank {

std::string Where(const Layer& layer, const YAML::Node& node) {
  std::string s = layer.file;
  const YAML::Mark m = node.Mark();
  if (!m.is_null()) {
    s += ':';
    s += std::to_string(m.line + 1);
    s += ':';
    s += std::to_string(m.column + 1);
  }
  return s;
}

void Fail(const Layer& layer, const YAML::Node& node, const std::string& path,
          const std::string& problem) {
  throw ConfigError(Where(layer, node) + ": " + layer.prefix + path + ": " + problem);
}

std::string Describe(const YAML::Node& n) {
  if (n.IsNull()) return "nothing (null)";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "'" + n.Scalar() + "'";
}

std::string FormatDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[40];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof(buf), "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s(buf);
  // Make integral values look like numbers of type double in YAML readers that care.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// --- reader -------------------------------------------------------------------------------------

YamlReader::YamlReader(const YAML::Node& node, std::string path, const Layer& layer,
                       std::map<std::string, std::string>* origins)
    : node_(node), path_(std::move(path)), layer_(layer), origins_(origins) {}

YAML::Node YamlReader::Child(const char* key, std::string* path) {
  known_.emplace_back(key);
  YAML::Node child = node_[key];
  *path = path_.empty() ? std::string(key) : path_ + "." + key;
  if (child.IsDefined() && origins_ != nullptr) (*origins_)[*path] = Where(layer_, child);
  return child;
}

double YamlReader::Number(const YAML::Node& n, const std::string& p) const {
  if (!n.IsScalar()) Fail(layer_, n, p, "expected a number, got " + Describe(n));
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    Fail(layer_, n, p, "expected a number, got '" + s + "'");
  if (!std::isfinite(d)) Fail(layer_, n, p, "must be finite, got '" + s + "'");
  return d;
}

void YamlReader::Field(const ParamInfo& info, double& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (n.IsDefined()) v = Number(n, p);
}

void YamlReader::Field(const ParamInfo& info, int& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (!n.IsScalar()) Fail(layer_, n, p, "expected an integer, got " + Describe(n));
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const long l = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || l < -1000000000L ||
      l > 1000000000L)
    Fail(layer_, n, p, "expected an integer, got '" + s + "'");
  v = static_cast<int>(l);
}

void YamlReader::Field(const ParamInfo& info, std::uint64_t& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (!n.IsScalar()) Fail(layer_, n, p, "expected a non-negative integer, got " + Describe(n));
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const unsigned long long l = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || end != s.c_str() + s.size() || errno == ERANGE)
    Fail(layer_, n, p, "expected a non-negative integer, got '" + s + "'");
  v = static_cast<std::uint64_t>(l);
}

void YamlReader::Field(const ParamInfo& info, bool& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
    Fail(layer_, n, p, "expected true or false, got " + Describe(n));
  v = b;
}

void YamlReader::Field(const ParamInfo& info, std::string& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (n.IsNull()) {
    v.clear();
    return;
  }
  if (!n.IsScalar()) Fail(layer_, n, p, "expected a string, got " + Describe(n));
  v = n.Scalar();
}

void YamlReader::Field(const ParamInfo& info, std::optional<double>& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (n.IsNull()) {
    v.reset();
  } else {
    v = Number(n, p);
  }
}

void YamlReader::Field(const ParamInfo& info, VectorX& v) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (n.IsNull()) {
    v.resize(0);
    return;
  }
  if (!n.IsSequence()) Fail(layer_, n, p, "expected a list of numbers, got " + Describe(n));
  VectorX out(static_cast<Eigen::Index>(n.size()));
  for (std::size_t i = 0; i < n.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = Number(n[i], p + "[" + std::to_string(i) + "]");
  v = std::move(out);
}

void YamlReader::Fixed(const ParamInfo& info, double* v, int count) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (n.IsScalar()) {  // one number = all components
    std::fill(v, v + count, Number(n, p));
    return;
  }
  if (!n.IsSequence() || n.size() != static_cast<std::size_t>(count))
    Fail(layer_, n, p,
         "expected a list of " + std::to_string(count) + " numbers, got " +
             (n.IsSequence() ? std::to_string(n.size()) + " values" : Describe(n)));
  for (int i = 0; i < count; ++i) v[i] = Number(n[i], p + "[" + std::to_string(i) + "]");
}

void YamlReader::Enum(const ParamInfo& info, const char* const* names, int count, int& index) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  std::string list;
  for (int i = 0; i < count; ++i) {
    if (n.IsScalar() && n.Scalar() == names[i]) {
      index = i;
      return;
    }
    list += (list.empty() ? "" : ", ") + std::string(names[i]);
  }
  Fail(layer_, n, p, "expected one of " + list + ", got " + Describe(n));
}

void YamlReader::Group(const ParamInfo& info, ParamGroup& group) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (!n.IsMap()) Fail(layer_, n, p, "expected a map of keys, got " + Describe(n));
  YamlReader sub(n, p, layer_, origins_);
  group.VisitFields(sub);
  sub.CheckUnknown();
}

void YamlReader::List(const ParamInfo& info, ParamList& list) {
  std::string p;
  const YAML::Node n = Child(info.key, &p);
  if (!n.IsDefined()) return;
  if (n.IsNull()) {
    list.resize(0);
    return;
  }
  if (!n.IsSequence()) Fail(layer_, n, p, "expected a list, got " + Describe(n));
  list.resize(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string pi = p + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) Fail(layer_, n[i], pi, "expected a map of keys, got " + Describe(n[i]));
    YamlReader sub(n[i], pi, layer_, origins_);
    list.VisitElement(i, sub);
    sub.CheckUnknown();
  }
}

void YamlReader::Reject(const char* key, const std::string& problem) {
  const YAML::Node n = node_[key];
  Fail(layer_, n.IsDefined() ? n : node_, path_.empty() ? key : path_ + "." + key, problem);
}

bool YamlReader::Applies(const char* key, bool applies, const char* why) {
  if (applies) return true;
  std::string p;
  const YAML::Node n = Child(key, &p);
  if (n.IsDefined()) Fail(layer_, n, p, why);
  return false;
}

void YamlReader::CheckUnknown() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    const std::string p = path_.empty() ? key : path_ + "." + key;
    Fail(layer_, kv.first, p, "unknown key (known here: " + list + ")");
  }
}

// --- writer -------------------------------------------------------------------------------------

void YamlWriter::Key(const ParamInfo& info) { out_ << YAML::Key << info.key << YAML::Value; }

void YamlWriter::Unit(const ParamInfo& info) {
  if (info.unit != nullptr && info.unit[0] != '\0' && std::string(info.unit) != "path")
    out_ << YAML::Comment(info.unit);
}

void YamlWriter::Field(const ParamInfo& info, double& v) {
  Key(info);
  out_ << FormatDouble(v);
  Unit(info);
}
void YamlWriter::Field(const ParamInfo& info, int& v) {
  Key(info);
  out_ << v;
  Unit(info);
}
void YamlWriter::Field(const ParamInfo& info, std::uint64_t& v) {
  Key(info);
  out_ << v;
  Unit(info);
}
void YamlWriter::Field(const ParamInfo& info, bool& v) {
  Key(info);
  out_ << (v ? "true" : "false");
}
void YamlWriter::Field(const ParamInfo& info, std::string& v) {
  Key(info);
  if (v.empty()) {
    out_ << YAML::SingleQuoted << "";
  } else {
    out_ << v;
  }
}
void YamlWriter::Field(const ParamInfo& info, std::optional<double>& v) {
  Key(info);
  if (v) {
    out_ << FormatDouble(*v);
  } else {
    out_ << YAML::Null;
  }
  Unit(info);
}
void YamlWriter::Field(const ParamInfo& info, VectorX& v) { Fixed(info, v.data(), int(v.size())); }

void YamlWriter::Fixed(const ParamInfo& info, double* v, int n) {
  Key(info);
  out_ << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < n; ++i) out_ << FormatDouble(v[i]);
  out_ << YAML::EndSeq;
  Unit(info);
}

void YamlWriter::Enum(const ParamInfo& info, const char* const* names, int, int& index) {
  Key(info);
  out_ << names[index];
}

void YamlWriter::Group(const ParamInfo& info, ParamGroup& group) {
  Key(info);
  out_ << YAML::BeginMap;
  group.VisitFields(*this);
  out_ << YAML::EndMap;
}

void YamlWriter::List(const ParamInfo& info, ParamList& list) {
  Key(info);
  if (list.size() == 0) {
    out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    return;
  }
  out_ << YAML::BeginSeq;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out_ << YAML::BeginMap;
    list.VisitElement(i, *this);
    out_ << YAML::EndMap;
  }
  out_ << YAML::EndSeq;
}

// --- schema -------------------------------------------------------------------------------------

std::string SchemaLister::Path(const ParamInfo& info) const {
  return prefix_.empty() ? std::string(info.key) : prefix_ + "." + info.key;
}

void SchemaLister::Fixed(const ParamInfo& info, double* v, int n) {
  VectorX x = Eigen::Map<VectorX>(v, n);
  const std::string type = std::to_string(n) + (n == 6 ? " numbers (or 1)" : " numbers");
  rows_->push_back({Path(info), type, Emit(info, x), info.unit, info.doc});
}

void SchemaLister::Enum(const ParamInfo& info, const char* const* names, int count, int& index) {
  std::string type;
  for (int i = 0; i < count; ++i) type += (type.empty() ? "" : " \\| ") + std::string(names[i]);
  rows_->push_back({Path(info), type, names[index], info.unit, info.doc});
}

void SchemaLister::Group(const ParamInfo& info, ParamGroup& group) {
  rows_->push_back({Path(info), "map", "", "", info.doc});
  SchemaLister sub(Path(info), rows_);
  group.VisitFields(sub);
}

void SchemaLister::List(const ParamInfo& info, ParamList& list) {
  rows_->push_back({Path(info), "list of maps", "[]", "", info.doc});
  SchemaLister sub(Path(info) + "[]", rows_);
  list.VisitPrototype(sub);
}

}  // namespace orbitank
