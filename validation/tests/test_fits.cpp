#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dembench/validation/fits.hpp"

namespace dv = dembench::validation;

namespace {
// z = z_c (I/I_c)^-a, a = a_lo below I_c and a_hi above.
double two_power(double i, double ic, double zc, double alo, double ahi) {
  return zc * std::pow(i / ic, i < ic ? -alo : -ahi);
}
}  // namespace

TEST(Fits, TwoPowerLawsRecoverBreakpointAndExponents) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double ic = 0.5, zc = 2.0, alo = 1.0 / 3.0, ahi = 1.0;
  std::vector<double> i, z;
  for (int k = 0; k < 40; ++k) {
    const double x = 0.05 * std::pow(60.0, k / 39.0);  // 0.05 .. 3
    i.push_back(x);
    z.push_back(two_power(x, ic, zc, alo, ahi) * std::exp(0.03 * n01(rng)));
  }
  const auto f = dv::fit_power_law_transition(i, z, 500, 1);
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(f.i_c_ci.contains(ic)) << f.i_c_ci.lo << " " << f.i_c_ci.hi;
  EXPECT_TRUE(f.a_lo_ci.contains(alo)) << f.a_lo_ci.lo << " " << f.a_lo_ci.hi;
  EXPECT_TRUE(f.a_hi_ci.contains(ahi)) << f.a_hi_ci.lo << " " << f.a_hi_ci.hi;
  // Informative intervals, not everything-goes.
  EXPECT_LT(f.a_lo_ci.hi - f.a_lo_ci.lo, 0.2);
  EXPECT_LT(f.a_hi_ci.hi - f.a_hi_ci.lo, 0.4);
  EXPECT_LT(f.i_c_ci.hi / f.i_c_ci.lo, 1.6);
  EXPECT_NEAR(f.z_c, zc, 0.1 * zc);
}

TEST(Fits, TwoSegmentIsExactWithoutNoise) {
  std::vector<double> u, v;
  for (int k = 0; k < 21; ++k) {
    u.push_back(-2.0 + 0.2 * k);
    v.push_back(u.back() < 0.3 ? 1.0 + 0.5 * (u.back() - 0.3) : 1.0 - 2.0 * (u.back() - 0.3));
  }
  const auto f = dv::fit_two_segment(u, v);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.u_c, 0.3, 1e-3);
  EXPECT_NEAR(f.slope_lo, 0.5, 1e-3);
  EXPECT_NEAR(f.slope_hi, -2.0, 1e-3);
}

TEST(Fits, SyntheticMasterCurveRecoversBeta) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double beta = 1.3;
  std::vector<double> x, y;
  for (double rho : {2.0, 3.0, 6.0})
    for (int k = 0; k < 12; ++k) {
      const double i = 0.06 * std::pow(25.0, k / 11.0);
      const double z = two_power(i, 0.5, 2.0, 1.0 / 3.0, 1.0);
      const double xv = z * (rho - 1) * i / (6 * std::sqrt(rho));
      x.push_back(xv);
      y.push_back(xv / beta * (1 + 0.05 * n01(rng)));
    }
  const auto f = dv::fit_beta(x, y);
  ASSERT_TRUE(f.ok);
  EXPECT_GT(f.beta_err, 0.0);
  EXPECT_LT(f.beta_err, 0.05 * beta);
  EXPECT_NEAR(f.beta, beta, 3 * f.beta_err);
}

TEST(Fits, MasterCurveIsExactForItsOwnForm) {
  std::vector<double> x, y;
  for (int k = 0; k < 9; ++k) {
    x.push_back(0.1 * std::pow(2.0, k));
    const double l = std::log(x.back());
    y.push_back(0.2 + 0.1 * l - 0.03 * l * l);
  }
  const auto m = dv::fit_master_curve(x, y);
  EXPECT_NEAR(m(0.7), 0.2 + 0.1 * std::log(0.7) - 0.03 * std::pow(std::log(0.7), 2), 1e-12);
  EXPECT_NEAR(m.rel_scatter, 0.0, 1e-12);
  EXPECT_TRUE(m.covers(1.0));
  EXPECT_FALSE(m.covers(100.0));
}

TEST(Fits, PowerLawAndOriginLine) {
  std::vector<double> x{1, 2, 5}, y;
  for (double v : x) y.push_back(0.4 * std::pow(v, 0.66));
  const auto p = dv::fit_power_law(x, y);
  EXPECT_NEAR(p.exponent, 0.66, 1e-12);
  EXPECT_NEAR(p.prefactor, 0.4, 1e-12);
  std::vector<double> yy;
  for (double v : x) yy.push_back(3.0 * v);
  const auto o = dv::fit_through_origin(x, yy);
  EXPECT_NEAR(o.slope, 3.0, 1e-12);
  EXPECT_NEAR(o.intercept, 0.0, 1e-12);
  EXPECT_NEAR(o.r2, 1.0, 1e-12);
}

TEST(Fits, DistinctLevelsGroupWithinToleranceOrUncertainty) {
  // 5 % in ln I, against the group's first value.
  const auto lv = dv::distinct_levels({0.1, 0.102, 0.104, 0.2, 0.209, 0.5}, {}, 0.05);
  ASSERT_EQ(lv.size(), 3U);
  EXPECT_NEAR(lv[0], 0.102, 1e-3);
  // A dense sweep does not chain into one level.
  std::vector<double> dense;
  for (int k = 0; k < 10; ++k) dense.push_back(0.1 * std::pow(1.04, k));
  EXPECT_GE(dv::distinct_levels(dense, {}, 0.05).size(), 4U);
  // Values that agree within their uncertainty are one level.
  EXPECT_EQ(dv::distinct_levels({1.0, 1.2}, {0.15, 0.15}, 0.05).size(), 1U);
  EXPECT_EQ(dv::distinct_levels({1.0, 1.2}, {0.01, 0.01}, 0.05).size(), 2U);
  const auto sides = dv::count_sides({0.1, 0.2, 0.5, 1.0}, 0.3);
  EXPECT_EQ(sides.below, 2U);
  EXPECT_EQ(sides.above, 2U);
}

TEST(Fits, OriginLineTestsItsForm) {
  std::vector<double> x{0.7, 1.15, 2.04}, lin, curved, err{0.01, 0.01, 0.01};
  for (double v : x) {
    lin.push_back(0.3 * v);
    curved.push_back(0.3 * v + 0.3 * v * v);
  }
  const auto a = dv::fit_through_origin(x, lin, err);
  EXPECT_NEAR(a.slope, 0.3, 1e-12);
  EXPECT_NEAR(a.curvature, 0.0, 1e-9);
  EXPECT_NEAR(a.intercept, 0.0, 1e-9);
  EXPECT_GT(a.slope_err, 0.0);  // exact fit: the stated errors alone
  const auto b = dv::fit_through_origin(x, curved, err);
  EXPECT_NEAR(b.curvature, 2.04, 1e-6);  // q x_max / s
  EXPECT_GT(b.curvature - 1.96 * b.curvature_err, 0.5);
  // Two points determine a line: its intercept error is not known.
  EXPECT_TRUE(std::isnan(dv::fit_through_origin({1.0, 2.0}, {1.0, 2.5}).intercept_err));
}

TEST(Fits, WeightedBetaUsesBothErrors) {
  std::vector<double> x, y, ex, ey;
  for (int k = 1; k <= 6; ++k) {
    x.push_back(0.01 * k);
    y.push_back(0.01 * k / 1.25);
    ex.push_back(0.001 * k);
    ey.push_back(0.0005 * k);
  }
  const auto f = dv::fit_beta(x, y, ex, ey);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.beta, 1.25, 1e-9);
  EXPECT_TRUE(f.beta_ci.contains(1.25));
  // x errors of 10 % dominate: the interval is wider than the y errors alone give.
  const auto g = dv::fit_beta(x, y, {}, ey);
  EXPECT_GT(f.beta_ci.hi - f.beta_ci.lo, g.beta_ci.hi - g.beta_ci.lo);
}

TEST(Fits, FixedBreakTwoSegment) {
  std::vector<double> u, v;
  for (int k = 0; k < 11; ++k) {
    u.push_back(-1.0 + 0.2 * k);
    v.push_back(u.back() < 0.0 ? 0.5 * u.back() : 0.0);
  }
  const auto f = dv::fit_two_segment_at(u, v, 0.0);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.slope_lo, 0.5, 1e-9);
  EXPECT_NEAR(f.slope_hi, 0.0, 1e-9);
  EXPECT_FALSE(dv::fit_two_segment_at(u, v, 0.95).ok);  // one point above
}

TEST(Fits, PercentileIntervalNeedsEnoughSamples) {
  std::vector<double> s;
  for (int k = 0; k <= 100; ++k) s.push_back(k);
  const auto ci = dv::percentile_interval(s);
  EXPECT_NEAR(ci.lo, 2.5, 1e-9);
  EXPECT_NEAR(ci.hi, 97.5, 1e-9);
  EXPECT_FALSE(dv::percentile_interval({1.0, 2.0, 3.0}).finite());
}
