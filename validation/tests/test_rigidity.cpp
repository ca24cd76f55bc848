// The rigidity series (rigidity.hpp): runs grouped per (engine, κ), each
// group analysed by the per-engine checks alone, must recover each κ's own
// law, and must not exist when the runs hold only one κ.
#include <gtest/gtest.h>

#include <cmath>

#include "dembench/validation/criteria.hpp"
#include "dembench/validation/rigidity.hpp"
#include "synthetic.hpp"
#include "synthetic_campaign.hpp"

namespace dv = dembench::validation;

namespace {

dv::Criteria criteria() { return dv::testing::fast_criteria(); }

// Stiffness scales 290 and 29 of cellulose acetate at 78 Pa give κ near
// these; the breakpoints and β are set far enough apart to tell apart.
const dv::testing::PaperLaw kSoft{0.3, 1.0, 1840.0, 290.0};
const dv::testing::PaperLaw kStiff{0.6, 1.4, 8540.0, 29.0};

std::vector<dv::Observables> two_kappa_set(const std::string& engine, std::uint64_t seed) {
  auto runs = dv::testing::paper_like_campaign(engine, kStiff, false, seed);
  const auto soft = dv::testing::paper_like_campaign(engine, kSoft, false, seed + 1);
  runs.insert(runs.end(), soft.begin(), soft.end());
  return runs;
}

void expect_recovers(const dv::RigidityGroup& g, const dv::testing::PaperLaw& law) {
  SCOPED_TRACE(::testing::Message() << "kappa " << law.kappa);
  EXPECT_NEAR(g.kappa, law.kappa, 1e-9 * law.kappa);
  ASSERT_EQ(g.stiffness_scales.size(), 1U);
  EXPECT_EQ(g.stiffness_scales.front(), law.stiffness_scale);
  EXPECT_EQ(g.analysis.runs.size(), 108U);
  const auto& z = g.analysis.z_fit;
  ASSERT_TRUE(z.ok);
  ASSERT_TRUE(std::isfinite(z.i_c_se));
  ASSERT_GT(z.i_c_se, 0.0);
  EXPECT_LE(std::abs(z.i_c - law.i_c), 3.0 * z.i_c_se) << "I_c " << z.i_c << " ± " << z.i_c_se;
  EXPECT_TRUE(z.i_c_ci.contains(law.i_c)) << "[" << z.i_c_ci.lo << ", " << z.i_c_ci.hi << "]";
  const auto& b = g.analysis.beta;
  ASSERT_TRUE(b.ok);
  ASSERT_GT(b.beta_err, 0.0);
  EXPECT_LE(std::abs(b.beta - law.beta), 3.0 * b.beta_err) << "beta " << b.beta << " ± " << b.beta_err;
  ASSERT_TRUE(std::isfinite(g.analysis.phi_at_ic));
  EXPECT_LE(std::abs(g.analysis.phi_at_ic - 0.52), 3.0 * g.analysis.phi_at_ic_err + 1e-3);
  // The report's cells read the group's checks: they must carry the same numbers.
  const auto* bp = g.analysis.check("transition_breakpoint");
  ASSERT_NE(bp, nullptr);
  EXPECT_EQ(bp->value, z.i_c);
  EXPECT_EQ(bp->uncertainty, z.i_c_se);
  // μ_eff is judged above and below the group's own I_c, where it saturates.
  const auto* mu = g.analysis.check("mu_saturation");
  ASSERT_NE(mu, nullptr);
  EXPECT_EQ(mu->status, dv::CheckStatus::pass) << mu->detail;
  EXPECT_NEAR(std::exp(g.analysis.mu_fit.u_c), z.i_c, 1e-9 * z.i_c);
  EXPECT_NEAR(mu->value, 0.0, 0.01);
}

}  // namespace

TEST(Rigidity, KappaKeyKeepsThreeSignificantDigits) {
  EXPECT_DOUBLE_EQ(dv::kappa_key(1843.7), 1840.0);
  EXPECT_DOUBLE_EQ(dv::kappa_key(8.546), 8.55);
  EXPECT_EQ(dv::kappa_key(1843.7), dv::kappa_key(1841.2));
  EXPECT_NE(dv::kappa_key(1840.0), dv::kappa_key(1860.0));
  EXPECT_TRUE(std::isnan(dv::kappa_key(dv::kNaN)));
  EXPECT_TRUE(std::isnan(dv::kappa_key(0.0)));
}

TEST(Rigidity, RecoversEachKappasBreakpointAndBeta) {
  const auto runs = two_kappa_set("alpha", 31);
  const auto r = dv::analyse_rigidity(runs, criteria());
  ASSERT_TRUE(r.present());
  EXPECT_EQ(r.distinct_kappa, 2U);
  EXPECT_EQ(r.runs_without_kappa, 0U);
  ASSERT_EQ(r.engines.size(), 1U);
  EXPECT_EQ(r.engines[0].engine, "alpha");
  ASSERT_EQ(r.engines[0].groups.size(), 2U);
  const auto& soft = r.engines[0].groups[0];  // ascending κ
  const auto& stiff = r.engines[0].groups[1];
  expect_recovers(soft, kSoft);
  expect_recovers(stiff, kStiff);
  // The two rigidities are told apart, not merely both near some average.
  const auto& a = soft.analysis.z_fit;
  const auto& b = stiff.analysis.z_fit;
  EXPECT_GT(std::abs(a.i_c - b.i_c), 3.0 * std::hypot(a.i_c_se, b.i_c_se));
  const auto& ba = soft.analysis.beta;
  const auto& bb = stiff.analysis.beta;
  EXPECT_GT(std::abs(ba.beta - bb.beta), 3.0 * std::hypot(ba.beta_err, bb.beta_err));
}

TEST(Rigidity, GroupsPerEngine) {
  auto runs = two_kappa_set("alpha", 41);
  const auto other = dv::testing::paper_like_campaign("beta", kSoft, false, 43);
  runs.insert(runs.end(), other.begin(), other.end());
  const auto r = dv::analyse_rigidity(runs, criteria());
  ASSERT_TRUE(r.present());
  ASSERT_EQ(r.engines.size(), 2U);
  EXPECT_EQ(r.engines[0].groups.size(), 2U);
  ASSERT_EQ(r.engines[1].groups.size(), 1U);  // beta ran at one κ: one row, still shown
  EXPECT_EQ(r.engines[1].engine, "beta");
  expect_recovers(r.engines[1].groups[0], kSoft);
}

TEST(Rigidity, OneKappaIsNoSeries) {
  const auto runs = dv::testing::paper_like_campaign("alpha", kSoft, false, 51);
  const auto r = dv::analyse_rigidity(runs, criteria());
  EXPECT_FALSE(r.present());
  EXPECT_EQ(r.distinct_kappa, 1U);
  EXPECT_TRUE(r.engines.empty());
}

TEST(Rigidity, RunsWithoutKappaAreCountedAndLeftOut) {
  auto runs = dv::testing::paper_like_campaign("alpha", 1.0, false, 61);  // κ not recorded
  EXPECT_FALSE(dv::analyse_rigidity(runs, criteria()).present());
  const auto more = two_kappa_set("alpha", 62);
  runs.insert(runs.end(), more.begin(), more.end());
  const auto r = dv::analyse_rigidity(runs, criteria());
  ASSERT_TRUE(r.present());
  EXPECT_EQ(r.runs_without_kappa, 108U);
  ASSERT_EQ(r.engines.size(), 1U);
  EXPECT_EQ(r.engines[0].groups.size(), 2U);
}
