#pragma once
// Finding an external engine and reading its version from the engine itself.
#include <regex>
#include <string>
#include <vector>

#include "dembench/engine.hpp"

namespace dembench {

// Looks `executable` up on PATH, runs `version_argv` (argv[0] replaced by the
// found path) and extracts the first match group of `version_pattern`.
Availability probe_external(const std::string& executable,
                            const std::vector<std::string>& version_argv,
                            const std::string& version_pattern,
                            const std::string& debian_package);

}  // namespace dembench
