// Replay pages of a report (replay_page.hpp).
#include "orbitank/report/replay_page.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/report/replay_data.hpp"
#include "report_table.hpp"

#ifndef ORBITANK_REPLAY_BUNDLE_DIR
#define ORBITANK_REPLAY_BUNDLE_DIR ""
#endif

namespace orbitank {
namespace fs = std::filesystem;
namespace {

constexpr const char* kBundleFiles[] = {"orbitank_replay.js", "orbitank_replay.css"};

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  ORBITANK_THROW_UNLESS(static_cast<bool>(in), path, ": cannot read");
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

/// The URDF text of the run's robot: the embedded built-in or the scenario's file.
std::string UrdfText(const Scenario& s) {
  if (s.model.urdf.empty()) {
    const auto text = EmbeddedFile("models/" + s.model.builtin + ".urdf");
    ORBITANK_THROW_UNLESS(text.has_value(), "no built-in model '", s.model.builtin, "'");
    return std::string(*text);
  }
  fs::path p(s.model.urdf);
  if (p.is_relative() && !s.base_dir.empty()) p = fs::path(s.base_dir) / p;
  return ReadText(p.string());
}

std::string PageHtml(const RunResult& r, const std::string& assets) {
  using report::HtmlEscape;
  const std::string a = HtmlEscape(assets);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>replay - " << HtmlEscape(r.scenario.full_name()) << "</title>\n"
    << "<link rel=\"stylesheet\" href=\"" << a << "/orbitank_replay.css\">\n</head><body>\n"
    << "<div id=\"orbitank-replay\"><p class=\"orbitank-replay-missing\">The replay script " << a
    << "/orbitank_replay.js did not load. Build it (node and npm needed, see "
    << "docs/replay.md), then write the report again.</p></div>\n"
    << "<script src=\"replay_data.js\"></script>\n"
    << "<script src=\"" << a << "/orbitank_replay.js\"></script>\n</body></html>\n";
  return h.str();
}

/// Copies the bundle into root/assets; returns "" or a warning.
std::string CopyBundle(const std::string& root) {
  const fs::path src(ReplayBundleDir()), dst = fs::path(root) / "assets";
  std::error_code ec;
  for (const char* f : kBundleFiles) {
    if (!fs::exists(src / f))
      return "replay pages: the page bundle " + (src / f).string() +
             " is not built (node/npm missing? see docs/replay.md); pages written without it";
  }
  fs::create_directories(dst, ec);
  for (const char* f : kBundleFiles) {
    fs::copy_file(src / f, dst / f, fs::copy_options::overwrite_existing, ec);
    if (ec) return "replay pages: cannot copy " + (src / f).string() + ": " + ec.message();
  }
  return "";
}

}  // namespace

std::string ReplayPagePath(const RunResult& run) {
  return run.out_dir.empty() ? std::string() : (fs::path(run.out_dir) / "replay.html").string();
}

std::string ReplayBundleDir() {
  const char* env = std::getenv("ORBITANK_REPLAY_ASSETS");
  return (env != nullptr && *env != '\0') ? std::string(env)
                                          : std::string(ORBITANK_REPLAY_BUNDLE_DIR);
}

std::vector<std::string> WriteReplayPages(const std::vector<RunResult>& runs,
                                          const std::string& root) {
  std::vector<std::string> warnings;
  const std::string w = CopyBundle(root);
  if (!w.empty()) warnings.push_back(w);
  const fs::path assets = fs::path(root) / "assets";
  for (const RunResult& r : runs) {
    if (r.out_dir.empty() || r.csv_path.empty() || r.csv_rows < 1) continue;
    try {
      const Robot robot = BuildRobot(r.scenario);
      report::WriteFile((fs::path(r.out_dir) / "replay_data.js").string(),
                        ReplayDataScript(r, robot, UrdfText(r.scenario)));
      std::error_code ec;
      fs::path rel = fs::relative(assets, r.out_dir, ec);
      if (ec || rel.empty()) rel = fs::absolute(assets);
      report::WriteFile(ReplayPagePath(r), PageHtml(r, rel.generic_string()));
    } catch (const std::exception& e) {
      warnings.push_back("replay page of " + r.scenario.full_name() + " skipped: " + e.what());
    }
  }
  return warnings;
}

}  // namespace orbitank
