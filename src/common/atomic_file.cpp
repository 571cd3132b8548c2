#include "orbitank/common/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "orbitank/common/error.hpp"

namespace orbitank {

void WriteFileAtomically(const std::string& path, std::string_view text) {
  // Unique per process and call: runs in parallel threads never share a temporary.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp" + std::to_string(getpid()) + "_" +
                          std::to_string(counter.fetch_add(1));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw OutputError(path + ": cannot write: " + std::strerror(errno));
  // fflush and fsync report what a full disk or a file-size limit refused (EFBIG, ENOSPC).
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = ok && std::fflush(f) == 0 && fsync(fileno(f)) == 0;
  int err = ok ? 0 : errno;
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot write: " + std::strerror(err));
  }
}

}  // namespace orbitank
