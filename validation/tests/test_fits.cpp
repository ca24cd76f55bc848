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
