// The loose shear cell: walls, fins, no overlaps, intruder placement, and
// the same seed giving the same state bit for bit (compaction included).
#include <gtest/gtest.h>

#include <cmath>

#include "rdem/shear_cell.hpp"
#include "test_support.hpp"

namespace rdem {
namespace {


TEST(ShearBuild, WallsFinsAndALooseNonOverlappingPacking) {
  const ShearCellSpec s = test::small_shear_cell(3);
  const auto p = build_loose_shear_cell(s);
  int frozen = 0, top = 0, intruders = 0, bed = 0;
  for (const auto& q : p) {
    if (q.group == Group::frozen) ++frozen;
    else if (q.group == Group::top_wall) ++top;
    else if (q.intruder) ++intruders;
    else ++bed;
  }
  // 6 x 4 monolayer plus 2 fins of 4 spheres, per wall
  EXPECT_EQ(frozen, 24 + 8);
  EXPECT_EQ(top, 24 + 8);
  EXPECT_EQ(intruders, 3);
  EXPECT_EQ(bed, s.bed_count);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p[i].group != Group::free && p[j].group != Group::free) continue;
      double dx = p[i].x[0] - p[j].x[0], dz = p[i].x[2] - p[j].x[2];
      dx -= s.lx * std::round(dx / s.lx);
      dz -= s.lz * std::round(dz / s.lz);
      const double dy = p[i].x[1] - p[j].x[1];
      ASSERT_GE(std::sqrt(dx * dx + dy * dy + dz * dz), p[i].radius + p[j].radius) << i << " " << j;
    }
  // Intruders lie in the upper third of the loose bed.
  double y_lo = 1e9, y_hi = -1e9;
  for (const auto& q : p)
    if (q.group == Group::free) {
      y_lo = std::min(y_lo, q.x[1]);
      y_hi = std::max(y_hi, q.x[1]);
    }
  for (const auto& q : p)
    if (q.intruder) {
      EXPECT_GT(q.x[1], y_lo + 0.6 * (y_hi - y_lo));
    }
}

TEST(ShearBuild, SameSeedSameStateDifferentSeedDifferentState) {
  const auto a = build_loose_shear_cell(test::small_shear_cell(11));
  const auto b = build_loose_shear_cell(test::small_shear_cell(11));
  const auto c = build_loose_shear_cell(test::small_shear_cell(12));
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].radius, b[i].radius);
    differs = differs || a[i].x != c[i].x;
  }
  EXPECT_TRUE(differs);
}

TEST(ShearBuild, CompactionIsDeterministicAndCompresses) {
  auto compacted = [] {
    const ShearCellSpec s = test::small_shear_cell(5);
    const Config c = test::small_shear_cell_config(s);
    const double load = c.top_load;
    Simulation sim(c, build_loose_shear_cell(s));
    const double h0 = measure_gap(sim).h();
    CompactionSpec cs;
    cs.load = load;
    cs.wall_mass = load / 9.81;
    cs.max_time = 0.15;
    cs.ke_threshold = 0.0;  // run the full time
    compact(sim, cs, Hooks{});
    EXPECT_LT(measure_gap(sim).h(), 0.8 * h0);
    return sim.positions();
  };
  EXPECT_EQ(compacted(), compacted());
}

}  // namespace
}  // namespace rdem
