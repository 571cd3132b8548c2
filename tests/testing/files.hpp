#pragma once
// File helpers of the tests: reading a whole file, and a file-size limit (what a full disk does
// to a growing file) for checking that refused writes are reported.
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <string>

namespace orbitank::testing {

/// The whole file ("" if it cannot be read).
std::string ReadText(const std::filesystem::path& path);

/// While it lives, files of this process cannot grow beyond `bytes` (RLIMIT_FSIZE) and SIGXFSZ
/// is ignored, as orbitank does, so a write beyond fails with EFBIG.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes);
  ~FileSizeLimit();
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*saved_handler_)(int) = SIG_DFL;
};

}  // namespace orbitank::testing
