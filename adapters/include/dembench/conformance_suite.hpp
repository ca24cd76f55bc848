#pragma once
// The conformance suite, for an engine of one's own (examples/engine_plugin):
// the binary-collision claims every engine must meet (momentum, restitution,
// Hertz contact time and overlap, and reference_dem's rebound where the law
// is the same: adapters/tests/test_engine_collision.cpp), run by GoogleTest.
// Link dembench::conformance, register the engine with
// dembench::register_engine() (dembench/engine.hpp), then call this.
#include <filesystem>
#include <string>
#include <vector>

namespace dembench {

struct ConformanceOptions {
  // Registered engine names to check; empty: every registered engine.
  std::vector<std::string> engines;
  // Where cases/collisions and the tolerances are: dembench_DATA_DIR from
  // find_package(dembench); empty: the source tree this dembench was built from.
  std::filesystem::path data_dir;
};

// GoogleTest's own options (--gtest_filter, --gtest_output, ...) pass through
// argc and argv. Returns 0 when every claim held on every engine checked.
int run_conformance_suite(int argc, char** argv, const ConformanceOptions& options);

}  // namespace dembench
