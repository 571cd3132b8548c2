#include "orbitank/campaign/campaign_log.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/common/json_text.hpp"

namespace orbitank {

namespace fs = std::filesystem;

namespace {

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Header(const CampaignSpec& spec, const std::string& hash, const Shard& shard) {
  std::ostringstream o;
  o << "{\"campaign\": " << JsonString(spec.name) << ", \"hash\": " << JsonString(hash)
    << ", \"runs\": " << spec.total_runs() << ", \"shard\": " << shard.index
    << ", \"shards\": " << shard.count << "}\n";
  return o.str();
}

/// Rows of runs.jsonl; a last line without its newline (torn by a kill) is not a row.
std::map<long, RunRow> ReadRows(const fs::path& p, std::size_t* good_bytes, int* dropped) {
  std::map<long, RunRow> rows;
  const std::string text = ReadText(p);
  std::size_t pos = 0;
  int line = 0;
  *good_bytes = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    ++line;
    if (end == std::string::npos) {
      ++*dropped;
      break;
    }
    RunRow r = RunRowFromJson(text.substr(pos, end - pos), p.string() + ":" + std::to_string(line));
    rows[r.index] = std::move(r);
    pos = end + 1;
    *good_bytes = pos;
  }
  return rows;
}

void CheckSys(bool ok, const std::string& what) {
  if (!ok) throw ConfigError(what + ": " + std::strerror(errno));
}

}  // namespace

Shard ParseShard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    s.index = std::stoi(text.substr(0, slash));
    s.count = std::stoi(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw ConfigError("--shard '" + text + "': expected i/N (0 <= i < N)");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw ConfigError("--shard '" + text + "': expected i/N with 0 <= i < N");
  return s;
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    ORBITANK_THROW_UNLESS(static_cast<bool>(out), tmp, ": cannot write");
    out << text;
    out.flush();
    ORBITANK_THROW_UNLESS(static_cast<bool>(out), tmp, ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  ORBITANK_THROW_UNLESS(!ec, path, ": cannot write: ", ec.message());
}

CampaignLog::CampaignLog(const std::string& dir, const CampaignSpec& spec, const Shard& shard)
    : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  ORBITANK_THROW_UNLESS(!ec, dir, ": cannot create the campaign folder: ", ec.message());
  const std::string hash = spec.Hash();
  const std::string header = Header(spec, hash, shard);
  const fs::path head = fs::path(dir) / "campaign.json", log = fs::path(dir) / "runs.jsonl";
  if (fs::exists(head)) {
    const std::string old = ReadText(head);
    ORBITANK_THROW_UNLESS(old == header, dir, ": holds another campaign or shard (",
                          old.substr(0, old.size() - 1),
                          "; this one: ", header.substr(0, header.size() - 1),
                          "): use another --out folder or delete it");
  } else {
    WriteFileAtomic(head.string(), header);
  }
  // The summary's settings may change between sessions (not the hash): the latest count.
  WriteFileAtomic((fs::path(dir) / "spec.yaml").string(), spec.ToYaml());
  std::size_t good = 0;
  if (fs::exists(log)) {
    rows_ = ReadRows(log, &good, &dropped_);
    if (dropped_ > 0) fs::resize_file(log, good);
  }
  fd_ = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  CheckSys(fd_ >= 0, log.string());
}

CampaignLog::~CampaignLog() {
  if (fd_ >= 0) ::close(fd_);
}

void CampaignLog::Append(const RunRow& row) {
  // One write per line: a kill leaves whole lines and at most one torn last line.
  const std::string line = ToJsonLine(row) + "\n";
  std::size_t off = 0;
  while (off < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + off, line.size() - off);
    if (n < 0 && errno == EINTR) continue;
    CheckSys(n > 0, dir_ + "/runs.jsonl");
    off += static_cast<std::size_t>(n);
  }
  ::fdatasync(fd_);
  rows_[row.index] = row;
}

CampaignFolder ReadCampaignFolder(const std::string& dir) {
  const fs::path head = fs::path(dir) / "campaign.json", spec = fs::path(dir) / "spec.yaml";
  ORBITANK_THROW_UNLESS(fs::exists(head) && fs::exists(spec), dir,
                        ": not a campaign folder (no campaign.json / spec.yaml)");
  CampaignFolder f;
  f.spec = LoadCampaignSpec(spec.string());
  const YAML::Node h = YAML::Load(ReadText(head));
  f.hash = h["hash"].as<std::string>();
  f.shard.index = h["shard"].as<int>();
  f.shard.count = h["shards"].as<int>();
  std::size_t good = 0;
  int dropped = 0;
  if (fs::exists(fs::path(dir) / "runs.jsonl"))
    f.rows = ReadRows(fs::path(dir) / "runs.jsonl", &good, &dropped);
  return f;
}

}  // namespace orbitank
