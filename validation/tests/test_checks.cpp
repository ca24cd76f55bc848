// The checks as a whole: the criteria file, a campaign built to obey the
// paper passes everything, too little data is inconclusive (never a
// failure), unhealthy runs enter no claim, and engines are compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <random>

#include "dembench/error.hpp"
#include "dembench/validation/checks.hpp"
#include "dembench/validation/criteria.hpp"
#include "synthetic.hpp"
#include "synthetic_campaign.hpp"

namespace dv = dembench::validation;
using dv::testing::find_check;

namespace {

dv::Criteria criteria() { return dv::testing::fast_criteria(); }

std::string describe(const dv::CheckResult& c) {
  return c.id + " " + c.scope + " value " + std::to_string(c.value) + " ± " +
         std::to_string(c.uncertainty) + " [" + std::to_string(c.ci_lo) + ", " +
         std::to_string(c.ci_hi) + "] (" + c.criterion + ") " + c.detail;
}

}  // namespace

TEST(Checks, CriteriaFileNamesWhatEachCriterionReproduces) {
  const auto c = criteria();
  for (const char* id : {"i_collapse", "density_linear", "traditional_exponent",
                         "density_collapse", "transition_exponent_low",
                         "transition_exponent_high", "transition_breakpoint", "mu_saturation",
                         "phi_at_breakpoint", "beta", "agreement"}) {
    ASSERT_TRUE(c.items.count(id)) << id;
    EXPECT_FALSE(c.at(id).reproduces.empty()) << id;
    EXPECT_FALSE(c.at(id).measure.empty()) << id;
  }
  EXPECT_EQ(c.at("density_linear").number_lists.at("target_inertia").size(), 4U);
  EXPECT_EQ(c.at("density_linear").number("min_densities"), 3.0);
  EXPECT_EQ(c.at("transition_breakpoint").number("min_distinct_per_side"), 4.0);
  EXPECT_THROW(dv::parse_criteria("[x]\nmax = 1\n", "inline"), dembench::Error);
}

std::string criteria_text() {
  std::ifstream in(dv::default_criteria_path());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string criteria_error(const std::string& text) {
  try {
    dv::parse_criteria(text, "edited.toml");
  } catch (const dembench::CaseError& e) {
    return e.what();
  }
  return "no error";
}

// One typed reader: a misspelt key is rejected with its line and the key it
// was meant to be, and the key it replaced is reported missing, so no check
// runs on a default the file did not state.
TEST(Checks, CriteriaReaderRejectsUnknownAndMissingKeysByLine) {
  const std::string text = criteria_text();
  const auto lines_before = [&](const std::string& key) {
    return 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find(key)), '\n');
  };
  // The key's own line, not the mention of it in `measure`.
  const std::string key_line = "\nmax_slope_above = 0.02";
  const auto typo = criteria_error(replaced(text, key_line, "\nmax_slope_abve = 0.02"));
  EXPECT_NE(typo.find(fmt::format("edited.toml:{}: key 'mu_saturation.max_slope_abve'", lines_before(key_line) + 1)),
            std::string::npos)
      << typo;
  EXPECT_NE(typo.find("did you mean 'max_slope_above'?"), std::string::npos) << typo;
  EXPECT_NE(typo.find("key 'mu_saturation.max_slope_above': is required but missing."), std::string::npos) << typo;

  const auto table = criteria_error(replaced(text, "[phi_at_breakpoint]", "[phi_at_brekpoint]"));
  EXPECT_NE(table.find("key 'phi_at_brekpoint': is not a criterion the checks know; did you mean "
                       "'phi_at_breakpoint'?"),
            std::string::npos)
      << table;

  const auto kind = criteria_error(replaced(text, "target_inertia = [", "target_inertia = [\"low\", "));
  EXPECT_NE(kind.find("key 'density_linear.target_inertia': expected an array of numbers"), std::string::npos)
      << kind;
  EXPECT_EQ(criteria_error(text), "no error");
}

TEST(Checks, PaperLikeCampaignReproducesEveryClaim) {
  const auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, 1);
  const auto r = dv::run_checks(runs, criteria());
  ASSERT_EQ(r.engines.size(), 1U);
  const auto& e = r.engines[0];
  EXPECT_EQ(e.runs.size(), runs.size());
  EXPECT_TRUE(e.excluded.empty());
  for (const auto& c : e.checks) {
    EXPECT_EQ(c.status, dv::CheckStatus::pass) << describe(c);
    // A pass means the whole interval lies inside the accepted range.
    EXPECT_GE(c.ci_lo, c.accept_lo) << describe(c);
    EXPECT_LE(c.ci_hi, c.accept_hi) << describe(c);
  }
  EXPECT_TRUE(e.z_located);
  EXPECT_NEAR(e.z_fit.i_c, 0.5, 0.05);
  EXPECT_NEAR(e.beta.beta, 1.0, 3 * e.beta.beta_err + 0.01);
  EXPECT_EQ(e.fixed.size(), 4U);
  EXPECT_FALSE(r.any_failed());
}

// Not one lucky seed: every claim of a law-abiding campaign passes for
// other noise realisations too (a true value well inside its range).
TEST(Checks, PaperLikeCampaignPassesForOtherSeeds) {
  for (std::uint64_t seed = 100; seed < 108; ++seed) {
    const auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, seed);
    const auto r = dv::run_checks(runs, criteria());
    for (const auto& c : r.engines.at(0).checks)
      EXPECT_EQ(c.status, dv::CheckStatus::pass) << "seed " << seed << ": " << describe(c);
  }
}

TEST(Checks, WrongBetaAndGammaBarScalingAreFindings) {
  // vbar_s a function of gamma-bar alone: I does not collapse better. Below
  // I_c, where vbar_s still grows with the shear rate, the pressures' spread
  // in gamma-bar at one I shows.
  dv::testing::PaperLaw law;
  law.beta = 2.5;
  law.i_max = 0.45;
  law.levels = 8;
  auto runs = dv::testing::paper_like_campaign("synthetic", law, true, 2);
  const auto r = dv::run_checks(runs, criteria());
  const auto& e = r.engines[0];
  const auto* beta = find_check(e, "beta");
  ASSERT_NE(beta, nullptr);
  EXPECT_EQ(beta->status, dv::CheckStatus::fail) << describe(*beta);
  const auto* col = find_check(e, "i_collapse");
  ASSERT_NE(col, nullptr);
  EXPECT_EQ(col->status, dv::CheckStatus::fail) << describe(*col);
  EXPECT_TRUE(r.any_failed());
}

TEST(Checks, TooFewRunsAreInconclusiveNotFailed) {
  auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, 3);
  runs.resize(2);  // below every criterion's minimum (beta needs 3)
  const auto r = dv::run_checks(runs, criteria());
  for (const auto& c : r.engines[0].checks) {
    EXPECT_EQ(c.status, dv::CheckStatus::inconclusive) << describe(c);
    EXPECT_FALSE(c.detail.empty()) << c.id << " must say why";
  }
  EXPECT_FALSE(r.any_failed());
}

// A wild outlier marked unhealthy is left out of every claim: the verdicts
// are those of the campaign without it, and it is listed with its reason.
TEST(Checks, UnhealthyRunIsExcludedFromEveryClaim) {
  auto runs = dv::testing::paper_like_campaign("synthetic", 1.0, false, 6);
  const auto clean = dv::run_checks(runs, criteria());
  auto& bad = runs[40];
  for (const char* k : {dv::obs::segregation_velocity_dimless, dv::obs::mu_eff})
    bad.values[k].value *= 5.0;
  bad.values[dv::obs::packing_fraction].value = 0.2;
  dv::testing::mark_unhealthy(bad, "The top wall pressure 55 Pa is 29 % below the set 78 Pa.");
  runs[41].health.judged = false;  // not judged: excluded too
  const auto r = dv::run_checks(runs, criteria());
  const auto& e = r.engines[0];
  ASSERT_EQ(e.excluded.size(), 2U);
  EXPECT_EQ(e.runs.size(), runs.size() - 2);
  EXPECT_EQ(e.excluded[0].case_name, bad.run.case_name);
  EXPECT_EQ(e.excluded[0].run, 40U);
  EXPECT_NE(e.excluded[0].reasons.at(0).find("top wall pressure"), std::string::npos);
  EXPECT_EQ(e.excluded[1].reasons.at(0), "health not judged");
  ASSERT_EQ(r.excluded().size(), 2U);
  const auto& c0 = clean.engines[0].checks;
  ASSERT_EQ(e.checks.size(), c0.size());
  for (std::size_t k = 0; k < c0.size(); ++k)
    EXPECT_EQ(e.checks[k].status, c0[k].status) << describe(e.checks[k]);
  // The same outlier left in moves beta far more than dropping two runs does.
  runs[40].health.healthy = true;
  runs[41].health.judged = true;
  const auto with = dv::run_checks(runs, criteria());
  EXPECT_GT(std::abs(with.engines[0].beta.beta - clean.engines[0].beta.beta),
            10.0 * std::abs(e.beta.beta - clean.engines[0].beta.beta));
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

TEST(Checks, AgreementWithoutSharedHealthyCasesIsInconclusive) {
  auto a = dv::testing::paper_like_campaign("alpha", 1.0, false, 7);
  a.resize(3);
  auto b = a;
  for (auto& o : b) {
    o.run.engine = "beta";
    dv::testing::mark_unhealthy(o, "The gap still drifts.");
  }
  a.insert(a.end(), b.begin(), b.end());
  const auto r = dv::run_checks(a, criteria());
  ASSERT_FALSE(r.agreement_checks.empty());
  for (const auto& c : r.agreement_checks) EXPECT_EQ(c.status, dv::CheckStatus::inconclusive);
  EXPECT_TRUE(r.agreement.empty());
}

// Intruders that rise (v̄_s < 0, as the steel cases of the quick campaign
// gave): the traditional power law is refuted (no made-up exponent), and
// the uncertainties stay non-negative.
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
    if (c.id != "traditional_exponent") continue;
    ++seen;
    EXPECT_EQ(c.status, dv::CheckStatus::fail) << describe(c);
    EXPECT_FALSE(std::isfinite(c.value)) << c.scope << " " << c.value;
    EXPECT_NE(c.detail.find("no power law"), std::string::npos) << c.detail;
  }
  EXPECT_GT(seen, 0);
  // No intruder sinks: beta has nothing to fit.
  const auto* beta = find_check(e, "beta");
  ASSERT_NE(beta, nullptr);
  EXPECT_EQ(beta->status, dv::CheckStatus::inconclusive);
  EXPECT_NE(beta->detail.find("0 of"), std::string::npos) << beta->detail;
}
