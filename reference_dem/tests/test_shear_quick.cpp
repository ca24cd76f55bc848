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

// Strains shortened to keep the run under a minute; output intervals in strain units.
void shorten_protocol(ShearCase& sc) {
  sc.protocol.compaction_max_time = 0.6;
  sc.protocol.preshear_strain = 2.0;
  sc.protocol.max_strain = 6.0;
  sc.protocol.stop_intruder_distance = 0.0;
  const double h_nominal = sc.geometry.bed_height;
  sc.output.frame_interval = 0.1 * h_nominal / sc.driving.top_velocity;
  sc.output.wall_interval = 0.01 * h_nominal / sc.driving.top_velocity;
}

Trajectory run_reference(const Case& c, const std::filesystem::path& out) {
  const State state = prepare_shear_state(c, {});
  auto engine = make_reference_engine();
  RunOptions o;
  engine->run(c, state, out, o);
  return read_trajectory(out);
}

// y_b top of the bottom monolayer, y_t underside of the top one, in the last frame.
struct WallLayers {
  double y_b, y_t;
};
WallLayers wall_layers(const Trajectory& t) {
  double y_b = 1e9, y_t = -1e9;
  const auto& p = t.particles;
  const Frame& last = t.frames.back();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::wall_bottom) y_b = std::min(y_b, last.position[i].y() + p.radius[i]);
    if (p.kind[i] == ParticleKind::wall_top) y_t = std::max(y_t, last.position[i].y() - p.radius[i]);
  }
  return {y_b, y_t};
}

// Bed particles' v_x summed in `bins` height bins over [lo, hi), second half of the frames.
struct VelocityBins {
  std::vector<double> sum, cnt;
};
VelocityBins bin_core_velocity(const Trajectory& t, double lo, double hi, int bins) {
  const auto& p = t.particles;
  VelocityBins v{std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0)};
  for (std::size_t f = t.frames.size() / 2; f < t.frames.size(); ++f)
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::bed) continue;
      const double y = t.frames[f].position[i].y();
      if (y < lo || y >= hi) continue;
      const auto b = static_cast<std::size_t>((y - lo) / (hi - lo) * bins);
      v.sum[b] += t.frames[f].velocity[i].x();
      v.cnt[b] += 1;
    }
  return v;
}

void print_profile(const std::vector<double>& ys, const std::vector<double>& vs, double y_b,
                   const Fit& all, double u, double h) {
  for (std::size_t b = 0; b < ys.size(); ++b)
    std::cout << "profile: y - y_b = " << ys[b] - y_b << " m, <v_x> = " << vs[b] << " m/s\n";
  std::cout << "fit: gamma_dot = " << all.slope << " 1/s (U/h = " << u / h << ")\n";
}

// Mean y force on the top wall over the last three quarters of the samples.
double mean_top_force(const Trajectory& t) {
  double fy = 0.0;
  std::size_t n = 0;
  for (std::size_t k = t.walls.size() / 4; k < t.walls.size(); ++k, ++n) fy += t.walls[k].top_force.y();
  return fy / static_cast<double>(n);
}

// Sums of the intruders' heights in the first and last frames.
struct IntruderHeights {
  double y0 = 0.0, y1 = 0.0;
  int count = 0;
};
IntruderHeights intruder_height_sums(const Trajectory& t) {
  const auto& p = t.particles;
  IntruderHeights s;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::intruder) {
      s.y0 += t.frames.front().position[i].y();
      s.y1 += t.frames.back().position[i].y();
      ++s.count;
    }
  return s;
}

TEST(ShearQuick, LinearProfileLoadCarriedIntrudersSink) {
  Case c = load_case(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
  ASSERT_EQ(c.kind, CaseKind::shear);
  auto& sc = c.shear;
  shorten_protocol(sc);
  const double h_nominal = sc.geometry.bed_height;
  const auto out = std::filesystem::path(DEMBENCH_BINARY_DIR) / "test_shear_quick.h5";
  const Trajectory t = run_reference(c, out);
  ASSERT_GE(t.frames.size(), 10u);
  const double d = sc.geometry.diameter, u = sc.driving.top_velocity;

  const auto [y_b, y_t] = wall_layers(t);
  const double h = y_t - y_b;
  ASSERT_GT(h, 0.5 * h_nominal);

  // Velocity profile of the core (2 d from each wall; fins reach 1 d in),
  // binned over the second half of the frames.
  const int bins = 10;
  const double lo = y_b + 2 * d, hi = y_t - 2 * d;
  const VelocityBins binned = bin_core_velocity(t, lo, hi, bins);
  std::vector<double> ys, vs;
  for (int b = 0; b < bins; ++b) {
    ASSERT_GT(binned.cnt[static_cast<std::size_t>(b)], 0);
    ys.push_back(lo + (b + 0.5) * (hi - lo) / bins);
    vs.push_back(binned.sum[static_cast<std::size_t>(b)] / binned.cnt[static_cast<std::size_t>(b)]);
  }
  const Fit all = least_squares(ys, vs);
  print_profile(ys, vs, y_b, all, u, h);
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
  EXPECT_NEAR(mean_top_force(t) / area, sc.driving.pressure, 0.05 * sc.driving.pressure);

  // Intruders sink under modified gravity.
  const IntruderHeights in = intruder_height_sums(t);
  ASSERT_GT(in.count, 0);
  EXPECT_LT(in.y1 / in.count, in.y0 / in.count - 0.5 * d);
  std::filesystem::remove(out);
}

}  // namespace
}  // namespace dembench
