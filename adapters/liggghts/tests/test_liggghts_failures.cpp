// Failures are clear and lose nothing: a missing executable names its Debian
// package, a timeout or a damaged run raises EngineError with the log, and no
// trajectory is left behind. Also the benchmark mode (loop timing only).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"

namespace dembench {
namespace {

namespace fs = std::filesystem;

Case glass() {
  return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "collisions" / "head_on_glass.toml");
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("dembench_liggghts_failures_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(LiggghtsFailures, MissingExecutableNamesTheDebianPackage) {
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  const auto empty = scratch("empty_path");
  setenv("PATH", empty.c_str(), 1);
  auto engine = make_engine("liggghts");
  const auto a = engine->probe();
  const Case c = glass();
  bool threw = false;
  try {
    engine->run(c, make_collision_state(c), empty / "t.h5", RunOptions{});
  } catch (const EngineError& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("Debian package liggghts"), std::string::npos) << e.what();
  }
  setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(a.found);
  EXPECT_FALSE(a.runnable);
  EXPECT_EQ(a.debian_package, "liggghts");
  EXPECT_TRUE(threw);
  EXPECT_FALSE(fs::exists(empty / "t.h5"));
  fs::remove_all(empty);
}

TEST(LiggghtsFailures, TimeoutRaisesWithTheLog) {
  Case c = glass();
  c.collision.duration = 10.0;  // ~1e8 steps: far past the timeout
  const auto dir = scratch("timeout");
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(2);
  o.write_output = false;
  try {
    make_engine("liggghts")->run(c, make_collision_state(c), dir / "t.h5", o);
    ADD_FAILURE() << "a run past its timeout returned normally";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("timeout"), std::string::npos) << e.what();
    EXPECT_EQ(fs::path(e.log_path()), o.work_dir / "log.liggghts");
  }
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
  fs::remove_all(dir);
}

TEST(LiggghtsFailures, DangerousBuildsFailTheRun) {
  // A step of 1e-4 s moves each sphere 1 mm, more than half the skin (1 mm)
  // per step, so contacts may be missed between neighbour-list builds.
  Case c = glass();
  c.collision.dt = 1e-4;
  c.collision.duration = 2e-3;
  const auto dir = scratch("dangerous");
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(60);
  try {
    make_engine("liggghts")->run(c, make_collision_state(c), dir / "t.h5", o);
    ADD_FAILURE() << "a run with dangerous builds was converted";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("dangerous"), std::string::npos) << e.what();
    EXPECT_FALSE(e.log_tail().empty());
  }
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
  EXPECT_FALSE(fs::exists(dir / "t.h5.partial"));
  fs::remove_all(dir);
}

TEST(LiggghtsFailures, BenchmarkModeTimesTheLoopAndWritesNothing) {
  const Case c = glass();
  const auto dir = scratch("benchmark");
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(60);
  o.write_output = false;
  o.max_steps = 700;
  const auto r = make_engine("liggghts")->run(c, make_collision_state(c), dir / "t.h5", o);
  EXPECT_EQ(r.timing.steps, 700);
  EXPECT_GT(r.timing.loop_seconds, 0.0);
  EXPECT_GT(r.timing.startup_seconds, 0.0);
  EXPECT_DOUBLE_EQ(r.timing.dt, derive(c).dt);
  EXPECT_TRUE(r.trajectory.empty());
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
  EXPECT_FALSE(fs::exists(o.work_dir / "dump.particles"));
  EXPECT_TRUE(fs::exists(o.work_dir / "log.liggghts"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dembench
