#pragma once
// Which Argus made a file or answers --version: the project's version (CMake's project(VERSION))
// and the git commit of the build, "unknown" outside a git checkout.

#include <string>

namespace argus {

std::string version();     // e.g. "0.1.0"
std::string commit();      // e.g. "eafe984a1b2c" or "eafe984a1b2c-dirty"
std::string version_line();  // "argus 0.1.0 (commit eafe984a1b2c)"

}  // namespace argus
