#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dembench/error.hpp"
#include "dembench/validation/checks.hpp"
#include "dembench/validation/criteria.hpp"
#include "synthetic.hpp"
#include "synthetic_campaign.hpp"

namespace dv = dembench::validation;

namespace {

const dv::CheckResult* find(const dv::EngineAnalysis& e, const std::string& id,
                            const std::string& scope = {}) {
  for (const auto& c : e.checks)
    if (c.id == id && (scope.empty() || c.scope == scope)) return &c;
  return nullptr;
}

dv::Criteria criteria() { return dv::testing::fast_criteria(); }

}  // namespace

TEST(Checks, CriteriaFileNamesWhatEachCriterionReproduces) {
  const auto c = criteria();
  for (const char* id : {"i_collapse", "density_linear", "traditional_exponent",
                         "density_collapse", "transition_exponent_low",
                         "transition_exponent_high", "transition_breakpoint", "mu_saturation",
                         "phi_at_breakpoint", "beta", "agreement"}) {
    ASSERT_TRUE(c.items.count(id)) << id;
    EXPECT_FALSE(c.at(id).reproduces.empty()) << id;
  }
  EXPECT_EQ(c.at("density_linear").number_lists.at("target_inertia").size(), 4U);
  EXPECT_THROW(dv::parse_criteria("[x]\nmax = 1\n", "inline"), dembench::Error);
}

TEST(Checks, PaperLikeCampaignReproducesEveryClaim) {
  const auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, 1);
  const auto r = dv::run_checks(runs, criteria());
  ASSERT_EQ(r.engines.size(), 1U);
  const auto& e = r.engines[0];
  for (const auto& c : e.checks)
    EXPECT_EQ(c.status, dv::CheckStatus::pass)
        << c.id << " " << c.scope << " value " << c.value << " ± " << c.uncertainty << " ("
        << c.criterion << ") " << c.detail;
  EXPECT_NEAR(e.z_fit.i_c, 0.5, 0.05);
  EXPECT_NEAR(e.beta.beta, 1.0, 3 * e.beta.beta_err + 0.01);
  EXPECT_EQ(e.fixed.size(), 4U);
  EXPECT_FALSE(r.any_failed());
}

TEST(Checks, WrongBetaAndGammaBarScalingAreFindings) {
  // vbar_s proportional to gamma-bar alone: I does not collapse better.
  auto runs = dv::testing::paper_like_campaign("synthetic", 2.5, true, 2);
  const auto r = dv::run_checks(runs, criteria());
  const auto& e = r.engines[0];
  const auto* beta = find(e, "beta");
  ASSERT_NE(beta, nullptr);
  EXPECT_EQ(beta->status, dv::CheckStatus::fail);
  const auto* col = find(e, "i_collapse");
  ASSERT_NE(col, nullptr);
  EXPECT_EQ(col->status, dv::CheckStatus::fail) << col->value;
  EXPECT_TRUE(r.any_failed());
}

TEST(Checks, TooFewRunsAreSkippedNotFailed) {
  auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, 3);
  runs.resize(2);  // below every criterion's minimum (beta needs 3)
  const auto r = dv::run_checks(runs, criteria());
  for (const auto& c : r.engines[0].checks)
    EXPECT_EQ(c.status, dv::CheckStatus::skipped) << c.id << " " << c.scope;
  EXPECT_FALSE(r.any_failed());
}

TEST(Checks, CrossEngineAgreementFlagsTheShiftedObservable) {
  auto a = dv::testing::paper_like_campaign("alpha", 1.0, false, 4);
  auto b = a;
  for (auto& o : b) {
    o.run.engine = "beta";
    o.values[dv::obs::shear_rate].value *= 1.2;  // 20 % off, errors 1 %
    o.values[dv::obs::pressure].value *= 1.01;   // within tolerance
  }
  a.insert(a.end(), b.begin(), b.end());
  const auto r = dv::run_checks(a, criteria());
  ASSERT_EQ(r.engines.size(), 2U);
  bool saw_rate = false, saw_p = false;
  for (const auto& c : r.agreement_checks) {
    if (c.scope == "shear_rate: alpha vs beta") {
      saw_rate = true;
      EXPECT_EQ(c.status, dv::CheckStatus::fail);
      EXPECT_DOUBLE_EQ(c.value, 0.0);
    }
    if (c.scope == "pressure: alpha vs beta") {
      saw_p = true;
      EXPECT_EQ(c.status, dv::CheckStatus::pass);
    }
  }
  EXPECT_TRUE(saw_rate && saw_p);
  // 7 of the 9 listed observables exist in these runs (no wall stresses).
  EXPECT_EQ(r.agreement.size(), a.size() / 2 * 7);
}

// Intruders that rise (v̄_s < 0, as the steel cases of the quick campaign
// gave): the density checks still fail, with a non-negative uncertainty and
// no made-up exponent.
TEST(Checks, RisingIntrudersGiveNoPowerLawAndPositiveUncertainties) {
  auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, 5);
  for (auto& o : runs)
    for (const char* k : {dv::obs::segregation_velocity, dv::obs::segregation_velocity_dimless}) {
      auto it = o.values.find(k);
      if (it != o.values.end()) it->second.value = -std::abs(it->second.value);
    }
  const auto r = dv::run_checks(runs, criteria());
  const auto& e = r.engines[0];
  int seen = 0;
  for (const auto& c : e.checks) {
    if (c.id == "density_linear" && std::isfinite(c.uncertainty)) {
      EXPECT_GE(c.uncertainty, 0.0) << c.scope;
    }
    if (c.id != "traditional_exponent" || c.status == dv::CheckStatus::skipped) continue;
    ++seen;
    EXPECT_EQ(c.status, dv::CheckStatus::fail) << c.scope;
    EXPECT_FALSE(std::isfinite(c.value)) << c.scope << " " << c.value;
    EXPECT_NE(c.detail.find("no power law"), std::string::npos) << c.detail;
  }
  EXPECT_GT(seen, 0);
}
