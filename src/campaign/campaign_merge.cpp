// `orbitank campaign merge`: the folders of a campaign's shards combined into one.
#include <filesystem>

#include "orbitank/campaign/campaign_runner.hpp"
#include "orbitank/common/error.hpp"

namespace orbitank {

namespace fs = std::filesystem;

CampaignOutcome MergeCampaigns(const std::vector<std::string>& dirs, const std::string& dir) {
  ORBITANK_THROW_UNLESS(!dirs.empty(), "campaign merge: no folders given");
  std::vector<CampaignFolder> folders;
  for (const auto& d : dirs) folders.push_back(ReadCampaignFolder(d));
  const CampaignSpec& spec = folders.front().spec;
  const std::string hash = spec.Hash();
  std::map<long, RunRow> rows;
  for (std::size_t k = 0; k < folders.size(); ++k) {
    ORBITANK_THROW_UNLESS(folders[k].hash == hash, dirs[k], ": campaign hash ", folders[k].hash,
                          " differs from ", dirs.front(), " (", hash, "): not the same campaign");
    for (const auto& [i, r] : folders[k].rows) {
      const auto it = rows.find(i);
      ORBITANK_THROW_UNLESS(it == rows.end() || it->second.status == r.status, dirs[k], ": run ",
                            r.id, " disagrees with another folder (", r.status, " vs ",
                            it == rows.end() ? "" : it->second.status, ")");
      rows[i] = r;
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  ORBITANK_THROW_UNLESS(!ec, dir, ": cannot create: ", ec.message());
  CampaignOutcome out;
  for (auto& [i, r] : rows) out.rows.push_back(r);
  out.summary = Summarize(spec, out.rows, spec.total_runs());
  out.summary.kept = KeptRuns(spec, out.summary, out.rows);
  // The merged folder is a campaign folder of its own (a rerun into it completes what is missing).
  {
    CampaignLog log(dir, spec, Shard{});
    for (const auto& r : out.rows)
      if (!log.rows().count(r.index)) log.Append(r);
  }
  WriteCampaignTables(spec, out.rows, out.summary, dir);
  return out;
}

}  // namespace orbitank
