#include "yaml_input.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <system_error>

#include "orbitank/common/error.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

std::string At(const std::string& name, const YAML::Mark& m) {
  if (m.is_null()) return name;
  return name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

/// True if the quoted scalar that starts at text[pos] has its closing quote.
bool QuoteClosed(std::string_view text, std::size_t pos) {
  const char q = text[pos];
  for (std::size_t i = pos + 1; i < text.size(); ++i) {
    if (q == '"' && text[i] == '\\') {
      ++i;  // an escaped character, e.g. \"
    } else if (text[i] == q) {
      if (q == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is an escaped single quote
      } else {
        return true;
      }
    }
  }
  return false;
}

void CheckScalar(const YAML::Node& n, std::string_view text, const std::string& name) {
  const YAML::Mark m = n.Mark();
  if (m.is_null() || m.pos < 0 || static_cast<std::size_t>(m.pos) >= text.size()) return;
  const auto pos = static_cast<std::size_t>(m.pos);
  if ((text[pos] == '\'' || text[pos] == '"') && !QuoteClosed(text, pos))
    throw ConfigError(At(name, m) + ": YAML syntax error: the quote " + std::string(1, text[pos]) +
                      " opened here is never closed");
}

void CheckTree(const YAML::Node& n, std::string_view text, const std::string& name) {
  if (n.IsScalar()) {
    CheckScalar(n, text, name);
  } else if (n.IsSequence()) {
    for (const auto& e : n) CheckTree(e, text, name);
  } else if (n.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : n) {
      CheckTree(kv.first, text, name);
      if (kv.first.IsScalar()) {
        const auto [it, fresh] = seen.emplace(kv.first.Scalar(), kv.first.Mark());
        if (!fresh)
          throw ConfigError(At(name, kv.first.Mark()) + ": " + kv.first.Scalar() +
                            ": duplicate key (first given at line " +
                            std::to_string(it->second.line + 1) + ")");
      }
      CheckTree(kv.second, text, name);
    }
  }
}

std::string TooLarge(const std::string& what, std::uintmax_t bytes) {
  return what + ": " + std::to_string(bytes) + " bytes; a scenario file may have at most " +
         std::to_string(kMaxScenarioBytes / 1024) + " KiB";
}

}  // namespace

std::string FileProblem(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory)
    return "file not found";
  if (ec) return "cannot access: " + ec.message();
  if (!fs::exists(st)) return "file not found";
  if (fs::is_directory(st)) return "is a directory, expected a scenario file";
  if (!fs::is_regular_file(st)) return "is not a regular file";
  return "";
}

std::string ReadScenarioText(const std::string& path, const std::string& what) {
  const std::string problem = FileProblem(path);
  if (!problem.empty()) throw ConfigError(what + ": '" + path + "': " + problem);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxScenarioBytes) throw ConfigError(TooLarge(what, size));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(what + ": cannot open file '" + path + "'");
  std::string text(kMaxScenarioBytes + 1, '\0');  // the file may grow while it is read
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(what + ": cannot read file '" + path + "'");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScenarioBytes) throw ConfigError(TooLarge(what, text.size()));
  return text;
}

YAML::Node ParseStrictYaml(std::string_view text, const std::string& name) {
  if (text.size() > kMaxScenarioBytes) throw ConfigError(TooLarge(name, text.size()));
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(At(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  CheckTree(root, text, name);
  return root;
}

}  // namespace orbitank
