// run_conformance_suite() (dembench/conformance_suite.hpp): the suite's
// GoogleTest main for a project outside this tree. The parameterised tests
// read engine_names() when GoogleTest is initialised, so the engines and the
// data folder are set before that.
#include "dembench/conformance_suite.hpp"

#include <gtest/gtest.h>

#include "engine_cell.hpp"

namespace dembench {

int run_conformance_suite(int argc, char** argv, const ConformanceOptions& options) {
  if (!options.data_dir.empty()) enginetest::set_data_root(options.data_dir);
  enginetest::set_engines_under_test(options.engines);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

}  // namespace dembench
