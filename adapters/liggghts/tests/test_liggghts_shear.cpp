// The quick shear case end to end through LIGGGHTS from the shared state of
// prepare_shear_state, at one and two MPI ranks, with its strains shortened
// so the test stays short: the trajectory must validate, the core's velocity
// profile be linear, the top wall carry the set load, and the intruders sink
// once gravity acts on them. A constant-volume run must freeze the gap.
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

void check_shear(const ShearRun& run) {
  const Case& c = run.c;
  const auto q = derive(c);
  TrajectoryReader r(run.trajectory);  // validates schema and shapes
  const auto& p = r.particles();
  const auto times = r.frame_times();
  ASSERT_GE(times.size(), 5u);
  const auto walls = r.walls();
  ASSERT_FALSE(walls.empty());
  const double d = c.shear.geometry.diameter, u = c.shear.driving.top_velocity;
  // The trajectory covers the production only (gravity on).
  EXPECT_GT(times.front(), 0.0);

  // Linear core profile: bin <v_x> by height over the production frames.
  const int nbins = 8;
  std::vector<double> sum(nbins, 0.0), cnt(nbins, 0.0);
  double y_b = 0.0, y_t = 0.0;
  std::vector<double> intruder_y;  // mean intruder height per production frame
  for (std::size_t fi = 0; fi < r.frame_count(); ++fi) {
    const Frame f = r.frame(fi);
    std::vector<double> yb, yt;
    double iy = 0.0;
    int ni = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == ParticleKind::wall_bottom) yb.push_back(f.position[i].y());
      if (p.kind[i] == ParticleKind::wall_top) yt.push_back(f.position[i].y());
      if (p.kind[i] == ParticleKind::intruder) {
        iy += f.position[i].y();
        ++ni;
      }
    }
    std::sort(yb.begin(), yb.end());
    std::sort(yt.begin(), yt.end());
    y_b = yb[yb.size() / 2];
    y_t = yt[yt.size() / 2];
    if (ni > 0) intruder_y.push_back(iy / ni);
    const double lo = y_b + 2.0 * d, hi = y_t - 2.0 * d;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::bed) continue;
      const double y = f.position[i].y();
      if (y < lo || y >= hi) continue;
      const int b = std::min(nbins - 1, static_cast<int>((y - lo) / (hi - lo) * nbins));
      sum[static_cast<std::size_t>(b)] += f.velocity[i].x();
      cnt[static_cast<std::size_t>(b)] += 1.0;
    }
  }
  std::vector<double> ys, vs;
  const double lo = y_b + 2.0 * d, hi = y_t - 2.0 * d;
  for (int b = 0; b < nbins; ++b)
    if (cnt[static_cast<std::size_t>(b)] > 0) {
      ys.push_back(lo + (b + 0.5) * (hi - lo) / nbins);
      vs.push_back(sum[static_cast<std::size_t>(b)] / cnt[static_cast<std::size_t>(b)]);
    }
  ASSERT_GE(ys.size(), 6u);
  const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / static_cast<double>(ys.size());
  const double mv = std::accumulate(vs.begin(), vs.end(), 0.0) / static_cast<double>(vs.size());
  double sxy = 0.0, sxx = 0.0, svv = 0.0;
  for (std::size_t k = 0; k < ys.size(); ++k) {
    sxy += (ys[k] - my) * (vs[k] - mv);
    sxx += (ys[k] - my) * (ys[k] - my);
    svv += (vs[k] - mv) * (vs[k] - mv);
  }
  const double slope = sxy / sxx;
  const double r2 = sxy * sxy / (sxx * svv);
  EXPECT_GT(r2, 0.95) << "core velocity profile is not linear";
  EXPECT_GT(slope, 0.3 * u / (y_t - y_b)) << "the shear did not reach the core";
  EXPECT_LT(slope, 2.0 * u / (y_t - y_b));

  // The top wall carries P A. Over a window [t1, t2] Newton gives
  // M_w (v(t2) - v(t1)) = integral of F_y dt - P A (t2 - t1); a bed still
  // settling changes the wall's momentum, so that part is taken out.
  std::size_t k1 = 1;
  const double t0 = walls.front().time;
  while (k1 + 1 < walls.size() && walls[k1].time < t0 + 0.25 * (walls.back().time - t0)) ++k1;
  ASSERT_GE(walls.size(), 3u);
  const std::size_t k2 = walls.size() - 2;
  ASSERT_GT(k2, k1 + 10);
  auto vy = [&](std::size_t k) {
    return (walls[k + 1].top_position.y() - walls[k - 1].top_position.y()) /
           (walls[k + 1].time - walls[k - 1].time);
  };
  double impulse = 0.0;
  for (std::size_t k = k1; k < k2; ++k)
    impulse += 0.5 * (walls[k].top_force.y() + walls[k + 1].top_force.y()) *
               (walls[k + 1].time - walls[k].time);
  const double window = walls[k2].time - walls[k1].time;
  const double mean_force = impulse / window;
  const double carried = mean_force - q.top_wall_mass * (vy(k2) - vy(k1)) / window;
  EXPECT_NEAR(carried, q.load, 0.05 * q.load);

  // Intruders sink once gravity acts on them.
  ASSERT_GE(intruder_y.size(), 3u);
  const Timing timing = r.timing();
  std::printf("ranks %d: profile R^2 %.4f, slope %.3f 1/s (U/h %.3f), top wall force %.4f N "
              "(%.4f N without its momentum change) for a load of %.4f N, intruders %.2f d lower, "
              "%lld steps, loop %.3f s = %.3g s/step, %.3g particle-steps/s\n",
              timing.ranks, r2, slope, u / (y_t - y_b), mean_force, carried, q.load,
              (intruder_y.front() - intruder_y.back()) / d, static_cast<long long>(timing.steps),
              timing.loop_seconds, timing.loop_seconds / static_cast<double>(timing.steps),
              static_cast<double>(timing.steps) * static_cast<double>(p.size()) / timing.loop_seconds);
  EXPECT_LT(intruder_y.back(), intruder_y.front() - 0.2 * d);
}

TEST(LiggghtsShear, QuickCaseEndToEnd) {
  ASSERT_TRUE(make_engine("liggghts")->probe().runnable);
  // Shortened: a strain of 0.25 without and 1.25 with gravity.
  const ShearRun run = run_quick(1, 0.25, 1.5);
  check_shear(run);
  fs::remove_all(run.trajectory.parent_path());
}

TEST(LiggghtsShear, QuickCaseOnTwoRanks) {
  ASSERT_TRUE(make_engine("liggghts")->probe().runnable);
  // Two ranks on a 2-core machine whose second core is contended run
  // several times slower than one: a shorter window keeps the test short.
  const ShearRun run = run_quick(2, 0.1, 0.75);
  check_shear(run);
  fs::remove_all(run.trajectory.parent_path());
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
