// A short physics run of cases/shear_quick.toml on reference_dem, through the
// adapter and the common trajectory: the core's velocity profile is linear,
// the top wall carries the set load, and the intruders sink. The strains are
// shortened to keep the run under a minute.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numeric>

#include "dembench/case.hpp"
#include "dembench/engine_factories.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {
namespace {

struct Fit {
  double slope, intercept;
};
Fit least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return {sxy / sxx, my - sxy / sxx * mx};
}

TEST(ShearQuick, LinearProfileLoadCarriedIntrudersSink) {
  Case c = load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
  ASSERT_EQ(c.kind, CaseKind::shear);
  auto& sc = c.shear;
  sc.protocol.compaction_max_time = 0.6;
  sc.protocol.preshear_strain = 2.0;
  sc.protocol.max_strain = 6.0;
  sc.protocol.stop_intruder_distance = 0.0;
  const double h_nominal = sc.geometry.bed_height;
  sc.output.frame_interval = 0.1 * h_nominal / sc.driving.top_velocity;
  sc.output.wall_interval = 0.01 * h_nominal / sc.driving.top_velocity;
  const State state = prepare_shear_state(c, {});
  const auto out = std::filesystem::path(DEMBENCH_BINARY_DIR) / "test_shear_quick.h5";
  auto engine = make_reference_engine();
  RunOptions o;
  engine->run(c, state, out, o);
  const Trajectory t = read_trajectory(out);
  ASSERT_GE(t.frames.size(), 10u);
  const double d = sc.geometry.diameter, u = sc.driving.top_velocity;

  // Wall layers from the state: y_b top of the bottom monolayer, y_t underside of the top one.
  double y_b = 1e9, y_t = -1e9;
  const auto& p = t.particles;
  const Frame& last = t.frames.back();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::wall_bottom) y_b = std::min(y_b, last.position[i].y() + p.radius[i]);
    if (p.kind[i] == ParticleKind::wall_top) y_t = std::max(y_t, last.position[i].y() - p.radius[i]);
  }
  const double h = y_t - y_b;
  ASSERT_GT(h, 0.5 * h_nominal);

  // Velocity profile of the core (2 d from each wall; fins reach 1 d in),
  // binned over the second half of the frames.
  const int bins = 10;
  std::vector<double> sum(bins, 0.0), cnt(bins, 0.0);
  const double lo = y_b + 2 * d, hi = y_t - 2 * d;
  for (std::size_t f = t.frames.size() / 2; f < t.frames.size(); ++f)
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::bed) continue;
      const double y = t.frames[f].position[i].y();
      if (y < lo || y >= hi) continue;
      const auto b = static_cast<std::size_t>((y - lo) / (hi - lo) * bins);
      sum[b] += t.frames[f].velocity[i].x();
      cnt[b] += 1;
    }
  std::vector<double> ys, vs;
  for (int b = 0; b < bins; ++b) {
    ASSERT_GT(cnt[static_cast<std::size_t>(b)], 0);
    ys.push_back(lo + (b + 0.5) * (hi - lo) / bins);
    vs.push_back(sum[static_cast<std::size_t>(b)] / cnt[static_cast<std::size_t>(b)]);
  }
  const Fit all = least_squares(ys, vs);
  for (int b = 0; b < bins; ++b)
    std::cout << "profile: y - y_b = " << ys[static_cast<std::size_t>(b)] - y_b << " m, <v_x> = "
              << vs[static_cast<std::size_t>(b)] << " m/s\n";
  std::cout << "fit: gamma_dot = " << all.slope << " 1/s (U/h = " << u / h << ")\n";
  // Linear: every bin lies within 10 % of the fitted velocity span from the
  // fit (an S-shaped or localised profile does not).
  const double span = all.slope * (hi - lo);
  for (int b = 0; b < bins; ++b) {
    const double fit = all.intercept + all.slope * ys[static_cast<std::size_t>(b)];
    EXPECT_NEAR(vs[static_cast<std::size_t>(b)], fit, 0.10 * span) << "bin " << b;
  }
  // The shear spans the gap: the core's rate is near the nominal U / h.
  EXPECT_GT(all.slope, 0.5 * u / h);
  EXPECT_LT(all.slope, 1.5 * u / h);

  // Top wall: the mean force of the particles on it balances the load P A.
  const double area = sc.geometry.box_x * sc.geometry.box_z;
  double fy = 0.0;
  std::size_t n = 0;
  for (std::size_t k = t.walls.size() / 4; k < t.walls.size(); ++k, ++n) fy += t.walls[k].top_force.y();
  EXPECT_NEAR(fy / static_cast<double>(n) / area, sc.driving.pressure, 0.05 * sc.driving.pressure);

  // Intruders sink under modified gravity.
  double y0 = 0.0, y1 = 0.0;
  int ni = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::intruder) {
      y0 += t.frames.front().position[i].y();
      y1 += last.position[i].y();
      ++ni;
    }
  ASSERT_GT(ni, 0);
  EXPECT_LT(y1 / ni, y0 / ni - 0.5 * d);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace dembench
