// The one translation unit that includes the generated aloft/version.hpp
// (cmake/AloftVersion.cmake): a new commit reconfigures and rebuilds this file, and the programs
// are only relinked.
#include "version.hpp"

#include "aloft/version.hpp"

namespace aloft::cli {

const char* version_string() { return aloft::kVersionString; }

}  // namespace aloft::cli
