#pragma once
// The conformance suite's tolerances (adapters/tests/data/conformance.toml),
// read once through the suite's typed TOML reader.
#include <string>

namespace dembench::enginetest {

// The tolerance `group.name` for `engine`: its override when the file gives
// one, else the common value. Throws Error for a name the file lacks.
double tolerance(const std::string& group, const std::string& name, const std::string& engine = "");

// What the tolerance checks, and the override's reason for `engine` if any:
// printed beside every measured value so a failure explains itself.
std::string rationale(const std::string& group, const std::string& name, const std::string& engine = "");

}  // namespace dembench::enginetest
