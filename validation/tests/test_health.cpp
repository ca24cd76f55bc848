// Run health on synthetic trajectories whose answer is known: a steady run
// that holds its set pressure is healthy; one whose top wall misses the set
// value, or whose gap still drifts, is not, and says why.
#include <gtest/gtest.h>

#include "dembench/validation/observables.hpp"
#include "synthetic.hpp"

namespace dv = dembench::validation;
using dv::testing::SyntheticShear;

namespace {

dv::Observables run(const SyntheticShear& s) {
  return dv::extract(dv::testing::make_shear_trajectory(s), dv::testing::info_for(s));
}

bool mentions(const dv::RunHealth& h, const std::string& word) {
  for (const auto& r : h.reasons)
    if (r.find(word) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Health, SteadyRunHoldingItsPressureIsHealthy) {
  const SyntheticShear s;
  const auto o = run(s);
  ASSERT_TRUE(o.health.judged);
  EXPECT_TRUE(o.health.healthy) << (o.health.reasons.empty() ? "" : o.health.reasons.front());
  EXPECT_FALSE(o.health.settling);
  // The bottom wall carries the set pressure plus the intruders' net weight.
  const double w = dv::testing::weight_per_area(s);
  EXPECT_NEAR(o.health.top_expected, s.pressure - 0.5 * w, 1e-9);
  EXPECT_NEAR(o.health.bottom_expected, s.pressure + 0.5 * w, 1e-9);
  EXPECT_NEAR(o.health.bottom_measured, o.health.bottom_expected, 0.01 * s.pressure);
  EXPECT_LT(std::abs(o.health.gap_drift), 1e-9);
}

TEST(Health, TopWallBelowItsSetPressureIsUnhealthy) {
  SyntheticShear s;
  s.top_force_factor = 0.8;  // 20 % low, the tolerance is 10 %
  const auto o = run(s);
  ASSERT_TRUE(o.health.judged);
  EXPECT_FALSE(o.health.healthy);
  EXPECT_TRUE(mentions(o.health, "top wall"));
  EXPECT_FALSE(mentions(o.health, "bottom wall"));
  // A wall that misses its load is not cured by a longer pre-shear.
  EXPECT_FALSE(o.health.settling);
}

TEST(Health, BottomWallWithoutTheIntrudersWeightIsUnhealthy) {
  SyntheticShear s;
  s.rho_heavy = 7900.0;  // steel: 8 intruders weigh about 29 Pa in the 10 d x 6 d box
  auto t = dv::testing::make_shear_trajectory(s);
  const double area = s.cells_x * s.d * s.cells_z * s.d;
  for (auto& w : t.walls) w.bottom_force.y() = -std::abs(w.top_force.y());
  const auto o = dv::extract(t, dv::testing::info_for(s));
  EXPECT_FALSE(o.health.healthy);
  EXPECT_TRUE(mentions(o.health, "bottom wall"));
  EXPECT_GT(dv::testing::weight_per_area(s), 0.2 * o.health.top_measured) << area;
}

TEST(Health, SwellingGapIsUnhealthy) {
  SyntheticShear s;
  s.swell = 0.1;  // the gap grows by 10 % over the window; the bound is 2 %
  dv::ExtractOptions opt;
  opt.stationarity_test = false;
  const auto o = dv::extract(dv::testing::make_shear_trajectory(s), dv::testing::info_for(s), opt);
  EXPECT_FALSE(o.health.healthy);
  EXPECT_TRUE(mentions(o.health, "gap drifts"));
  EXPECT_NEAR(o.health.gap_drift, 0.1, 0.01);
  // The walls held their loads: the run was still settling.
  EXPECT_TRUE(o.health.settling);
  const auto back = dv::observables_from_json(dv::to_json(o), "round trip");
  EXPECT_TRUE(back.health.settling);
}

TEST(Health, NoWallRecordIsNotJudged) {
  const SyntheticShear s;
  auto t = dv::testing::make_shear_trajectory(s);
  t.walls.clear();
  const auto o = dv::extract(t, dv::testing::info_for(s));
  EXPECT_FALSE(o.health.judged);
  EXPECT_FALSE(o.health.healthy);
  EXPECT_FALSE(o.health.reasons.empty());
}

TEST(Health, SurvivesTheJsonRoundTrip) {
  SyntheticShear s;
  s.top_force_factor = 0.8;
  const auto o = run(s);
  const auto back = dv::observables_from_json(dv::to_json(o), "round trip");
  EXPECT_EQ(back.health.judged, o.health.judged);
  EXPECT_EQ(back.health.healthy, o.health.healthy);
  EXPECT_EQ(back.health.reasons, o.health.reasons);
  EXPECT_DOUBLE_EQ(back.health.top_measured, o.health.top_measured);
  EXPECT_EQ(back.run.gravity_mode, "modified");
  EXPECT_DOUBLE_EQ(back.run.intruder_gravity, o.run.intruder_gravity);
}

TEST(Health, ObservablesWithoutHealthAreNotJudged) {
  const auto o = run(SyntheticShear{});
  auto j = dv::to_json(o);
  j.erase("health");
  const auto back = dv::observables_from_json(j, "schema 1.0 file");
  EXPECT_FALSE(back.health.judged);
  EXPECT_FALSE(back.health.healthy);
}
