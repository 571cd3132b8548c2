// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs a campaign into a folder (docs/campaigns.md): the runs not yet in its run log, on
// `jobs` threads (ParallelFor) or over MPI ranks (mpi_driver.hpp), each row logged as it
// finishes; then the run table (runs.csv, runs.jsonl sorted by index), summary.json,
// summary.md and timing.json, and the kept runs (worst and failing) rerun with their time
// series into runs/<id>/. The results of a run depend only on the spec and its index, so they
// are the same whatever the number of jobs or ranks and the order the runs finish in.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "orbitank/campaign/campaign_log.hpp"
#include "orbitank/campaign/campaign_spec.hpp"
#include "orbitank/campaign/campaign_summary.hpp"
#include "orbitank/campaign/run_row.hpp"
#include "orbitank/scenario/runner.hpp"

namespace orbitank {

struct CampaignProgress {
  long done = 0, total = 0, failed = 0;  ///< of this session's share (resumed rows included)
  long executed = 0;                     ///< runs simulated in this session
  double wall = 0.0;                     ///< [s] since the start of this session
};

struct CampaignOptions {
  std::string out_dir = "campaign";
  int jobs = 0;  ///< threads (<= 0: all cores; under MPI: 1 per rank)
  Shard shard;
  bool retry_failed = false;  ///< rerun the logged runs that failed or were rejected
  bool mpi = false;           ///< distribute over the MPI ranks (mpi_driver.hpp)
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const CampaignProgress&)> progress;  ///< after each finished run
};

struct CampaignOutcome {
  bool writer = true;        ///< false on MPI ranks > 0 (they write nothing)
  std::vector<RunRow> rows;  ///< the counted rows, by index
  CampaignSummary summary;
  std::vector<RunResult> kept;  ///< reruns of the kept runs, with time series
  std::vector<std::string> warnings;
  bool interrupted = false;
  long executed = 0;
  double wall = 0.0;  ///< [s] of the runs (without the kept reruns)
};

/// One run of the campaign: resolved, simulated (with its time series when out_dir is set),
/// its row filled from the built plant and controller. A rejected configuration gives a row
/// with status "error", not an exception.
RunRow ExecuteRun(const CampaignSpec& spec, long index, const std::string& out_dir = "",
                  const std::atomic<bool>* interrupt = nullptr, RunResult* result = nullptr);

CampaignOutcome RunCampaign(const CampaignSpec& spec, const CampaignOptions& options);

/// Reruns out->summary.kept with their time series into dir/runs/<id>/ (in parallel) and
/// checks that each reproduces its logged row (a warning if not).
void RerunKeptRuns(const CampaignSpec& spec, const std::string& dir, int jobs,
                   const std::atomic<bool>* interrupt, CampaignOutcome* out);

/// Writes the table and summaries of rows (sorted) into dir: runs.csv, summary.json,
/// summary.md. Used by RunCampaign and by MergeCampaigns.
void WriteCampaignTables(const CampaignSpec& spec, const std::vector<RunRow>& rows,
                         const CampaignSummary& summary, const std::string& dir);

/// Combines the folders of shards (or of any sessions) of one campaign into dir, as if it had
/// run at once: same spec hash required; a run in several folders must agree. Returns the
/// rows and the summary; throws ConfigError.
CampaignOutcome MergeCampaigns(const std::vector<std::string>& dirs, const std::string& dir);

}  // namespace orbitank
