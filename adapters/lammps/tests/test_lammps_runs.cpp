// Real LAMMPS runs through the registry: failures are clear and leave no
// trajectory, and where LAMMPS expresses design §4 exactly (head-on
// collisions: the normal law alone) it rebounds as reference_dem does.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {
namespace {

namespace fs = std::filesystem;

Case collision(const std::string& name) {
  return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "collisions" / (name + ".toml"));
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("dembench_lammps_runs_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool installed() { return make_engine("lammps")->probe().runnable; }

TEST(LammpsRuns, MissingExecutableNamesTheDebianPackage) {
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  const auto empty = scratch("empty_path");
  setenv("PATH", empty.c_str(), 1);
  auto engine = make_engine("lammps");
  const auto a = engine->probe();
  const Case c = collision("head_on_glass");
  std::string message;
  try {
    engine->run(c, make_collision_state(c), empty / "t.h5", RunOptions{});
  } catch (const EngineError& e) {
    message = e.what();
  }
  setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(a.found);
  EXPECT_EQ(a.debian_package, "lammps");
  EXPECT_NE(message.find("Debian package lammps"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(empty / "t.h5"));
  fs::remove_all(empty);
}

TEST(LammpsRuns, VersionIsReadFromLmp) {
  const auto a = make_engine("lammps")->probe();
  if (!a.found) GTEST_SKIP() << a.reason;
  EXPECT_TRUE(a.runnable) << a.reason;
  EXPECT_NE(a.version.find("20"), std::string::npos) << a.version;  // "29 Sep 2021 - Update 2"
}

TEST(LammpsRuns, DangerousBuildsFailTheRun) {
  if (!installed()) GTEST_SKIP() << "lammps is not installed";
  // A step of 1e-4 s moves each sphere 1 mm, more than half the skin, per step.
  Case c = collision("head_on_glass");
  c.collision.dt = 1e-4;
  c.collision.duration = 2e-3;
  const auto dir = scratch("dangerous");
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(60);
  try {
    make_engine("lammps")->run(c, make_collision_state(c), dir / "t.h5", o);
    ADD_FAILURE() << "a run with dangerous builds was converted";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("dangerous"), std::string::npos) << e.what();
    EXPECT_FALSE(e.log_tail().empty());
  }
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
  fs::remove_all(dir);
}

Trajectory run(const std::string& engine, const Case& c, const std::string& tag) {
  const auto dir = scratch(engine + "_" + tag);
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(120);
  make_engine(engine)->run(c, make_collision_state(c), dir / "t.h5", o);
  Trajectory t = read_trajectory(dir / "t.h5");
  fs::remove_all(dir);
  return t;
}

// Head on, only the normal law acts: Hertz with design §4's damping through
// the Tsuji map (lammps_damping.hpp) is design §4's normal law exactly.
class SameNormalLaw : public ::testing::TestWithParam<std::string> {};

TEST_P(SameNormalLaw, RebondsAsReferenceDemToRoundOff) {
  if (!installed()) GTEST_SKIP() << "lammps is not installed";
  const Case c = collision(GetParam());
  const Trajectory l = run("lammps", c, GetParam());
  const Trajectory r = run("reference", c, GetParam());
  ASSERT_EQ(l.frames.size(), r.frames.size());
  const double v = std::abs(c.collision.a.velocity.x()) + std::abs(c.collision.b.velocity.x());
  double worst = 0.0;
  for (std::size_t k = 0; k < l.frames.size(); ++k)
    for (std::size_t i = 0; i < 2; ++i)
      worst = std::max(worst, (l.frames[k].velocity[i] - r.frames[k].velocity[i]).norm() / v);
  std::printf("lammps vs reference %s: largest velocity difference %.2e of the approach speed\n",
              GetParam().c_str(), worst);
  EXPECT_LT(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(HeadOn, SameNormalLaw,
                         ::testing::Values("head_on_glass", "head_on_limestone", "dissimilar_e05"));

}  // namespace
}  // namespace dembench
