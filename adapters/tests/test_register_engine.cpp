// register_engine() (dembench/engine.hpp): how an outside project puts its
// own engine beside the built-in ones, e.g. to run the conformance suite on
// it (examples/engine_plugin). Each test runs in a process of its own (CTest).
#include <gtest/gtest.h>

#include "dembench/engine.hpp"
#include "dembench/error.hpp"

using namespace dembench;

TEST(RegisterEngine, AnOutsideEngineIsMadeByNameAfterTheBuiltInOnes) {
  const auto before = engine_registry().size();
  register_engine({"outside_test", "a test's engine: reference_dem again", [] { return make_engine("reference"); }});
  ASSERT_EQ(engine_registry().size(), before + 1);
  EXPECT_EQ(engine_registry().back().name, "outside_test");
  EXPECT_EQ(make_engine("outside_test")->name(), "reference");
}

TEST(RegisterEngine, RefusesATakenNameAnEmptyNameOrNoFactory) {
  const EngineFactory factory = [] { return make_engine("reference"); };
  EXPECT_THROW(register_engine({"reference", "a second reference", factory}), EngineError);
  EXPECT_THROW(register_engine({"", "no name", factory}), EngineError);
  EXPECT_THROW(register_engine({"nameless_factory", "no factory", nullptr}), EngineError);
  EXPECT_THROW((void)make_engine("nameless_factory"), EngineError);
}
