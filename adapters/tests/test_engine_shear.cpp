// The shear-cell claims every engine must meet, written once and run on each
// registered engine (OpenMM's model): cases/shear_quick.toml from the shared
// state, its strains shortened so a run stays short. The core's velocity
// profile is linear, the top wall carries the set load, and the intruders
// sink through the bed once gravity acts on them. An engine that runs MPI
// ranks meets the same claims on two of them. Engine-specific output checks
// stay beside each adapter (e.g. adapters/yade/tests/test_yade_shear.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <string>
#include <unistd.h>
#include <vector>

#include "conformance.hpp"
#include "dembench/machine_load.hpp"
#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/trajectory.hpp"
#include "engine_cell.hpp"
#include "state_cache.hpp"

namespace dembench::enginetest {
namespace {

namespace fs = std::filesystem;

// Tolerances: data/conformance.toml [shear.*], fixed before any run. A
// shortened run from a settling bed is not steady, so they are sanity bounds
// on the cell's mechanics, not the paper's claims.
double tol(const std::string& name, const std::string& engine) { return tolerance("shear", name, engine); }

void explain(const std::string& name, const std::string& engine) {
  std::printf("  %s: %s\n", name.c_str(), rationale("shear", name, engine).c_str());
}

Case quick_case() { return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml"); }

// The shared state as `dembench prepare` builds it, with the piston stage
// capped at 0.3 s to keep the test short.
State shared_state() {
  Case c = quick_case();
  c.shear.protocol.compaction_max_time = std::min(c.shear.protocol.compaction_max_time, 0.3);
  c.source_text += "\n# engine shear tests: compaction capped at 0.3 s\n";
  return testing::cached_shared_state(c, "quick_capped");
}

struct ShearRun {
  Case c;
  Trajectory traj;
};

ShearRun run_quick(const std::string& engine, int ranks, double preshear, double max_strain) {
  Case c = quick_case();
  const double h = c.shear.geometry.bed_height, u = c.shear.driving.top_velocity;
  c.shear.protocol.preshear_strain = preshear;
  c.shear.protocol.max_strain = max_strain;
  c.shear.output.frame_interval = 0.1 * h / u;
  c.shear.output.wall_interval = 0.01 * h / u;
  const State s = shared_state();
  const fs::path dir = fs::temp_directory_path() /
                       ("dembench_engine_shear_" + engine + "_" + std::to_string(ranks) + "_" +
                        std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions o;
  o.ranks = ranks;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(400);
  make_engine(engine)->run(c, s, dir / "traj.h5", o);
  ShearRun r{c, read_trajectory(dir / "traj.h5")};
  fs::remove_all(dir);
  return r;
}

double median_y(const Frame& f, const ParticleTable& p, ParticleKind kind) {
  std::vector<double> y;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == kind) y.push_back(f.position[i].y());
  std::sort(y.begin(), y.end());
  return y[y.size() / 2];
}

double mean_y(const Frame& f, const ParticleTable& p, ParticleKind kind) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == kind) {
      s += f.position[i].y();
      ++n;
    }
  return s / n;
}

void check_profile_is_linear(const ShearRun& r) {
  const auto& t = r.traj;
  const double d = r.c.shear.geometry.diameter, u = r.c.shear.driving.top_velocity;
  constexpr int kBins = 8;
  std::vector<double> sum(kBins, 0.0), cnt(kBins, 0.0);
  double lo = 0.0, hi = 0.0, gap = 0.0;
  for (const auto& f : t.frames) {
    const double y_b = median_y(f, t.particles, ParticleKind::wall_bottom);
    const double y_t = median_y(f, t.particles, ParticleKind::wall_top);
    lo = y_b + 2.0 * d;
    hi = y_t - 2.0 * d;
    gap = y_t - y_b;
    for (std::size_t i = 0; i < t.particles.size(); ++i) {
      const double y = f.position[i].y();
      if (t.particles.kind[i] != ParticleKind::bed || y < lo || y >= hi) continue;
      const auto b = static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>((y - lo) / (hi - lo) * kBins)));
      sum[b] += f.velocity[i].x();
      cnt[b] += 1.0;
    }
  }
  std::vector<double> ys, vs;
  for (int b = 0; b < kBins; ++b) {
    const auto k = static_cast<std::size_t>(b);
    if (cnt[k] == 0.0) continue;
    ys.push_back(lo + (b + 0.5) * (hi - lo) / kBins);
    vs.push_back(sum[k] / cnt[k]);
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
  const double slope = sxy / sxx, r2 = sxy * sxy / (sxx * svv), nominal = u / gap;
  std::printf("%s: core shear rate %.3f 1/s (U/h %.3f), r^2 %.4f\n", t.header.engine.c_str(), slope,
              nominal, r2);
  const std::string& engine = t.header.engine;
  explain("profile_r2", engine);
  explain("slope_min", engine);
  explain("slope_max", engine);
  EXPECT_GT(r2, tol("profile_r2", engine));
  EXPECT_GT(slope, tol("slope_min", engine) * nominal);
  EXPECT_LT(slope, tol("slope_max", engine) * nominal);
}

// Newton for the wall over [t1, t2]: M_w (v(t2) - v(t1)) = integral of F_y dt
// - P A (t2 - t1). A bed still settling changes the wall's momentum, so that
// part is taken out; the first quarter of the window is left to settle.
void check_top_wall_carries_the_load(const ShearRun& r) {
  const auto& w = r.traj.walls;
  const auto q = derive(r.c);
  ASSERT_GE(w.size(), 16u);
  std::size_t k1 = 1;
  while (k1 + 1 < w.size() && w[k1].time < w.front().time + 0.25 * (w.back().time - w.front().time)) ++k1;
  const std::size_t k2 = w.size() - 2;
  ASSERT_GT(k2, k1 + 10);
  auto vy = [&](std::size_t k) {
    return (w[k + 1].top_position.y() - w[k - 1].top_position.y()) / (w[k + 1].time - w[k - 1].time);
  };
  double impulse = 0.0;
  for (std::size_t k = k1; k < k2; ++k)
    impulse += 0.5 * (w[k].top_force.y() + w[k + 1].top_force.y()) * (w[k + 1].time - w[k].time);
  const double window = w[k2].time - w[k1].time;
  const double carried = impulse / window - q.top_wall_mass * (vy(k2) - vy(k1)) / window;
  std::printf("%s: top wall carries %.5f N for a load of %.5f N\n", r.traj.header.engine.c_str(), carried,
              q.load);
  explain("load", r.traj.header.engine);
  EXPECT_NEAR(carried, q.load, tol("load", r.traj.header.engine) * q.load);
}

// Relative to the bed, which may still settle a little in a short run.
void check_intruders_sink(const ShearRun& r) {
  const auto& t = r.traj;
  const double d = r.c.shear.geometry.diameter;
  const Frame& first = t.frames.front();
  const Frame& last = t.frames.back();
  const double sink = (mean_y(first, t.particles, ParticleKind::intruder) - mean_y(last, t.particles, ParticleKind::intruder)) -
                      (mean_y(first, t.particles, ParticleKind::bed) - mean_y(last, t.particles, ParticleKind::bed));
  std::printf("%s: intruders sink %.2f d relative to the bed over %.3f s\n", t.header.engine.c_str(), sink / d,
              last.time - first.time);
  explain("sink", t.header.engine);
  EXPECT_GT(sink, tol("sink", t.header.engine) * d);
}

void check_claims(const ShearRun& r, const std::string& engine) {
  EXPECT_EQ(r.traj.header.engine, engine);
  EXPECT_EQ(r.traj.header.case_sha256, r.c.sha256());
  ASSERT_GE(r.traj.frames.size(), 5u);
  EXPECT_GT(r.traj.frames.front().time, 0.0) << "frames cover the production only";
  {
    SCOPED_TRACE("core velocity profile is linear");
    check_profile_is_linear(r);
  }
  {
    SCOPED_TRACE("top wall carries the set load");
    check_top_wall_carries_the_load(r);
  }
  {
    SCOPED_TRACE("intruders sink");
    check_intruders_sink(r);
  }
}

class QuickShear : public ::testing::TestWithParam<std::string> {};

TEST_P(QuickShear, MeetsTheShearCellClaims) {
  const std::string engine = GetParam();
  if (const auto why = unavailable(engine); !why.empty()) GTEST_SKIP() << why;
  // A strain of 0.25 without and 1.25 with gravity.
  check_claims(run_quick(engine, 1, 0.25, 1.5), engine);
}

TEST_P(QuickShear, MeetsTheShearCellClaimsOnTwoRanks) {
  const std::string engine = GetParam();
  if (const auto why = unavailable(engine); !why.empty()) GTEST_SKIP() << why;
  if (engine_capabilities(engine).max_ranks < 2) GTEST_SKIP() << engine << " runs no MPI ranks";
  // With another process on a rank's core, each message waits for a time
  // slice: under two busy processes this run took 6 steps/s, against
  // thousands idle, and no timeout fits both. The run needs its two cores.
  if (const int free = free_cores(); free < 2)
    GTEST_SKIP() << "two MPI ranks need two free cores; " << free << " are free now (other processes hold the rest)";
  // Two ranks on a 2-core machine whose second core is contended run
  // several times slower than one: a shorter window keeps the test short.
  check_claims(run_quick(engine, 2, 0.1, 0.75), engine);
}

INSTANTIATE_TEST_SUITE_P(Engines, QuickShear, ::testing::ValuesIn(engine_names()),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace dembench::enginetest
