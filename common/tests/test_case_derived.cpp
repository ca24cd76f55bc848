// Derived quantities against hand calculations from design §3, §4 and §9.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace fs = std::filesystem;
using namespace dembench;

TEST(Derived, MixingRulesMatchTheirFormulas) {
  const Material a{"a", 1000, 2.0e9, 0.3, 0.4};
  const Material b{"b", 2000, 6.0e9, 0.2, 0.2};
  const double y = 1.0 / ((1 - 0.09) / 2.0e9 + (1 - 0.04) / 6.0e9);
  const double g = 1.0 / (2 * (2 - 0.3) * 1.3 / 2.0e9 + 2 * (2 - 0.2) * 1.2 / 6.0e9);
  EXPECT_NEAR(effective_youngs(a, b, 1.0), y, 1e-6 * y);
  EXPECT_NEAR(effective_youngs(a, b, 10.0), y / 10.0, 1e-6 * y);
  EXPECT_NEAR(effective_shear(a, b, 1.0), g, 1e-6 * g);
  EXPECT_DOUBLE_EQ(pair_friction(a, b), 0.2);
}

TEST(Derived, QuickCaseNumbers) {
  const auto c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  const auto q = derive(c);
  const double d = 0.009, r = d / 2;
  const double area = 10 * d * 6 * d;
  EXPECT_NEAR(q.wall_area, area, 1e-15);
  EXPECT_NEAR(q.load, 78.0 * area, 1e-12);
  EXPECT_NEAR(q.top_wall_mass, 78.0 * area / 9.81, 1e-12);
  // Bed-bed contact time at U = 1 m/s from design §9; the steel pairs are
  // shorter, and derive() takes the shortest pair.
  const double m = 1300 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double y = 1.0 / (2 * (1 - 0.43 * 0.43) / 2.9e7);
  const double tc_bed = 2.87 * std::pow((m / 2) * (m / 2) / ((r / 2) * y * y * 1.0), 0.2);
  EXPECT_LE(q.hertz_contact_time, tc_bed);
  EXPECT_GT(q.hertz_contact_time, 0.3 * tc_bed);
  EXPECT_NEAR(q.dt, std::min(0.02 * q.hertz_contact_time, q.dt_stability_bound), 1e-18);
  EXPECT_NEAR(q.rigidity_kappa, std::pow(y / 78.0, 2.0 / 3.0), 1e-9 * q.rigidity_kappa);
  EXPECT_NEAR(q.preshear_time, 5.0 * 15 * d / 1.0, 1e-12);
  // 10 x 6 wall spheres per layer plus 2 fins of 6 spheres, two walls.
  EXPECT_EQ(q.wall_particles, 2 * (60 + 12));
}

TEST(Derived, CollisionContactTimeIsHertz) {
  const auto c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases/collisions/head_on_glass.toml");
  const auto q = derive(c);
  const double r = 0.01;
  const double m = 2800 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double y = 48e9 / (2 * (1 - 0.04));
  const double tc = 2.87 * std::pow((m / 2) * (m / 2) / ((r / 2) * y * y * 20.0), 0.2);
  EXPECT_NEAR(q.hertz_contact_time, tc, 1e-9 * tc);
  EXPECT_NEAR(q.relative_speed, 20.0, 1e-12);
  EXPECT_NEAR(q.dt, 0.002 * tc, 1e-9 * tc);
}

// Issue #14: each gravity mode's production accelerations, computed once.
TEST(Derived, GravityModesGiveTheirAccelerations) {
  auto c = load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml");
  const double g = c.shear.gravity.g;
  const double rho_l = c.materials.at(c.shear.particles.bed_material).density;
  const double rho_h = c.materials.at(c.shear.particles.intruder_material).density;
  // modified: the net weight (rho_h - rho_l) V g on each intruder, Eq. 3's.
  c.shear.gravity.mode = GravityMode::modified;
  EXPECT_DOUBLE_EQ(derive(c).intruder_gravity, g * (1.0 - rho_l / rho_h));
  EXPECT_EQ(derive(c).bed_gravity, 0.0);
  c.shear.gravity.mode = GravityMode::intruder_weight;
  EXPECT_EQ(derive(c).intruder_gravity, g);
  EXPECT_EQ(derive(c).bed_gravity, 0.0);
  c.shear.gravity.mode = GravityMode::full;
  EXPECT_EQ(derive(c).intruder_gravity, g);
  EXPECT_EQ(derive(c).bed_gravity, g);
}
