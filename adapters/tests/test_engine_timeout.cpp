// Every engine honours RunOptions::timeout on every kind of case, written
// once and run on each registered engine (issue #17: reference_dem ran a
// collision case with a huge duration far past its timeout). A collision of
// 100 s of simulated time at dt = 0.002 t_c is hundreds of millions of steps,
// minutes on any engine, so a run that returns normally or ends much later
// than its 2 s limit fails the test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "dembench/campaign.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "engine_cell.hpp"

namespace dembench::enginetest {
namespace {

namespace fs = std::filesystem;

class Timeout : public ::testing::TestWithParam<std::string> {};

TEST_P(Timeout, EndsALongCollisionAtItsLimit) {
  const std::string engine = GetParam();
  if (const auto why = unavailable(engine); !why.empty()) GTEST_SKIP() << why;
  const Case base = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases/collisions/head_on_glass.toml");
  const Case c = apply_overrides(base, {{"collision.duration", "100.0"}, {"collision.output_interval", "10.0"}},
                                 "head_on_glass, 100 s long");
  const fs::path dir = fs::temp_directory_path() / ("dembench_timeout_" + engine + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(2);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(make_engine(engine)->run(c, make_collision_state(c), dir / "trajectory.h5", o), EngineError);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Start-up (a Python interpreter for YADE) comes on top of the limit.
  EXPECT_LT(seconds, 30.0) << engine << " ran " << seconds << " s against a 2 s timeout";
  EXPECT_FALSE(fs::exists(dir / "trajectory.h5"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Engines, Timeout, ::testing::ValuesIn(engine_names()),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace dembench::enginetest
