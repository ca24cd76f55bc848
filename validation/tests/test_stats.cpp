#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dembench/validation/stats.hpp"

namespace dv = dembench::validation;

namespace {
std::vector<double> ar1(std::size_t n, double phi, std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> x(n);
  double v = n01(rng) / std::sqrt(1.0 - phi * phi);
  for (auto& e : x) {
    v = phi * v + n01(rng);
    e = v;
  }
  return x;
}
}  // namespace

// AR(1): tau_int = (1 + phi) / (2 (1 - phi)) exactly.
TEST(Stats, CorrelationTimeOfAr1) {
  std::mt19937_64 rng(3);
  const double phi = 0.8;
  const double expected = (1 + phi) / (2 * (1 - phi));  // 4.5
  const auto x = ar1(40000, phi, rng);
  EXPECT_NEAR(dv::integrated_correlation_time(x), expected, 0.15 * expected);
}

TEST(Stats, WhiteNoiseIsUncorrelated) {
  std::mt19937_64 rng(4);
  const auto x = ar1(20000, 0.0, rng);
  EXPECT_NEAR(dv::integrated_correlation_time(x), 0.5, 0.1);
}

// The block-average error must cover the true mean (0) about 68 % of the
// time for correlated data, where the naive error would cover far less.
TEST(Stats, BlockErrorHasNominalCoverage) {
  std::mt19937_64 rng(5);
  int covered = 0, naive_covered = 0;
  const int trials = 300;
  for (int k = 0; k < trials; ++k) {
    const auto x = ar1(1000, 0.9, rng);
    const auto s = dv::block_average(x);
    if (std::abs(s.mean) <= s.std_error) ++covered;
    if (std::abs(s.mean) <= s.std_dev / std::sqrt(1000.0)) ++naive_covered;
    EXPECT_GE(s.blocks, 4U);
  }
  const double frac = static_cast<double>(covered) / trials;
  EXPECT_GT(frac, 0.55);
  EXPECT_LT(frac, 0.85);
  EXPECT_LT(static_cast<double>(naive_covered) / trials, 0.4);
}

TEST(Stats, LineFitIsExactOnALine) {
  std::vector<double> x{0, 1, 2, 3, 4}, y;
  for (double v : x) y.push_back(2.5 - 0.75 * v);
  const auto f = dv::fit_line(x, y);
  EXPECT_NEAR(f.slope, -0.75, 1e-12);
  EXPECT_NEAR(f.intercept, 2.5, 1e-12);
  EXPECT_NEAR(f.slope_err, 0.0, 1e-12);
}

TEST(Stats, LeadingDriftIsDropped) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> x(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = (i < 200 ? 10.0 : 0.0) + n01(rng);
  EXPECT_EQ(dv::leading_blocks_to_drop(x, 10, 3.0), 2U);
  std::vector<double> steady(1000);
  for (auto& v : steady) v = n01(rng);
  EXPECT_EQ(dv::leading_blocks_to_drop(steady, 10, 4.0), 0U);
}
