#include "orbitank/campaign/mpi_driver.hpp"

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "orbitank/common/error.hpp"
#include "orbitank/common/parallel_for.hpp"

#ifdef ORBITANK_HAVE_MPI
#include <mpi.h>
#endif

namespace orbitank {

namespace {

const MpiSession* g_session = nullptr;
constexpr int kTagResult = 1;  // worker -> rank 0: the last row (empty: first request)
constexpr int kTagWork = 2;    // rank 0 -> worker: the next index (-1: no more)

}  // namespace

void ServeThreads(const NextFunction& next, int jobs, const RunFunction& run,
                  const RowFunction& on_row) {
  const int n = jobs <= 0 ? HardwareJobs() : jobs;
  // Each thread pulls indices until none are left: dynamic scheduling, and an early stop or an
  // interrupt takes effect at the next pull.
  ParallelFor(static_cast<std::size_t>(n), n, [&](std::size_t) {
    while (const std::optional<long> i = next()) on_row(run(*i));
  });
}

bool MpiBuiltIn() {
#ifdef ORBITANK_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool LaunchedByMpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

const MpiSession* MpiSession::Current() { return g_session; }

#ifdef ORBITANK_HAVE_MPI

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  ORBITANK_THROW_UNLESS(provided >= MPI_THREAD_FUNNELED,
                        "MPI: the library does not allow threads (MPI_THREAD_FUNNELED)");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_session = this;
}

MpiSession::~MpiSession() {
  g_session = nullptr;
  MPI_Finalize();
}

void MpiServe(const NextFunction& next, int local_jobs, const RunFunction& run,
              const RowFunction& on_row) {
  // Only this (the main) thread calls MPI; the local workers just run.
  std::thread local([&] { ServeThreads(next, local_jobs, run, on_row); });
  int active = g_session->size() - 1;
  std::string buf;
  while (active > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int len = 0;
    MPI_Get_count(&st, MPI_CHAR, &len);
    buf.assign(static_cast<std::size_t>(len), '\0');
    MPI_Recv(buf.data(), len, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    // The worker gets its next index before its row is logged (an fdatasync, milliseconds):
    // it does not wait for the disk. After an early stop this may start one run too many; like
    // a thread's run in flight, it is logged but not counted (index beyond the stop point).
    long index = next().value_or(-1);
    MPI_Send(&index, 1, MPI_LONG, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    if (index < 0) --active;
    if (!buf.empty()) on_row(RunRowFromJson(buf, "MPI rank " + std::to_string(st.MPI_SOURCE)));
  }
  local.join();
}

void MpiWork(const RunFunction& run) {
  std::string line;
  for (;;) {
    MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
    long index = -1;
    MPI_Recv(&index, 1, MPI_LONG, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    line = ToJsonLine(run(index));
  }
}

#else

MpiSession::MpiSession() {
  throw ConfigError("this orbitank was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiSession::~MpiSession() = default;
void MpiServe(const NextFunction&, int, const RunFunction&, const RowFunction&) {
  throw ConfigError("this orbitank was built without MPI");
}
void MpiWork(const RunFunction&) { throw ConfigError("this orbitank was built without MPI"); }

#endif

}  // namespace orbitank
