// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The version of the library: the CMake project version (project(orbitank VERSION ...) in the top
// CMakeLists.txt), the one `orbitank --version` prints and CHANGELOG.md lists.

namespace orbitank {

/// "MAJOR.MINOR.PATCH" of the CMake project the library was built from.
const char* Version();

}  // namespace orbitank
