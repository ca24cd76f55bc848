// The segregation velocity is measured relative to the bed: a bed that
// swells or compacts uniformly must not change it (docs/design.md,
// "Segregation velocity").
#include <gtest/gtest.h>

#include <cmath>

#include "dembench/validation/observables.hpp"
#include "synthetic.hpp"

namespace dv = dembench::validation;
using dv::testing::SyntheticShear;

namespace {

dv::Observables run(const SyntheticShear& s) {
  dv::ExtractOptions opt;
  opt.stationarity_test = false;  // the same window with and without swelling
  return dv::extract(dv::testing::make_shear_trajectory(s), dv::testing::info_for(s), opt);
}

double true_mean(const SyntheticShear& s) {
  double m = 0.0;
  const auto v = dv::testing::intruder_speeds(s);
  for (double x : v) m += x;
  return m / static_cast<double>(v.size());
}

}  // namespace

class UniformStrain : public ::testing::TestWithParam<double> {};

TEST_P(UniformStrain, LeavesTheSegregationVelocityUnchanged) {
  SyntheticShear still;
  still.sink_speed = 0.02;
  SyntheticShear moving = still;
  moving.swell = GetParam();
  const auto a = run(still), b = run(moving);
  const double va = a.at(dv::obs::segregation_velocity).value;
  const double vb = b.at(dv::obs::segregation_velocity).value;
  EXPECT_NEAR(vb, va, 1e-9 * std::abs(va));
  const auto& m = b.at(dv::obs::segregation_velocity);
  EXPECT_NEAR(m.value, true_mean(moving), 3.0 * m.uncertainty);
}

// +30 %: a bed swelling fast enough to lift the intruders faster than they
// sink in absolute y; -20 %: a compacting bed.
INSTANTIATE_TEST_SUITE_P(SwellAndCompact, UniformStrain, ::testing::Values(0.3, -0.2));

TEST(Segregation, AbsoluteHeightsWouldHaveReadSwellingAsRising) {
  // The guard of the test above: in this trajectory the intruders do rise
  // in absolute y, so a fit in absolute y would report v_s < 0.
  SyntheticShear s;
  s.sink_speed = 0.02;
  s.swell = 0.3;
  const auto t = dv::testing::make_shear_trajectory(s);
  const auto& first = t.frames.front();
  const auto& last = t.frames.back();
  double rise = 0.0;
  for (std::size_t i = 0; i < t.particles.size(); ++i)
    if (t.particles.kind[i] == dembench::ParticleKind::intruder)
      rise += last.position[i].y() - first.position[i].y();
  EXPECT_GT(rise, 0.0);
  EXPECT_GT(run(s).at(dv::obs::segregation_velocity).value, 0.0);
}

TEST(Segregation, UncertaintyCoversTimeBlocksAndIntruders) {
  SyntheticShear s;
  s.sink_speed = 0.02;
  const auto o = run(s);
  const auto& m = o.at(dv::obs::segregation_velocity);
  EXPECT_EQ(m.samples, s.intruders);
  EXPECT_GE(m.blocks, 3);
  EXPECT_GE(m.uncertainty, m.spread / std::sqrt(static_cast<double>(s.intruders)) * (1 - 1e-12));
}
