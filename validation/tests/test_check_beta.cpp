// β (Eq. 9, Fig. 5b): a weighted fit through the origin over sinking runs,
// with a test that the relation is linear.
#include <gtest/gtest.h>

#include "dembench/validation/checks.hpp"
#include "synthetic_campaign.hpp"

namespace dv = dembench::validation;
using dv::CheckStatus;
using dv::testing::find_check;

namespace {

const dv::CheckResult& beta_of(const std::vector<dv::Observables>& runs) {
  static dv::SuiteResult keep;
  keep = dv::run_checks(runs, dv::testing::fast_criteria());
  const auto* c = find_check(keep.engines.at(0), "beta");
  EXPECT_NE(c, nullptr);
  return *c;
}

}  // namespace

TEST(CheckBeta, TrueOnePassesAndTwoAndAHalfFails) {
  const auto& one = beta_of(dv::testing::paper_like_campaign("s", 1.0, false, 31));
  EXPECT_EQ(one.status, CheckStatus::pass) << one.detail;
  EXPECT_LE(one.ci_lo, 1.0);
  EXPECT_GE(one.ci_hi, 1.0);
  const auto& far = beta_of(dv::testing::paper_like_campaign("s", 2.5, false, 32));
  EXPECT_EQ(far.status, CheckStatus::fail) << far.detail;
  EXPECT_GT(far.ci_lo, 1.5);
}

TEST(CheckBeta, TwoNoisyRunsAreInconclusive) {
  auto runs = dv::testing::paper_like_campaign("s", 1.0, false, 33, 0.3);
  runs.resize(2);
  const auto& c = beta_of(runs);
  EXPECT_EQ(c.status, CheckStatus::inconclusive);
  EXPECT_NE(c.detail.find("3 needed"), std::string::npos) << c.detail;
}

TEST(CheckBeta, WideIntervalIsInconclusive) {
  auto all = dv::testing::paper_like_campaign("s", 1.0, false, 34, 0.0);
  std::vector<dv::Observables> runs{all[20], all[50], all[90]};
  for (auto& o : runs) {
    auto& v = o.values[dv::obs::segregation_velocity_dimless];
    v.uncertainty = 0.4 * v.value;  // sinking (> 1.96 σ), but poorly measured
  }
  const auto& c = beta_of(runs);
  EXPECT_EQ(c.status, CheckStatus::inconclusive) << c.detail;
  EXPECT_NE(c.detail.find("straddles"), std::string::npos) << c.detail;
}

TEST(CheckBeta, NonSinkingRunsAreLeftOut) {
  auto runs = dv::testing::paper_like_campaign("s", 1.0, false, 35);
  for (std::size_t k = 0; k < 10; ++k) {
    auto& v = runs[k].values[dv::obs::segregation_velocity_dimless];
    v.value = 0.3 * v.uncertainty;  // consistent with zero
  }
  const auto& c = beta_of(runs);
  EXPECT_EQ(c.status, CheckStatus::pass) << c.detail;
  EXPECT_NE(c.detail.find(std::to_string(runs.size() - 10) + " of " + std::to_string(runs.size())),
            std::string::npos)
      << c.detail;
}

// v̄_s ∝ X^2: no single β describes it, whatever its value.
TEST(CheckBeta, CurvedRelationFails) {
  auto runs = dv::testing::paper_like_campaign("s", 1.0, false, 36, 0.0);
  for (auto& o : runs) {
    auto& v = o.values[dv::obs::segregation_velocity_dimless];
    v.value = 40.0 * v.value * v.value;
    v.uncertainty = 0.02 * v.value;
  }
  const auto& c = beta_of(runs);
  EXPECT_EQ(c.status, CheckStatus::fail) << c.detail;
  EXPECT_NE(c.detail.find("relative curvature: 95 % interval"), std::string::npos) << c.detail;
}
