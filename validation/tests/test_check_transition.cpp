// The transition claims (Fig. 5a): z(I)'s breakpoint and exponents, μ_eff's
// saturation and φ(I_c). A breakpoint the data cannot locate must be
// inconclusive, never a pass or a fail.
#include <gtest/gtest.h>

#include <cmath>

#include "dembench/validation/checks.hpp"
#include "synthetic_campaign.hpp"

namespace dv = dembench::validation;
using dv::CheckStatus;
using dv::testing::find_check;
using dv::testing::PaperLaw;

namespace {

dv::EngineAnalysis analyse(const PaperLaw& law, std::uint64_t seed, double noise = 0.02) {
  const auto runs = dv::testing::paper_like_campaign("synthetic", law, false, seed, noise);
  return dv::run_checks(runs, dv::testing::fast_criteria()).engines.at(0);
}

CheckStatus status(const dv::EngineAnalysis& e, const std::string& id) {
  const auto* c = find_check(e, id);
  EXPECT_NE(c, nullptr) << id;
  return c == nullptr ? CheckStatus::inconclusive : c->status;
}

const char* kTransition[] = {"transition_exponent_low", "transition_exponent_high",
                             "transition_breakpoint"};

}  // namespace

// The quick campaign's situation: three shear rates. A continuous
// two-segment fit through three clusters is exactly determined for any
// breakpoint between them.
TEST(CheckTransition, ThreeClustersOfIAreInconclusive) {
  PaperLaw law;
  law.levels = 3;
  law.i_min = 0.1;
  law.i_max = 1.5;
  const auto e = analyse(law, 11);
  EXPECT_FALSE(e.z_located);
  for (const char* id : kTransition) {
    const auto* c = find_check(e, id);
    ASSERT_NE(c, nullptr) << id;
    EXPECT_EQ(c->status, CheckStatus::inconclusive) << id << ": " << c->detail;
    EXPECT_NE(c->detail.find("distinct I"), std::string::npos) << c->detail;
    EXPECT_NE(c->detail.find("4 needed on each side"), std::string::npos) << c->detail;
    // The fit's interval is still shown, with the range it would be judged by.
    EXPECT_TRUE(std::isfinite(c->ci_lo) && std::isfinite(c->accept_lo)) << id;
  }
  const auto* mu = find_check(e, "mu_saturation");
  ASSERT_NE(mu, nullptr);
  EXPECT_EQ(mu->status, CheckStatus::inconclusive) << mu->detail;
  EXPECT_NE(mu->detail.find("needed on each side"), std::string::npos) << mu->detail;
  const auto* phi = find_check(e, "phi_at_breakpoint");
  ASSERT_NE(phi, nullptr);
  EXPECT_EQ(phi->status, CheckStatus::inconclusive);
  EXPECT_NE(phi->detail.find("not located"), std::string::npos) << phi->detail;
}

TEST(CheckTransition, ManyDistinctILocateThePapersBreakpoint) {
  const auto e = analyse(PaperLaw{}, 12);
  EXPECT_TRUE(e.z_located);
  for (const char* id : kTransition) EXPECT_EQ(status(e, id), CheckStatus::pass) << id;
  const auto* bp = find_check(e, "transition_breakpoint");
  EXPECT_LE(bp->ci_lo, 0.5);
  EXPECT_GE(bp->ci_hi, 0.5);
}

TEST(CheckTransition, BreakpointFarFromThePapersFails) {
  PaperLaw law;
  law.i_c = 0.12;
  law.i_min = 0.01;
  const auto e = analyse(law, 13);
  ASSERT_TRUE(e.z_located);
  EXPECT_EQ(status(e, "transition_breakpoint"), CheckStatus::fail);
  EXPECT_EQ(status(e, "transition_exponent_low"), CheckStatus::pass);
  EXPECT_EQ(status(e, "transition_exponent_high"), CheckStatus::pass);
}

TEST(CheckTransition, BreakpointAtTheEdgeOfTheSweepIsInconclusive) {
  PaperLaw law;
  law.i_c = 2.0;  // one level of 12 above it
  const auto e = analyse(law, 14);
  EXPECT_FALSE(e.z_located);
  const auto* bp = find_check(e, "transition_breakpoint");
  ASSERT_NE(bp, nullptr);
  EXPECT_EQ(bp->status, CheckStatus::inconclusive);
  EXPECT_NE(bp->detail.find("above; 4 needed"), std::string::npos) << bp->detail;
}

TEST(CheckTransition, MuSaturatingPassesAndStillRisingFails) {
  const auto sat = analyse(PaperLaw{}, 15);
  const auto* c = find_check(sat, "mu_saturation");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->status, CheckStatus::pass) << c->detail;
  EXPECT_NEAR(c->value, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(c->accept_hi, 0.02);

  PaperLaw rising;
  rising.mu_slope_above = 0.08;  // no saturation: the same rise on both sides
  const auto r = analyse(rising, 15);
  const auto* d = find_check(r, "mu_saturation");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->status, CheckStatus::fail) << d->detail;
  EXPECT_GT(d->ci_lo, 0.02);
}

TEST(CheckTransition, MuSlopeWithinNoiseIsInconclusive) {
  PaperLaw law;
  law.mu_slope_above = 0.02;  // at the bound: the interval straddles it
  const auto e = analyse(law, 16);
  const auto* c = find_check(e, "mu_saturation");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->status, CheckStatus::inconclusive) << c->detail;
  EXPECT_NE(c->detail.find("straddles"), std::string::npos) << c->detail;
}

TEST(CheckTransition, PhiAtTheBreakpointCarriesTheIcInterval) {
  const auto e = analyse(PaperLaw{}, 17);
  const auto* c = find_check(e, "phi_at_breakpoint");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->status, CheckStatus::pass) << c->detail;
  // φ falls 0.04 per e-fold of I: the I_c interval widens φ's beyond the
  // curve's own error.
  const double ic_width = std::log(e.z_fit.i_c_ci.hi / e.z_fit.i_c_ci.lo);
  EXPECT_GT(c->ci_hi - c->ci_lo, 0.04 * ic_width * 0.9);

  PaperLaw loose;
  loose.phi_at_ic = 0.60;
  const auto f = analyse(loose, 17);
  EXPECT_EQ(status(f, "phi_at_breakpoint"), CheckStatus::fail);
}
