#include "argus/core/version.hpp"

#include "argus_commit.hpp"  // generated at build time (cmake/argus_commit.cmake)

namespace argus {

std::string version() { return ARGUS_VERSION; }
std::string commit() { return ARGUS_COMMIT; }
std::string version_line() { return "argus " + version() + " (commit " + commit() + ")"; }

}  // namespace argus
