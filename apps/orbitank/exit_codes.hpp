#pragma once
// The exit codes of every orbitank command, in one place (also printed by `orbitank --help`).
namespace orbitank::cli {

enum ExitCode : int {
  kExitOk = 0,        ///< every run completed and met its thresholds (check: all files valid)
  kExitBadInput = 1,  ///< usage error or bad input (the message names file, line, key)
  kExitFailed = 2,    ///< a run missed a threshold or diverged; a campaign missed its `require`
  kExitOutput = 3,    ///< an output could not be written (disk full, file-size limit, ...)
};

/// The --help footer.
inline constexpr const char* kExitCodeHelp =
    "Exit codes:\n"
    "  0    every run completed and met its thresholds (check: every file valid)\n"
    "  1    usage error or bad input (the message names file, line, key and problem)\n"
    "  2    a run missed a threshold or diverged; campaign: its require (success probability at\n"
    "       a confidence) is not demonstrated by the runs\n"
    "  3    an output could not be written (disk full, file-size limit, permissions)\n"
    "  130  interrupted by SIGINT (Ctrl-C): the runs so far keep complete CSV rows, summaries\n"
    "       saying \"interrupted\" and the report; a second signal stops at once\n"
    "  143  interrupted by SIGTERM (handled as SIGINT)";

}  // namespace orbitank::cli
