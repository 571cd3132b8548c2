// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Writing a whole file atomically: readers see the old file or the complete new one, never a
// partial one, and a failed write (disk full, file-size limit, permissions) is an OutputError,
// never a silent loss. Used for every summary, the resolved scenario and the report's pages.
#include <string>
#include <string_view>

namespace orbitank {

/// Writes text to a temporary file next to path, flushes and closes it checking every step, then
/// renames it over path. Throws OutputError (the temporary removed, path untouched) on failure.
void WriteFileAtomically(const std::string& path, std::string_view text);

}  // namespace orbitank
