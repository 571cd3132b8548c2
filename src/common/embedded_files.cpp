#include "orbitank/common/embedded_files.hpp"

namespace orbitank {

std::optional<std::string_view> EmbeddedFile(std::string_view path) {
  for (const auto& e : EmbeddedFiles()) {
    if (e.path == path) return e.content;
  }
  return std::nullopt;
}

}  // namespace orbitank
