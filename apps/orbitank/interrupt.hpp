#pragma once
// Stopping a command cleanly: SIGINT (Ctrl-C) and SIGTERM (kill, a job scheduler, a container
// stop) both set one flag that the runs poll, so they finish their current row, write their
// summaries ("interrupted") and the report. A second signal ends the process at once. SIGXFSZ is
// ignored: a file-size limit then makes writes fail (EFBIG), which the outputs report, instead
// of killing the process mid-line.
#include <atomic>

namespace orbitank::cli {

/// Installs the handlers (idempotent).
void InstallInterruptHandlers();

/// Set once SIGINT or SIGTERM arrived.
const std::atomic<bool>& InterruptFlag();

/// 128 + the signal that arrived (130 SIGINT, 143 SIGTERM), 0 if none.
int InterruptExitCode();

}  // namespace orbitank::cli
