// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Campaigns over MPI ranks (Debian's OpenMPI; docs/campaigns.md#mpi): rank 0 hands out run
// indices one at a time to whichever rank asks (dynamic load balancing: runs differ in length),
// runs some itself on a local thread, and is the only one that writes; the other ranks send
// each finished row back as its JSON line (17 digits: the row rank 0 logs is the row computed).
// Built only when CMake found MPI (ORBITANK_HAVE_MPI); otherwise MpiBuiltIn() is false and a
// session cannot be started.
#include <functional>
#include <optional>

#include "orbitank/campaign/run_row.hpp"

namespace orbitank {

/// True if this build has the MPI driver.
bool MpiBuiltIn();
/// True if the process was started by mpirun/mpiexec (OpenMPI or PMI environment variables).
bool LaunchedByMpirun();

/// MPI_Init_thread (funneled) / MPI_Finalize for the lifetime of the object. Throws
/// ConfigError without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// The session of this process, or null.
  static const MpiSession* Current();

 private:
  int rank_ = 0, size_ = 1;
};

using RunFunction = std::function<RunRow(long)>;
using RowFunction = std::function<void(const RunRow&)>;
/// Next run index to hand out, or none (all handed out, stopped or interrupted).
using NextFunction = std::function<std::optional<long>()>;

/// Rank 0: serves indices from next() to the other ranks and to `local_jobs` threads of its
/// own; calls on_row (from several threads: it must lock) for every finished run.
void MpiServe(const NextFunction& next, int local_jobs, const RunFunction& run,
              const RowFunction& on_row);
/// Ranks > 0: ask rank 0 for runs until it has none left.
void MpiWork(const RunFunction& run);

/// Runs next()'s indices on `jobs` threads (ParallelFor), on_row for each (must lock).
void ServeThreads(const NextFunction& next, int jobs, const RunFunction& run,
                  const RowFunction& on_row);

}  // namespace orbitank
