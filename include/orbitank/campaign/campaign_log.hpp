// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The crash-safe run log of a campaign folder (docs/campaigns.md#resume):
//   campaign.json  name, spec hash, runs, shard (written once, atomically)
//   spec.yaml      the canonical spec (what `campaign merge` reads)
//   runs.jsonl     one JSON line per finished run, appended with a single write and fsync
// Reopening a folder of the same hash reads the rows back (a torn last line, from a kill during
// the write, is cut off) so a rerun skips finished runs; another hash is refused.
#include <map>
#include <string>

#include "orbitank/campaign/campaign_spec.hpp"
#include "orbitank/campaign/run_row.hpp"

namespace orbitank {

/// The i-th of n shares of a campaign's runs: runs with index % n == i (0-based).
struct Shard {
  int index = 0, count = 1;
  bool Owns(long run) const { return run % count == index; }
};
/// "i/N" -> Shard; throws ConfigError.
Shard ParseShard(const std::string& text);

class CampaignLog {
 public:
  CampaignLog(const std::string& dir, const CampaignSpec& spec, const Shard& shard);
  ~CampaignLog();
  CampaignLog(const CampaignLog&) = delete;
  CampaignLog& operator=(const CampaignLog&) = delete;

  /// The rows read at opening and appended since, by index (a rerun replaces its row).
  const std::map<long, RunRow>& rows() const { return rows_; }
  /// Rows dropped at opening (a torn last line).
  int dropped() const { return dropped_; }
  void Append(const RunRow& row);

 private:
  std::string dir_;
  std::map<long, RunRow> rows_;
  int fd_ = -1;
  int dropped_ = 0;
};

/// Reads a finished folder: its spec and rows (no writing). Throws ConfigError.
struct CampaignFolder {
  CampaignSpec spec;
  std::string hash;
  Shard shard;
  std::map<long, RunRow> rows;
};
CampaignFolder ReadCampaignFolder(const std::string& dir);

/// Writes text to path through a temporary file and a rename (never half a file).
void WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace orbitank
