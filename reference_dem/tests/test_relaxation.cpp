// The damped relaxation of a compacted bed: velocity damping, the time-step
// change, the slow-mode estimate, and a piston compaction that reaches its
// kinetic-energy criterion where ringing down on contact damping does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rdem/error.hpp"
#include "rdem/relaxation.hpp"
#include "rdem/shear_cell.hpp"
#include "test_support.hpp"

namespace rdem {
namespace {

Config two_body_config() {
  Config c;
  c.lx = c.lz = 1.0;
  c.materials = {Material{2.9e7, 0.43, 0.3}};
  c.dt = 1e-5;
  c.skin = 1e-3;
  return c;
}

ParticleInit body(double x, double y, Group g, std::array<double, 3> v = {}) {
  ParticleInit p;
  p.x = {x, y, 0.5};
  p.v = v;
  p.w = {0.0, 0.0, 3.0};
  p.radius = 0.004;
  p.density = 1300.0;
  p.group = g;
  return p;
}

TEST(Relaxation, DampMotionScalesFreeBodiesAndTheFreeTopWall) {
  Config c = two_body_config();
  c.top_mode = TopWallMode::free_y;
  c.top_load = 1.0;
  Simulation sim(c, {body(0.1, 0.1, Group::frozen), body(0.5, 0.9, Group::top_wall),
                     body(0.3, 0.5, Group::free, {1.0, -2.0, 0.5})});
  sim.setup();
  for (int k = 0; k < 10; ++k) sim.step();
  const double vw = sim.top_wall_velocity_y();
  const double ke = sim.kinetic_energy();
  ASSERT_LT(vw, 0.0);
  sim.damp_motion(0.5);
  EXPECT_NEAR(sim.kinetic_energy(), 0.25 * ke, 1e-12 * ke);
  EXPECT_DOUBLE_EQ(sim.top_wall_velocity_y(), 0.5 * vw);
  EXPECT_DOUBLE_EQ(sim.velocities()[1][1], 0.5 * vw);  // the wall's particles follow
  EXPECT_EQ(sim.velocities()[0], (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_THROW(sim.damp_motion(1.5), Error);
}

TEST(Relaxation, SetTimeStepChangesTheDrift) {
  Simulation sim(two_body_config(), {body(0.3, 0.5, Group::free, {1.0, 0.0, 0.0})});
  sim.setup();
  sim.step();
  const double x1 = sim.positions()[0][0];
  sim.set_time_step(2e-5);
  sim.step();
  EXPECT_NEAR(sim.positions()[0][0] - x1, 2e-5, 1e-15);
  EXPECT_DOUBLE_EQ(sim.config().dt, 2e-5);
  EXPECT_THROW(sim.set_time_step(0.0), Error);
}

TEST(Relaxation, BedCompressionFrequencyOfTheQuickCell) {
  // Hand value for acetate at scale 100 under 78 Pa, d = 9 mm, h = 15 d:
  // F = P d^2, delta = (3F / (4 Y* sqrt(R*)))^(2/3), k = 1.5 F / delta,
  // omega = (pi / 2) sqrt(k / m) / 15.
  BedColumn b{Material{2.9e7, 0.43, 0.3}, 0.0045, 1300.0, 78.0, 15 * 0.009};
  const double y = 1.0 / (2.0 * (1.0 - 0.43 * 0.43) / 2.9e7);
  const double f = 78.0 * 0.009 * 0.009;
  const double delta = std::pow(3.0 * f / (4.0 * y * std::sqrt(0.00225)), 2.0 / 3.0);
  const double m = 4.0 / 3.0 * std::acos(-1.0) * std::pow(0.0045, 3) * 1300.0;
  const double want = 0.5 * std::acos(-1.0) * std::sqrt(1.5 * f / delta / m) / 15.0;
  EXPECT_NEAR(bed_compression_frequency(b), want, 1e-9 * want);
  b.pressure = 0.0;
  EXPECT_THROW(bed_compression_frequency(b), Error);
}

struct Compacted {
  CompactionResult result;
  double gap = 0.0;
};

Compacted compact_small_cell(bool damped, std::uint64_t seed = 5) {
  const ShearCellSpec s = test::small_shear_cell(seed);
  const Config c = test::small_shear_cell_config(s);
  const double load = c.top_load;
  Simulation sim(c, build_loose_shear_cell(s));
  CompactionSpec cs;
  cs.load = load;
  cs.wall_mass = c.top_mass;
  cs.max_time = 1.0;
  cs.ke_threshold = 1e-6 * load * 0.009;  // the case default, compaction_ke_ratio 1e-6
  cs.min_time = 0.05;
  if (damped) {
    cs.slow_mode_frequency =
        bed_compression_frequency(BedColumn{c.materials[0], s.mean_radius, 1300.0, 78.0, s.bed_height});
    cs.fast_dt_factor = 2.0;
    cs.ring_periods = 10.0;
  }
  Compacted out;
  out.result = compact(sim, cs, Hooks{});
  out.gap = measure_gap(sim).h();
  EXPECT_DOUBLE_EQ(sim.config().dt, 1e-5);  // restored
  return out;
}

// The time to the criterion of one cell is chaotic: rounding alone (the
// order of a sum, another compiler's contractions) moved it from 0.39 s to
// 0.51 s. So the time is judged on the median of three cells.
TEST(Relaxation, DampedCompactionReachesTheCriterionWhereRingingDownDoesNot) {
  const Compacted ringing = compact_small_cell(false);
  EXPECT_FALSE(ringing.result.converged) << ringing.result.kinetic_energy;
  std::vector<double> times;
  for (const std::uint64_t seed : {5U, 6U, 7U}) {
    const Compacted damped = compact_small_cell(true, seed);
    ASSERT_TRUE(damped.result.converged) << "seed " << seed << ": " << damped.result.kinetic_energy;
    EXPECT_GT(damped.result.piston_steps, 0);
    EXPECT_GT(damped.result.damped_steps, 0);
    times.push_back(damped.result.time);
    // The same packing: the gap within a few overlaps' worth of the ringing one.
    if (seed == 5) {
      EXPECT_NEAR(damped.gap, ringing.gap, 0.02 * ringing.gap);
    }
  }
  std::sort(times.begin(), times.end());
  EXPECT_LT(times[1], 0.5 * ringing.result.time) << times[0] << " " << times[1] << " " << times[2];
}

}  // namespace
}  // namespace rdem
