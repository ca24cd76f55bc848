// LIGGGHTS-specific shear runs from the shared state of prepare_shear_state,
// strains shortened: a constant-volume run must freeze the gap, and a step
// cap is a benchmark that writes no dumps. The shear-cell claims every
// engine meets (linear profile, load, sinking, two ranks) are written once
// in adapters/tests/test_engine_shear.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <numeric>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/trajectory.hpp"

#include <unistd.h>

namespace dembench {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  // The pid keeps tests that ctest runs side by side out of each other's folders.
  const auto dir = fs::temp_directory_path() /
                   ("dembench_liggghts_shear_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Case quick_case() {
  return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
}

// The shared initial state, built once by reference_dem as `dembench
// prepare` builds it (loose packing, piston compaction), with the piston
// stage capped at 0.3 s of simulated time to keep the test short.
const State& shared_state() {
  static const State state = [] {
    const auto start = std::chrono::steady_clock::now();
    Case c = quick_case();
    c.shear.protocol.compaction_max_time = std::min(c.shear.protocol.compaction_max_time, 0.3);
    State s = prepare_shear_state(c, {}, 1);
    std::printf("prepare_shear_state: %zu particles in %.1f s\n", s.particles.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return s;
  }();
  return state;
}

struct ShearRun {
  fs::path trajectory;
  Case c;
};

ShearRun run_quick(int ranks, double preshear_strain, double max_strain,
                   Boundary boundary = Boundary::constant_pressure) {
  Case c = quick_case();
  c.shear.driving.boundary = boundary;
  const double h = c.shear.geometry.bed_height, u = c.shear.driving.top_velocity;
  c.shear.protocol.preshear_strain = preshear_strain;
  c.shear.protocol.max_strain = max_strain;
  c.shear.output.frame_interval = 0.1 * h / u;
  c.shear.output.wall_interval = 0.01 * h / u;
  const State& s = shared_state();
  const auto dir = scratch(std::to_string(ranks));
  RunOptions o;
  o.ranks = ranks;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(240);
  const auto out = dir / "quick.h5";
  make_engine("liggghts")->run(c, s, out, o);
  return {out, c};
}

TEST(LiggghtsShear, ConstantVolumeFreezesTheGapAfterThePreShear) {
  ASSERT_TRUE(make_engine("liggghts")->probe().runnable);
  const ShearRun run = run_quick(1, 0.1, 0.4, Boundary::constant_volume);
  TrajectoryReader r(run.trajectory);
  const auto walls = r.walls();
  ASSERT_GT(walls.size(), 10u);
  // The gap reached under the load at the end of the pre-shear stays put,
  // while the top wall keeps moving at U and the bed keeps pushing on it.
  const double u = run.c.shear.driving.top_velocity;
  double mean_fy = 0.0;
  for (std::size_t k = 1; k < walls.size(); ++k) {
    EXPECT_NEAR(walls[k].top_position.y(), walls[0].top_position.y(), 1e-12);
    const double dx = walls[k].top_position.x() - walls[k - 1].top_position.x();
    EXPECT_NEAR(dx, u * (walls[k].time - walls[k - 1].time), 1e-9);
    mean_fy += walls[k].top_force.y() / static_cast<double>(walls.size() - 1);
  }
  EXPECT_GT(mean_fy, 0.0);
  fs::remove_all(run.trajectory.parent_path());
}

TEST(LiggghtsShear, StepCapIsABenchmarkWithoutDumps) {
  ASSERT_TRUE(make_engine("liggghts")->probe().runnable);
  const Case c = quick_case();
  const auto dir = scratch("benchmark");
  RunOptions o;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(120);
  o.max_steps = 1500;
  const auto r = make_engine("liggghts")->run(c, shared_state(), dir / "bench.h5", o);
  EXPECT_EQ(r.timing.steps, 1500);
  EXPECT_GT(r.timing.loop_seconds, 0.0);
  std::ifstream deck(o.work_dir / "in.dembench");
  int runs = 0, dumps = 0;
  for (std::string line; std::getline(deck, line);) {
    runs += line.rfind("run ", 0) == 0 ? 1 : 0;
    dumps += line.rfind("dump ", 0) == 0 ? 1 : 0;
  }
  EXPECT_GT(runs, 0);
  EXPECT_EQ(dumps, 0) << "a benchmark run must write no dumps";
  TrajectoryReader t(dir / "bench.h5");
  EXPECT_EQ(t.frame_count(), 0u);
  EXPECT_EQ(t.timing().steps, 1500);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dembench
