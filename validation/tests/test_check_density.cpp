// The density claims: Eq. 7 at fixed I (Fig. 3), the traditional exponent
// (Fig. 3 inset), the Eq. 7 collapse (Fig. 5b vs 4), and the I-collapse
// (Fig. 2a vs 2b), which needs groups that mix P, boundary or d.
#include <gtest/gtest.h>

#include "dembench/validation/checks.hpp"
#include "synthetic_campaign.hpp"

namespace dv = dembench::validation;
using dv::CheckStatus;
using dv::testing::find_check;
using dv::testing::PaperLaw;

namespace {

dv::EngineAnalysis analyse(const PaperLaw& law, std::uint64_t seed, bool by_gbar = false) {
  const auto runs = dv::testing::paper_like_campaign("synthetic", law, by_gbar, seed);
  return dv::run_checks(runs, dv::testing::fast_criteria()).engines.at(0);
}

std::vector<const dv::CheckResult*> all_of(const dv::EngineAnalysis& e, const std::string& id) {
  std::vector<const dv::CheckResult*> out;
  for (const auto& c : e.checks)
    if (c.id == id) out.push_back(&c);
  return out;
}

}  // namespace

TEST(CheckDensity, TwoDensitiesAreInconclusive) {
  PaperLaw law;
  law.densities = {2.0, 6.0};
  const auto e = analyse(law, 21);
  for (const char* id : {"density_linear", "traditional_exponent"}) {
    const auto cs = all_of(e, id);
    ASSERT_EQ(cs.size(), 4U) << id;
    for (const auto* c : cs) {
      EXPECT_EQ(c->status, CheckStatus::inconclusive) << id << " " << c->scope;
      EXPECT_NE(c->detail.find("only 2 density ratio(s)"), std::string::npos) << c->detail;
      EXPECT_NE(c->detail.find("3 needed"), std::string::npos) << c->detail;
    }
  }
}

TEST(CheckDensity, ThreeDensitiesOnTheEq7LinePass) {
  const auto e = analyse(PaperLaw{}, 22);
  for (const char* id : {"density_linear", "traditional_exponent"})
    for (const auto* c : all_of(e, id)) EXPECT_EQ(c->status, CheckStatus::pass) << id << " " << c->scope << ": " << c->detail;
  EXPECT_EQ(find_check(e, "density_collapse")->status, CheckStatus::pass);
}

// v̄_s ∝ (ρ̄-1): curved in (ρ̄-1)/sqrt(ρ̄), with n = 1 and the traditional
// scaling collapsing better.
TEST(CheckDensity, TraditionalScalingFailsEq7) {
  PaperLaw law;
  law.density_power = 0.0;
  const auto e = analyse(law, 23);
  for (const auto* c : all_of(e, "density_linear"))
    EXPECT_EQ(c->status, CheckStatus::fail) << c->scope << ": " << c->detail;
  for (const auto* c : all_of(e, "traditional_exponent"))
    EXPECT_EQ(c->status, CheckStatus::fail) << c->scope << ": " << c->detail;
  const auto* col = find_check(e, "density_collapse");
  ASSERT_NE(col, nullptr);
  EXPECT_EQ(col->status, CheckStatus::fail) << col->detail;
}

TEST(CheckCollapse, MixedPressuresPassAndGammaBarScalingFails) {
  EXPECT_EQ(find_check(analyse(PaperLaw{}, 24), "i_collapse")->status, CheckStatus::pass);
  // v̄_s a function of γ̄ alone, below I_c where it still grows with the rate.
  PaperLaw by_gbar;
  by_gbar.i_max = 0.45;
  by_gbar.levels = 8;
  const auto e = analyse(by_gbar, 24, true);
  const auto* c = find_check(e, "i_collapse");
  EXPECT_EQ(c->status, CheckStatus::fail) << c->detail;
  EXPECT_GT(c->ci_lo, 1.0);
}

// One pressure, diameter and boundary: I/γ̄ is one constant, so I and γ̄
// are proportional and neither can collapse better.
TEST(CheckCollapse, OnePressureIsInconclusive) {
  PaperLaw law;
  law.pressures = {117.0};
  const auto e = analyse(law, 25);
  const auto* c = find_check(e, "i_collapse");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->status, CheckStatus::inconclusive);
  EXPECT_NE(c->detail.find("proportional"), std::string::npos) << c->detail;
  EXPECT_NE(c->detail.find("P 117"), std::string::npos) << c->detail;
}

TEST(CheckCollapse, ConstantVolumeRunsMixTheBoundary) {
  PaperLaw law;
  law.pressures = {117.0};
  auto runs = dv::testing::paper_like_campaign("synthetic", law, false, 26);
  // Half the runs at constant volume, reaching a slightly different pressure.
  for (std::size_t k = 0; k < runs.size(); k += 2) runs[k].run.constant_volume = true;
  const auto e = dv::run_checks(runs, dv::testing::fast_criteria()).engines.at(0);
  const auto* c = find_check(e, "i_collapse");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->detail.find("proportional"), std::string::npos) << c->detail;
}
