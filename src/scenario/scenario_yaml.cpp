// Scenario <-> YAML: loading files (extends, variants, --set overrides) through the schema of the
// parameter structs (param_yaml.hpp), writing the fully resolved scenario, and the schema table.
#include "orbitank/scenario/scenario_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "param_yaml.hpp"
#include "yaml_input.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

// --- loading --------------------------------------------------------------------------------------

YAML::Node ParseYaml(std::string_view text, const std::string& name) {
  return ParseStrictYaml(text, name);
}

std::string DirOf(const std::string& path) {
  const std::string dir = fs::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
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
  if (!root.IsDefined() || root.IsNull())
    throw ConfigError(src.name + ": the file has no keys (empty or only comments); " +
                      "a scenario needs at least 'name:' or 'extends:'");
  if (!root.IsMap())
    Fail(layer, root, "", "a scenario file must be a map of keys, got " + Describe(root));
  if (root.IsMap() && root["extends"].IsDefined()) {
    const YAML::Node ext = root["extends"];
    if (!ext.IsScalar()) Fail(layer, ext, "extends", "expected a scenario name or path");
    const std::string target = ext.Scalar();
    fs::path p = fs::path(target);
    if (p.is_relative() && !src.base_dir.empty()) p = fs::path(src.base_dir) / p;
    Source base;
    if (target.find('/') != std::string::npos || target.ends_with(".yaml")) {
      const std::string problem = FileProblem(p.string());
      if (!problem.empty()) Fail(layer, ext, "extends", problem + ": '" + p.string() + "'");
      base = {ReadScenarioText(p.string(), src.name + ": extends"), p.string(),
              p.parent_path().string()};
    } else {
      try {
        base = FindBuiltin(target);
      } catch (const ConfigError& e) {
        Fail(layer, ext, "extends", e.what());
      }
    }
    ApplySource(base, depth + 1, s, origins, variants, variants_file);
    // The paper's figure label belongs to the file that reproduces it, not to what extends it.
    s->figure.clear();
    origins->erase("figure");
  }
  if (root.IsMap() && root["variants"].IsDefined()) {
    const YAML::Node v = root["variants"];
    if (!v.IsMap())
      Fail(layer, v, "variants", "expected a map NAME -> overrides, got " + Describe(v));
    if (v.size() == 0)
      Fail(layer, v, "variants", "expected at least one variant NAME: {overrides}, got none");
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

/// Loads src with the overrides applied last; only_variant != "" keeps that variant alone.
std::vector<Scenario> Load(const Source& src, const std::vector<std::string>& overrides,
                           const std::string& only_variant = "") {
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
    s.origins = std::move(orig);
    ValidateScenario(s);
    return s;
  };

  std::vector<Scenario> out;
  if (variants_file.empty()) {
    if (!only_variant.empty())
      throw ConfigError(src.name + ": has no variants, so there is no variant '" + only_variant +
                        "'");
    out.push_back(finish(base, origins));
    return out;
  }
  std::string names;
  for (const auto& kv : variants) {
    const std::string vname = kv.first.Scalar();
    names += (names.empty() ? "" : ", ") + vname;
    const std::string problem = OutputNameProblem(vname);
    if (!problem.empty())
      Fail(Layer{variants_file, "variants."}, kv.first, vname, "variant name " + problem);
    if (!only_variant.empty() && vname != only_variant) continue;
    Scenario s = base;
    s.variant = vname;
    std::map<std::string, std::string> orig = origins;
    ReadLayer(kv.second, Layer{variants_file, "variants." + vname + "."}, &s, &orig, {});
    out.push_back(finish(std::move(s), std::move(orig)));
  }
  if (out.empty())
    throw ConfigError(src.name + ": no variant '" + only_variant + "' (variants: " + names + ")");
  return out;
}

/// "NAME/VARIANT" or "path.yaml/VARIANT": the loadable part and the variant, or false.
bool SplitVariant(const std::string& arg, std::string* head, std::string* variant) {
  const auto slash = arg.rfind('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == arg.size()) return false;
  *head = arg.substr(0, slash);
  *variant = arg.substr(slash + 1);
  const bool builtin = head->find('/') == std::string::npos &&
                       EmbeddedFile("scenarios/" + *head + ".yaml").has_value();
  return builtin || FileProblem(*head).empty();
}

}  // namespace

std::vector<std::string> BuiltinScenarioNames() {
  static const std::vector<std::string> kOrder = {"tank_worth",  "step_response",  "point_to_point",
                                                  "interaction", "tank_depletion", "full_vs_p4",
                                                  "mass_ratio",  "robustness"};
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
  const std::string problem = FileProblem(path);
  if (!problem.empty())
    throw ConfigError(path + ": " + (problem.starts_with("file") ? "scenario " : "") + problem);
  return Load({ReadScenarioText(path, path), path, DirOf(path)}, overrides);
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

std::vector<Scenario> LoadScenario(const std::string& arg,
                                   const std::vector<std::string>& overrides) {
  const bool missing = FileProblem(arg) == "file not found";
  std::string head, variant;
  if (missing && SplitVariant(arg, &head, &variant)) {
    const bool file = FileProblem(head).empty();
    return Load(file ? Source{ReadScenarioText(head, head), head, DirOf(head)} : FindBuiltin(head),
                overrides, variant);
  }
  if (!missing || arg.find('/') != std::string::npos || arg.ends_with(".yaml"))
    return LoadScenarioFile(arg, overrides);
  return LoadBuiltinScenario(arg, overrides);
}

std::string YamlNumber(double v) { return FormatDouble(v); }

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
  SchemaLister a("", &rows);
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
    md += "| `" + r.path + "` | " + r.type + " | ";
    if (!r.def.empty()) md.append("`").append(esc(r.def)).append("`");
    md += " | " + r.unit + " | " + esc(r.doc) + " |\n";
  }
  return md;
}

}  // namespace orbitank
