// Scenario <-> YAML: a strict reader (unknown keys, wrong types and impossible values are errors
// that name the file, line and key path), a writer of the fully resolved scenario, and the schema.
#include "orbitank/scenario/scenario_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

template <class T>
struct IsStdVector : std::false_type {};
template <class T>
struct IsStdVector<std::vector<T>> : std::true_type {};

class NullArchive {
 public:
  template <class T>
  void operator()(const char*, T&, const char*, const char*) {}
};
template <class T>
concept Visitable = requires(T& t, NullArchive& a) { t.Visit(a); };

/// Shortest decimal text that reads back as exactly v.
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

/// Where a piece of YAML came from: the file (or "--set") and a key-path prefix.
struct Layer {
  std::string file;
  std::string prefix;  ///< e.g. "variants.position." for a variant's overrides
};

std::string Where(const Layer& layer, const YAML::Node& node) {
  std::string s = layer.file;
  const YAML::Mark m = node.Mark();
  if (!m.is_null()) s += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  return s;
}

[[noreturn]] void Fail(const Layer& layer, const YAML::Node& node, const std::string& path,
                       const std::string& problem) {
  throw ConfigError(Where(layer, node) + ": " + layer.prefix + path + ": " + problem);
}

std::string Describe(const YAML::Node& n) {
  if (n.IsNull()) return "nothing (null)";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "'" + n.Scalar() + "'";
}

// --- reader -------------------------------------------------------------------------------------

class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string path, const Layer& layer,
             std::map<std::string, std::string>* origins)
      : node_(node), path_(std::move(path)), layer_(layer), origins_(origins) {}

  template <class T>
  void operator()(const char* key, T& value, const char*, const char*) {
    known_.emplace_back(key);
    const YAML::Node child = node_[key];
    if (!child.IsDefined()) return;
    const std::string p = path_.empty() ? std::string(key) : path_ + "." + key;
    Read(child, p, value);
    if (origins_ != nullptr) (*origins_)[p] = Where(layer_, child);
  }

  /// Throws on keys that no field consumed.
  void CheckUnknown() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      const std::string p = path_.empty() ? key : path_ + "." + key;
      Fail(layer_, kv.first, p, "unknown key (known here: " + list + ")");
    }
  }

 private:
  void Read(const YAML::Node& n, const std::string& p, double& v) const {
    if (!n.IsScalar()) Fail(layer_, n, p, "expected a number, got " + Describe(n));
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
      Fail(layer_, n, p, "expected a number, got '" + s + "'");
    if (!std::isfinite(d)) Fail(layer_, n, p, "must be finite, got '" + s + "'");
    v = d;
  }
  void Read(const YAML::Node& n, const std::string& p, int& v) const {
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
  void Read(const YAML::Node& n, const std::string& p, std::uint64_t& v) const {
    if (!n.IsScalar()) Fail(layer_, n, p, "expected a non-negative integer, got " + Describe(n));
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    const unsigned long long l = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || s[0] == '-' || end != s.c_str() + s.size() || errno == ERANGE)
      Fail(layer_, n, p, "expected a non-negative integer, got '" + s + "'");
    v = static_cast<std::uint64_t>(l);
  }
  void Read(const YAML::Node& n, const std::string& p, bool& v) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
      Fail(layer_, n, p, "expected true or false, got " + Describe(n));
    v = b;
  }
  void Read(const YAML::Node& n, const std::string& p, std::string& v) const {
    if (n.IsNull()) {
      v.clear();
      return;
    }
    if (!n.IsScalar()) Fail(layer_, n, p, "expected a string, got " + Describe(n));
    v = n.Scalar();
  }
  void Read(const YAML::Node& n, const std::string& p, std::optional<double>& v) const {
    if (n.IsNull()) {
      v.reset();
      return;
    }
    double d = 0.0;
    Read(n, p, d);
    v = d;
  }
  void Read(const YAML::Node& n, const std::string& p, std::vector<double>& v) const {
    if (n.IsNull()) {
      v.clear();
      return;
    }
    if (!n.IsSequence()) Fail(layer_, n, p, "expected a list of numbers, got " + Describe(n));
    std::vector<double> out(n.size());
    for (std::size_t i = 0; i < n.size(); ++i)
      Read(n[i], p + "[" + std::to_string(i) + "]", out[i]);
    v = std::move(out);
  }
  template <int N>
  void Read(const YAML::Node& n, const std::string& p, Eigen::Matrix<double, N, 1>& v) const {
    if (n.IsScalar()) {  // one number = all components
      double d = 0.0;
      Read(n, p, d);
      v.setConstant(d);
      return;
    }
    if (!n.IsSequence() || n.size() != static_cast<std::size_t>(N))
      Fail(layer_, n, p,
           "expected a list of " + std::to_string(N) + " numbers, got " +
               (n.IsSequence() ? std::to_string(n.size()) + " values" : Describe(n)));
    for (int i = 0; i < N; ++i) Read(n[i], p + "[" + std::to_string(i) + "]", v[i]);
  }
  template <class E>
    requires std::is_enum_v<E>
  void Read(const YAML::Node& n, const std::string& p, E& v) const {
    std::string names;
    for (const auto& [name, value] : EnumNames<E>::kNames) {
      if (n.IsScalar() && n.Scalar() == name) {
        v = value;
        return;
      }
      names += (names.empty() ? "" : ", ") + std::string(name);
    }
    Fail(layer_, n, p, "expected one of " + names + ", got " + Describe(n));
  }
  template <Visitable T>
  void Read(const YAML::Node& n, const std::string& p, T& v) const {
    if (!n.IsMap()) Fail(layer_, n, p, "expected a map of keys, got " + Describe(n));
    YamlReader sub(n, p, layer_, origins_);
    v.Visit(sub);
    sub.CheckUnknown();
  }
  template <Visitable T>
  void Read(const YAML::Node& n, const std::string& p, std::vector<T>& v) const {
    if (n.IsNull()) {
      v.clear();
      return;
    }
    if (!n.IsSequence()) Fail(layer_, n, p, "expected a list, got " + Describe(n));
    std::vector<T> out(n.size());
    for (std::size_t i = 0; i < n.size(); ++i)
      Read(n[i], p + "[" + std::to_string(i) + "]", out[i]);
    v = std::move(out);
  }

  const YAML::Node node_;
  std::string path_;
  const Layer& layer_;
  std::map<std::string, std::string>* origins_;
  std::vector<std::string> known_;
};

// --- writer -------------------------------------------------------------------------------------

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void operator()(const char* key, T& value, const char* unit, const char*) {
    out_ << YAML::Key << key << YAML::Value;
    Write(value);
    if (unit != nullptr && unit[0] != '\0' && std::string(unit) != "path") out_ << YAML::Comment(unit);
  }

 private:
  void Write(double v) { out_ << FormatDouble(v); }
  void Write(int v) { out_ << v; }
  void Write(std::uint64_t v) { out_ << v; }
  void Write(bool v) { out_ << (v ? "true" : "false"); }
  void Write(const std::string& v) {
    if (v.empty()) {
      out_ << YAML::SingleQuoted << "";
    } else {
      out_ << v;
    }
  }
  void Write(const std::optional<double>& v) {
    if (v) {
      Write(*v);
    } else {
      out_ << YAML::Null;
    }
  }
  void Write(const std::vector<double>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (double d : v) Write(d);
    out_ << YAML::EndSeq;
  }
  template <int N>
  void Write(const Eigen::Matrix<double, N, 1>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < N; ++i) Write(v[i]);
    out_ << YAML::EndSeq;
  }
  template <class E>
    requires std::is_enum_v<E>
  void Write(E v) {
    out_ << EnumName(v);
  }
  template <Visitable T>
  void Write(T& v) {
    out_ << YAML::BeginMap;
    v.Visit(*this);
    out_ << YAML::EndMap;
  }
  template <Visitable T>
  void Write(std::vector<T>& v) {
    if (v.empty()) {
      out_ << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      return;
    }
    out_ << YAML::BeginSeq;
    for (auto& e : v) Write(e);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

// --- schema -------------------------------------------------------------------------------------

struct SchemaRow {
  std::string path, type, def, unit, doc;
};

class SchemaArchive {
 public:
  SchemaArchive(std::string prefix, std::vector<SchemaRow>* rows)
      : prefix_(std::move(prefix)), rows_(rows) {}

  template <class T>
  void operator()(const char* key, T& value, const char* unit, const char* doc) {
    const std::string p = prefix_.empty() ? std::string(key) : prefix_ + "." + key;
    Add(p, value, unit, doc);
  }

 private:
  template <class T>
  static std::string Emit(T& value) {
    YAML::Emitter e;
    e << YAML::BeginMap;
    YamlWriter w(e);
    w("v", value, "", "");
    e << YAML::EndMap;
    std::string s = e.c_str();
    return s.size() > 3 ? s.substr(3) : s;  // strip "v: "
  }
  template <class T>
  void Add(const std::string& p, T& value, const char* unit, const char* doc) {
    std::string type;
    if constexpr (std::is_same_v<T, double>) type = "number";
    else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) type = "integer";
    else if constexpr (std::is_same_v<T, bool>) type = "bool";
    else if constexpr (std::is_same_v<T, std::string>) type = "string";
    else if constexpr (std::is_same_v<T, std::optional<double>>) type = "number or null";
    else if constexpr (std::is_same_v<T, std::vector<double>>) type = "list of numbers";
    else if constexpr (std::is_same_v<T, Vector3>) type = "3 numbers";
    else if constexpr (std::is_same_v<T, Vector6>) type = "6 numbers (or 1)";
    else if constexpr (std::is_enum_v<T>) {
      for (const auto& [name, v] : EnumNames<T>::kNames) type += (type.empty() ? "" : " \\| ") + std::string(name);
    } else if constexpr (Visitable<T>) {
      rows_->push_back({p, "map", "", "", doc});
      SchemaArchive sub(p, rows_);
      value.Visit(sub);
      return;
    } else if constexpr (IsStdVector<T>::value) {
      rows_->push_back({p, "list of maps", "[]", "", doc});
      typename T::value_type element{};
      SchemaArchive sub(p + "[]", rows_);
      element.Visit(sub);
      return;
    }
    rows_->push_back({p, type, Emit(value), unit, doc});
  }

  std::string prefix_;
  std::vector<SchemaRow>* rows_;
};

// --- loading --------------------------------------------------------------------------------------

YAML::Node ParseYaml(std::string_view text, const std::string& name) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

std::string ReadFileText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(what + ": cannot open file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Source {
  std::string text, name, base_dir;
};

Source FindBuiltin(const std::string& name) {
  const auto content = EmbeddedFile("scenarios/" + name + ".yaml");
  if (!content) {
    std::string list;
    for (const auto& n : BuiltinScenarioNames()) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError("no scenario file '" + name + "' and no built-in scenario of that name (built-in: " +
                      list + ")");
  }
  return {std::string(*content), "builtin:" + name, ""};
}

/// Reads one layer of keys onto scenario (only present keys change).
void ReadLayer(const YAML::Node& node, const Layer& layer, Scenario* s,
               std::map<std::string, std::string>* origins,
               const std::vector<std::string>& extra_keys) {
  if (node.IsNull()) return;
  if (!node.IsMap()) Fail(layer, node, "", "expected a map of scenario keys, got " + Describe(node));
  // Reader over a copy of the map without the extra (file-level) keys.
  YAML::Node filtered(YAML::NodeType::Map);
  bool any_extra = false;
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(extra_keys.begin(), extra_keys.end(), key) != extra_keys.end()) {
      any_extra = true;
      continue;
    }
  }
  if (!any_extra) {
    YamlReader r(node, "", layer, origins);
    s->Visit(r);
    r.CheckUnknown();
    return;
  }
  // Node copies lose nothing we need (marks stay with the child nodes, which are shared).
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(extra_keys.begin(), extra_keys.end(), key) == extra_keys.end())
      filtered[kv.first] = kv.second;
  }
  YamlReader r(filtered, "", layer, origins);
  s->Visit(r);
  r.CheckUnknown();
}

/// Applies the file (and what it extends) onto s; returns the variants node of the file.
void ApplySource(const Source& src, int depth, Scenario* s,
                 std::map<std::string, std::string>* origins, YAML::Node* variants,
                 std::string* variants_file) {
  if (depth > 8) throw ConfigError(src.name + ": 'extends' nested too deeply (a cycle?)");
  const YAML::Node root = ParseYaml(src.text, src.name);
  const Layer layer{src.name, ""};
  if (root.IsDefined() && !root.IsNull() && !root.IsMap())
    Fail(layer, root, "", "a scenario file must be a map of keys, got " + Describe(root));
  if (root.IsMap() && root["extends"].IsDefined()) {
    const YAML::Node ext = root["extends"];
    if (!ext.IsScalar()) Fail(layer, ext, "extends", "expected a scenario name or path");
    const std::string target = ext.Scalar();
    fs::path p = fs::path(target);
    if (p.is_relative() && !src.base_dir.empty()) p = fs::path(src.base_dir) / p;
    Source base;
    if (target.find('/') != std::string::npos || target.ends_with(".yaml")) {
      if (!fs::exists(p)) Fail(layer, ext, "extends", "file not found: '" + p.string() + "'");
      base = {ReadFileText(p.string(), src.name + ": extends"), p.string(),
              p.parent_path().string()};
    } else {
      try {
        base = FindBuiltin(target);
      } catch (const ConfigError& e) {
        Fail(layer, ext, "extends", e.what());
      }
    }
    ApplySource(base, depth + 1, s, origins, variants, variants_file);
  }
  if (root.IsMap() && root["variants"].IsDefined()) {
    const YAML::Node v = root["variants"];
    if (!v.IsMap() || v.size() == 0)
      Fail(layer, v, "variants", "expected a map NAME -> overrides, got " + Describe(v));
    *variants = v;
    *variants_file = src.name;
  }
  ReadLayer(root, layer, s, origins, {"extends", "variants"});
  if (!src.base_dir.empty() && s->base_dir.empty()) s->base_dir = src.base_dir;
}

YAML::Node OverrideNode(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  YAML::Node leaf = ParseYaml(value.empty() ? "~" : value, "--set " + path);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw ConfigError("--set '" + assignment + "': empty key in path");
    parts.push_back(part);
  }
  YAML::Node node = leaf;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node m(YAML::NodeType::Map);
    m[*it] = node;
    node = m;
  }
  return node;
}

thread_local std::map<std::string, std::string>* g_origins = nullptr;  // only during ValidateWithOrigins

std::string At(const std::string& key, const Scenario& s) {
  if (g_origins != nullptr) {
    const auto it = g_origins->find(key);
    if (it != g_origins->end()) return it->second + ": " + key;
  }
  return s.source + ": " + key;
}

std::vector<Scenario> Load(const Source& src, const std::vector<std::string>& overrides) {
  Scenario base;
  base.source = src.name;
  base.base_dir = src.base_dir;
  std::map<std::string, std::string> origins;
  YAML::Node variants;
  std::string variants_file;
  ApplySource(src, 0, &base, &origins, &variants, &variants_file);

  std::vector<YAML::Node> override_nodes;
  for (const auto& o : overrides) override_nodes.push_back(OverrideNode(o));
  auto finish = [&](Scenario s, std::map<std::string, std::string> orig) {
    for (std::size_t i = 0; i < override_nodes.size(); ++i)
      ReadLayer(override_nodes[i], Layer{"--set " + overrides[i], ""}, &s, &orig, {});
    g_origins = &orig;
    try {
      ValidateScenario(s);
    } catch (...) {
      g_origins = nullptr;
      throw;
    }
    g_origins = nullptr;
    return s;
  };

  std::vector<Scenario> out;
  if (variants_file.empty()) {
    out.push_back(finish(base, origins));
    return out;
  }
  for (const auto& kv : variants) {
    const std::string vname = kv.first.Scalar();
    Scenario s = base;
    std::map<std::string, std::string> orig = origins;
    s.variant = vname;
    ReadLayer(kv.second, Layer{variants_file, "variants." + vname + "."}, &s, &orig, {});
    out.push_back(finish(std::move(s), std::move(orig)));
  }
  return out;
}

#define ORBITANK_CHECK_KEY(cond, key, ...) \
  ORBITANK_THROW_UNLESS(cond, At(key, s), ": ", __VA_ARGS__)

bool IsIntegerRatio(double a, double b) {
  if (b <= 0.0) return false;
  const double r = a / b;
  return r >= 1.0 - 1e-9 && std::abs(r - std::round(r)) < 1e-9 * r;
}

}  // namespace

std::vector<std::string> BuiltinScenarioNames() {
  static const std::vector<std::string> kOrder = {"step_response", "point_to_point", "interaction",
                                                  "tank_depletion", "full_vs_p4", "robustness"};
  std::vector<std::string> found;
  for (const auto& e : EmbeddedFiles()) {
    if (e.path.starts_with("scenarios/") && e.path.ends_with(".yaml")) {
      std::string_view stem = e.path.substr(10, e.path.size() - 15);
      found.emplace_back(stem);
    }
  }
  std::vector<std::string> out;
  for (const auto& n : kOrder)
    if (std::find(found.begin(), found.end(), n) != found.end()) out.push_back(n);
  std::sort(found.begin(), found.end());
  for (const auto& n : found)
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

std::vector<std::string> BuiltinModelNames() { return {"caesar_like"}; }

std::vector<Scenario> LoadScenarioFile(const std::string& path,
                                       const std::vector<std::string>& overrides) {
  if (!fs::exists(path)) throw ConfigError(path + ": scenario file not found");
  if (fs::is_directory(path)) throw ConfigError(path + ": is a directory, expected a scenario file");
  const std::string text = ReadFileText(path, path);
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  return Load({text, path, dir}, overrides);
}

std::vector<Scenario> LoadScenarioString(std::string_view yaml, const std::string& name,
                                         const std::string& base_dir,
                                         const std::vector<std::string>& overrides) {
  return Load({std::string(yaml), name, base_dir}, overrides);
}

std::vector<Scenario> LoadBuiltinScenario(const std::string& name,
                                          const std::vector<std::string>& overrides) {
  return Load(FindBuiltin(name), overrides);
}

std::vector<Scenario> LoadScenario(const std::string& path_or_name,
                                   const std::vector<std::string>& overrides) {
  if (fs::exists(path_or_name) || path_or_name.find('/') != std::string::npos ||
      path_or_name.ends_with(".yaml"))
    return LoadScenarioFile(path_or_name, overrides);
  return LoadBuiltinScenario(path_or_name, overrides);
}

void ValidateScenario(const Scenario& s) {
  ORBITANK_CHECK_KEY(!s.name.empty(), "name", "must not be empty");
  ORBITANK_CHECK_KEY(s.name.find_first_of("/\\ ") == std::string::npos, "name",
                     "must not contain '/', '\\' or spaces (it names the output folder), got '",
                     s.name, "'");
  ORBITANK_CHECK_KEY(s.duration > 0.0 && s.duration <= 36000.0, "duration",
                     "must be in (0, 36000] s, got ", s.duration);

  // model
  const auto& m = s.model;
  if (m.urdf.empty() && m.yaml.empty()) {
    const auto names = BuiltinModelNames();
    ORBITANK_CHECK_KEY(std::find(names.begin(), names.end(), m.builtin) != names.end(),
                       "model.builtin", "unknown built-in model '", m.builtin, "' (known: caesar_like)");
  } else {
    ORBITANK_CHECK_KEY(!m.urdf.empty(), "model.urdf", "is required when model.yaml is set");
    ORBITANK_CHECK_KEY(!m.yaml.empty(), "model.yaml", "is required when model.urdf is set");
    for (const auto& [key, file] : {std::pair{"model.urdf", m.urdf}, std::pair{"model.yaml", m.yaml}}) {
      fs::path p(file);
      if (p.is_relative() && !s.base_dir.empty()) p = fs::path(s.base_dir) / p;
      ORBITANK_CHECK_KEY(fs::exists(p), key, "file not found: '", p.string(), "'");
    }
  }
  for (std::size_t i = 0; i < m.q_init.size(); ++i)
    ORBITANK_CHECK_KEY(std::abs(m.q_init[i]) < 10.0, "model.q_init", "value ", i, " = ", m.q_init[i],
                       " rad is not a joint angle");

  // rates
  const auto& c = s.controller;
  ORBITANK_CHECK_KEY(c.rate_hz >= 10.0 && c.rate_hz <= 100000.0, "controller.rate_hz",
                     "must be in [10, 100000] Hz, got ", c.rate_hz);
  ORBITANK_CHECK_KEY(IsIntegerRatio(s.plant.rate_hz, c.rate_hz), "plant.rate_hz",
                     "must be an integer multiple of controller.rate_hz (", c.rate_hz, " Hz), got ",
                     s.plant.rate_hz);
  ORBITANK_CHECK_KEY(s.plant.rate_hz <= 1e6, "plant.rate_hz", "must be <= 1 MHz, got ", s.plant.rate_hz);
  ORBITANK_CHECK_KEY(c.model_divider >= 1 && c.model_divider <= 1000, "controller.model_divider",
                     "must be in [1, 1000], got ", c.model_divider);
  ORBITANK_CHECK_KEY(s.output.log_rate_hz > 0.0 && IsIntegerRatio(c.rate_hz, s.output.log_rate_hz),
                     "output.log_rate_hz", "must divide controller.rate_hz (", c.rate_hz,
                     " Hz) into an integer, got ", s.output.log_rate_hz);
  ORBITANK_CHECK_KEY(s.plant.base_attitude_kp >= 0.0, "plant.base_attitude_kp", "must be >= 0");
  ORBITANK_CHECK_KEY(s.plant.base_attitude_kd >= 0.0, "plant.base_attitude_kd", "must be >= 0");
  ORBITANK_CHECK_KEY(s.plant.base_attitude_max_torque > 0.0, "plant.base_attitude_max_torque",
                     "must be > 0");
  ORBITANK_CHECK_KEY(s.plant.max_speed > 0.0, "plant.max_speed", "must be > 0");
  ORBITANK_CHECK_KEY(s.plant.max_deflection > 0.0, "plant.max_deflection", "must be > 0");

  // controller
  for (int i = 0; i < 6; ++i) {
    ORBITANK_CHECK_KEY(c.stiffness[i] > 0.0, "controller.stiffness", "component ", i,
                       " must be > 0, got ", c.stiffness[i]);
    ORBITANK_CHECK_KEY(c.damping_ratio[i] > 0.0 && c.damping_ratio[i] <= 5.0,
                       "controller.damping_ratio", "component ", i, " must be in (0, 5], got ",
                       c.damping_ratio[i]);
  }
  ORBITANK_CHECK_KEY(c.k_const_scale > 0.0 && c.k_const_scale <= 10.0, "controller.k_const_scale",
                     "must be in (0, 10], got ", c.k_const_scale);
  for (double v : c.k_t) ORBITANK_CHECK_KEY(v > -1.0, "controller.k_t", "every K_T must be > -1, got ", v);
  for (double v : c.k_s) ORBITANK_CHECK_KEY(v >= 0.0, "controller.k_s", "every K_S must be >= 0, got ", v);
  for (double v : c.k_p) ORBITANK_CHECK_KEY(v >= 0.0, "controller.k_p", "every K_P must be >= 0, got ", v);
  for (double v : c.k_i) ORBITANK_CHECK_KEY(v >= 0.0, "controller.k_i", "every K_I must be >= 0, got ", v);
  for (double v : c.d_p) ORBITANK_CHECK_KEY(v >= 0.0, "controller.d_p", "every D_P must be >= 0, got ", v);
  for (const auto& [key, v] : {std::pair{"controller.lambda_inv_floor", c.lambda_inv_floor},
                               std::pair{"controller.max_force", c.max_force},
                               std::pair{"controller.max_moment", c.max_moment},
                               std::pair{"controller.position_bandwidth_hz", c.position_bandwidth_hz},
                               std::pair{"controller.position_damping_ratio", c.position_damping_ratio},
                               std::pair{"controller.ik_gain", c.ik_gain},
                               std::pair{"controller.observer_damping_ratio", c.observer_damping_ratio}})
    ORBITANK_CHECK_KEY(v > 0.0, key, "must be > 0, got ", v);
  for (const auto& [key, v] : {std::pair{"controller.dtau_filter_hz", c.dtau_filter_hz},
                               std::pair{"controller.integrator_corner", c.integrator_corner},
                               std::pair{"controller.ik_damping", c.ik_damping},
                               std::pair{"controller.ik_posture_gain", c.ik_posture_gain},
                               std::pair{"controller.nullspace_stiffness", c.nullspace_stiffness},
                               std::pair{"controller.nullspace_damping", c.nullspace_damping},
                               std::pair{"controller.mode_blend_time", c.mode_blend_time},
                               std::pair{"controller.hold_damping", c.hold_damping}})
    ORBITANK_CHECK_KEY(v >= 0.0, key, "must be >= 0, got ", v);
  ORBITANK_CHECK_KEY(c.observer_frequency_hz > 0.0 && c.observer_frequency_hz < c.rate_hz / 4.0,
                     "controller.observer_frequency_hz", "must be in (0, rate_hz/4), got ",
                     c.observer_frequency_hz);
  ORBITANK_CHECK_KEY(c.dtau_filter_hz < c.rate_hz / 2.0, "controller.dtau_filter_hz",
                     "must be below half the control rate");
  const auto& t = c.tank;
  ORBITANK_CHECK_KEY(t.epsilon > 0.0, "controller.tank.epsilon", "must be > 0 J, got ", t.epsilon);
  ORBITANK_CHECK_KEY(t.band > 0.0, "controller.tank.band", "must be > 0 J, got ", t.band);
  ORBITANK_CHECK_KEY(t.initial_energy > t.epsilon, "controller.tank.initial_energy",
                     "must exceed epsilon (", t.epsilon, " J), got ", t.initial_energy);
  ORBITANK_CHECK_KEY(t.max_energy >= t.initial_energy, "controller.tank.max_energy",
                     "must be >= initial_energy (", t.initial_energy, " J), got ", t.max_energy);
  ORBITANK_CHECK_KEY(t.delta > 0.0 && t.delta <= 1.0, "controller.tank.delta",
                     "must be in (0, 1], got ", t.delta);

  // sensors
  const auto& n = s.sensors;
  for (const auto& [key, v] : {std::pair{"sensors.theta_noise", n.theta_noise},
                               std::pair{"sensors.dtheta_noise", n.dtheta_noise},
                               std::pair{"sensors.tau_noise", n.tau_noise},
                               std::pair{"sensors.dtau_noise", n.dtau_noise},
                               std::pair{"sensors.base_position_noise", n.base_position_noise},
                               std::pair{"sensors.base_attitude_noise", n.base_attitude_noise},
                               std::pair{"sensors.base_velocity_noise", n.base_velocity_noise},
                               std::pair{"sensors.encoder_resolution", n.encoder_resolution},
                               std::pair{"sensors.torque_resolution", n.torque_resolution}})
    ORBITANK_CHECK_KEY(v >= 0.0, key, "must be >= 0, got ", v);
  ORBITANK_CHECK_KEY(n.delay_ticks >= 0 && n.delay_ticks <= 1000, "sensors.delay_ticks",
                     "must be in [0, 1000], got ", n.delay_ticks);

  // environment
  int targets = 0;
  for (std::size_t i = 0; i < s.contacts.size(); ++i) {
    const auto& k = s.contacts[i];
    const std::string p = "contacts[" + std::to_string(i) + "].";
    ORBITANK_CHECK_KEY(k.normal.norm() > 1e-9, p + "normal", "must not be zero");
    ORBITANK_CHECK_KEY(k.stiffness > 0.0, p + "stiffness", "must be > 0, got ", k.stiffness);
    ORBITANK_CHECK_KEY(k.damping >= 0.0, p + "damping", "must be >= 0, got ", k.damping);
    ORBITANK_CHECK_KEY(k.friction >= 0.0, p + "friction", "must be >= 0, got ", k.friction);
    ORBITANK_CHECK_KEY(k.target_mass > 0.0, p + "target_mass", "must be > 0, got ", k.target_mass);
    ORBITANK_CHECK_KEY(k.target_inertia > 0.0, p + "target_inertia", "must be > 0, got ",
                       k.target_inertia);
    ORBITANK_CHECK_KEY(k.target_radius > 0.0, p + "target_radius", "must be > 0, got ",
                       k.target_radius);
    if (k.kind == ContactKind::kFloatingTarget) ++targets;
    ORBITANK_CHECK_KEY(targets <= 1, p + "kind", "at most one floating_target is supported");
  }
  for (std::size_t i = 0; i < s.wrenches.size(); ++i) {
    const auto& w = s.wrenches[i];
    const std::string p = "wrenches[" + std::to_string(i) + "].";
    ORBITANK_CHECK_KEY(w.start >= 0.0, p + "start", "must be >= 0, got ", w.start);
    ORBITANK_CHECK_KEY(w.duration >= 0.0, p + "duration", "must be >= 0, got ", w.duration);
    ORBITANK_CHECK_KEY(w.profile != WrenchProfile::kRamp || w.duration > 0.0, p + "duration",
                       "a ramp needs a rise time > 0");
  }

  // trajectory
  const auto& j = s.trajectory;
  ORBITANK_CHECK_KEY(j.start >= 0.0, "trajectory.start", "must be >= 0, got ", j.start);
  ORBITANK_CHECK_KEY(j.duration > 0.0, "trajectory.duration", "must be > 0 s, got ", j.duration);
  ORBITANK_CHECK_KEY(j.rotation.norm() < M_PI, "trajectory.rotation",
                     "rotation angle must be below pi rad, got ", j.rotation.norm());
  ORBITANK_CHECK_KEY(j.max_linear_velocity > 0.0, "trajectory.max_linear_velocity", "must be > 0");
  ORBITANK_CHECK_KEY(j.max_angular_velocity > 0.0, "trajectory.max_angular_velocity", "must be > 0");
  ORBITANK_CHECK_KEY(j.max_linear_acceleration > 0.0, "trajectory.max_linear_acceleration",
                     "must be > 0");
  ORBITANK_CHECK_KEY(j.max_linear_jerk > 0.0, "trajectory.max_linear_jerk", "must be > 0");
  ORBITANK_CHECK_KEY(j.joint_velocity_scale > 0.0 && j.joint_velocity_scale <= 1.0,
                     "trajectory.joint_velocity_scale", "must be in (0, 1], got ",
                     j.joint_velocity_scale);
  if (j.kind == TrajectoryKind::kWaypoints)
    ORBITANK_CHECK_KEY(!j.waypoints.empty(), "trajectory.waypoints",
                       "kind waypoints needs at least one waypoint");
  for (std::size_t i = 0; i < j.waypoints.size(); ++i) {
    const auto& w = j.waypoints[i];
    const std::string p = "trajectory.waypoints[" + std::to_string(i) + "].";
    ORBITANK_CHECK_KEY(w.duration > 0.0, p + "duration", "must be > 0 s, got ", w.duration);
    ORBITANK_CHECK_KEY(w.hold >= 0.0, p + "hold", "must be >= 0 s, got ", w.hold);
    ORBITANK_CHECK_KEY(w.rotation.norm() < M_PI, p + "rotation", "angle must be below pi rad");
  }

  // perturbation
  const auto& pe = s.perturbation;
  for (const auto& [key, v] : {std::pair{"perturbation.link_mass_scale", pe.link_mass_scale},
                               std::pair{"perturbation.stiffness_scale", pe.stiffness_scale},
                               std::pair{"perturbation.motor_inertia_scale", pe.motor_inertia_scale},
                               std::pair{"perturbation.friction_scale", pe.friction_scale}})
    ORBITANK_CHECK_KEY(v > 0.0 && v <= 10.0, key, "must be in (0, 10], got ", v);
  ORBITANK_CHECK_KEY(pe.random_range >= 0.0 && pe.random_range < 0.9, "perturbation.random_range",
                     "must be in [0, 0.9), got ", pe.random_range);

  ORBITANK_CHECK_KEY(s.metrics.error_from >= 0.0, "metrics.error_from", "must be >= 0");
  ORBITANK_CHECK_KEY(s.metrics.jump_exclusion >= 0.0, "metrics.jump_exclusion", "must be >= 0");
  ORBITANK_CHECK_KEY(s.metrics.settling_band > 0.0 && s.metrics.settling_band < 0.5,
                     "metrics.settling_band", "must be in (0, 0.5), got ", s.metrics.settling_band);
}

std::string ScenarioToYaml(const Scenario& scenario) {
  Scenario s = scenario;
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("orbitank scenario, fully resolved from " + scenario.source +
                       (scenario.variant.empty() ? "" : " (variant " + scenario.variant + ")"));
  out << YAML::BeginMap;
  YamlWriter w(out);
  s.Visit(w);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string ScenarioSchemaMarkdown() {
  std::vector<SchemaRow> rows;
  Scenario s;
  SchemaArchive a("", &rows);
  s.Visit(a);
  std::string md = "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
  auto esc = [](std::string v) {
    std::string o;
    for (char ch : v) {
      if (ch == '|') o += "\\|";
      else if (ch == '\n') o += ' ';
      else o += ch;
    }
    return o;
  };
  for (const auto& r : rows) {
    md += "| `" + r.path + "` | " + r.type + " | " + (r.def.empty() ? "" : "`" + esc(r.def) + "`") +
          " | " + r.unit + " | " + esc(r.doc) + " |\n";
  }
  return md;
}

}  // namespace orbitank
