// Issue #14, item 1: every engine records the wall forces as the mean over
// each sampling interval (the impulse the wall received over the interval,
// divided by its duration), not one step's force. Checked by momentum: an
// intruder dropped just above the bottom wall bounces on it, a bed particle
// (no gravity in the modified mode) just below the top wall is hit by the
// wall falling under its load. Between two frames at which the sphere
// touches nothing, the impulse it received from its wall is exactly its
// momentum change less gravity's impulse, and must equal minus the sum of
// the wall's interval means times their durations.
//
// The identity is exact in every engine's integrator (velocity Verlet's
// half kicks at the two frames hold no contact force; YADE's leapfrog
// velocities are half a step behind, but its forces are too), so the
// tolerance is rounding. One step's force recorded instead fails it by the
// whole impulse, since the impacts last many steps across samples.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "engine_cell.hpp"

namespace dembench::enginetest {
namespace {

constexpr double kTolerance = 1e-9;  // of the impulse scale m g T
constexpr long long kPreshearSteps = 10;
constexpr long long kProductionSteps = 1200;
constexpr long long kSampleEvery = 50;

bool touches(const ContactList& contacts, std::size_t row) {
  for (const auto& p : contacts.pair)
    if (p[0] == static_cast<std::int64_t>(row) || p[1] == static_cast<std::int64_t>(row)) return true;
  return false;
}

// The wall impulse over (t1, t2]: the interval means of the samples that
// fall in it times the sampling interval.
Vec3 wall_impulse(const Trajectory& t, double t1, double t2, double interval, bool top) {
  Vec3 sum = Vec3::Zero();
  const double eps = 1e-3 * interval;
  for (const auto& w : t.walls)
    if (w.time > t1 + eps && w.time < t2 + eps) sum += (top ? w.top_force : w.bottom_force) * interval;
  return sum;
}

struct Span {
  double t1, t2;
  Vec3 momentum;  // the sphere's contact impulse m dv + m a T e_y
};

// Spans between successive frames at which sphere `row` touches nothing.
std::vector<Span> free_spans(const Trajectory& t, std::size_t row, double gravity) {
  std::vector<Span> out;
  const double m = t.particles.mass(row);
  std::optional<std::size_t> last;
  for (std::size_t f = 0; f < t.frames.size(); ++f) {
    if (touches(t.contacts.at(f), row)) continue;
    if (last) {
      const auto& a = t.frames[*last];
      const auto& b = t.frames[f];
      const Vec3 dp = m * (b.velocity[row] - a.velocity[row]) + Vec3(0.0, m * gravity * (b.time - a.time), 0.0);
      out.push_back({a.time, b.time, dp});
    }
    last = f;
  }
  return out;
}

// Checks every span of `row` against its wall; returns how many of them
// held a real impact.
int check_wall(const Trajectory& t, std::size_t row, double gravity, double interval, bool top,
               double scale) {
  int impacts = 0;
  for (const Span& s : free_spans(t, row, gravity)) {
    const Vec3 on_wall = wall_impulse(t, s.t1, s.t2, interval, top);
    const Vec3 expected = -s.momentum;
    EXPECT_LE((on_wall - expected).norm(), kTolerance * scale)
        << (top ? "top" : "bottom") << " wall over (" << s.t1 << ", " << s.t2 << "] s: recorded impulse "
        << on_wall.transpose() << " N s, momentum balance " << expected.transpose() << " N s";
    if (expected.norm() > 1e3 * kTolerance * scale) {
      ++impacts;
      std::printf("%s wall impact over (%.6g, %.6g] s: recorded %.15g, momentum %.15g N s (y)\n",
                  top ? "top" : "bottom", s.t1, s.t2, on_wall.y(), expected.y());
    }
  }
  return impacts;
}

class WallImpulse : public ::testing::TestWithParam<std::string> {};

TEST_P(WallImpulse, WallForcesAreIntervalMeans) {
  const std::string engine = GetParam();
  if (const auto why = unavailable(engine); !why.empty()) GTEST_SKIP() << why;
  Case c = empty_cell_case(GravityMode::modified);
  set_steps(c, kPreshearSteps, kProductionSteps, kSampleEvery);
  const CellPlanes p = cell_planes(c);
  const double d = c.shear.geometry.diameter, gap = 0.05e-3;
  // Each above/below a wall sphere's centre (x, z = (i + 1/2) d): head on.
  const State s = empty_cell_state(
      c, {{ParticleKind::intruder, Vec3(0.5 * d, p.y_bottom + 0.5 * d + gap, 0.5 * d)},
          {ParticleKind::bed, Vec3(2.5 * d, p.y_top - 0.5 * d - gap, 2.5 * d)}});
  const Trajectory t = run(engine, c, s, "walls");
  EXPECT_EQ(t.header.wall_force_sampling, WallForceSampling::interval_mean);
  ASSERT_FALSE(t.walls.empty());
  const DerivedQuantities q = derive(c);
  const double interval = c.shear.output.wall_interval;
  const double span = static_cast<double>(kProductionSteps) * q.dt;
  std::size_t intruder = 0, bed = 0;
  for (std::size_t i = 0; i < t.particles.size(); ++i) {
    if (t.particles.kind[i] == ParticleKind::intruder) intruder = i;
    if (t.particles.kind[i] == ParticleKind::bed) bed = i;
  }
  const double g = c.shear.gravity.g;
  const int bottom = check_wall(t, intruder, q.intruder_gravity, interval, false,
                                t.particles.mass(intruder) * g * span);
  const int top = check_wall(t, bed, q.bed_gravity, interval, true, t.particles.mass(bed) * g * span);
  EXPECT_GE(bottom, 1) << engine << ": no span held the intruder's impact on the bottom wall";
  EXPECT_GE(top, 1) << engine << ": no span held the top wall's impact on the bed particle";
}

INSTANTIATE_TEST_SUITE_P(Engines, WallImpulse, ::testing::ValuesIn(engine_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace dembench::enginetest
