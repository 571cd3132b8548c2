#include "orbitank/common/version.hpp"

namespace orbitank {

// ORBITANK_VERSION is set from PROJECT_VERSION by src/CMakeLists.txt.
const char* Version() { return ORBITANK_VERSION; }

}  // namespace orbitank
