// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Files of models/ and scenarios/ compiled into the library (cmake/OrbitankEmbed.cmake),
// so the built-in robot and scenarios need no path at run time.
#include <optional>
#include <span>
#include <string_view>

namespace orbitank {

struct EmbeddedFileEntry {
  std::string_view path;     ///< path relative to the source tree, e.g. "models/caesar_like.urdf"
  std::string_view content;  ///< the file's bytes
};

/// All embedded files.
std::span<const EmbeddedFileEntry> EmbeddedFiles();

/// Content of the embedded file with this relative path, or nullopt.
std::optional<std::string_view> EmbeddedFile(std::string_view path);

}  // namespace orbitank
