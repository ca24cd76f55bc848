#pragma once
// The paper's claims as checks (SPEC §8), run per engine over a set of runs,
// plus cross-engine agreement. A failed claim is a finding, not an error:
// only bad input throws.
#include <string>
#include <vector>

#include "dembench/validation/criteria.hpp"
#include "dembench/validation/fits.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation {

enum class CheckStatus { pass, fail, skipped };
const char* to_string(CheckStatus s);

struct CheckResult {
  std::string id;          // criterion id
  std::string engine;      // empty for cross-engine checks
  std::string scope;       // e.g. "I = 0.2350" or "shear_rate: liggghts vs yade"
  std::string title;
  std::string reproduces;
  std::string criterion;   // the rule with its numbers
  double value = kNaN;
  double uncertainty = kNaN;
  CheckStatus status = CheckStatus::skipped;
  std::string detail;      // why skipped, or the supporting numbers
};

// Everything fitted for one engine, kept for the figures.
struct FixedInertia {
  double inertia = 0.0;
  std::vector<double> rho, x, y, y_err;  // x = (rho-1)/sqrt(rho), y = vbar_s at this I
  OriginFit line;
  PowerLawFit traditional;
};

struct EngineAnalysis {
  std::string engine;
  std::vector<std::size_t> runs;               // indices into the input
  std::vector<double> densities;               // distinct rho_bar groups
  std::vector<MasterCurve> curve_vs_i, curve_vs_gbar;  // per density group
  std::vector<FixedInertia> fixed;
  PowerLawTransition z_fit;
  TwoSegmentFit mu_fit;                        // in (ln I, mu_eff)
  double phi_at_ic = kNaN, phi_at_ic_err = kNaN;
  BetaFit beta;
  std::vector<CheckResult> checks;
  // The first check with this criterion id (nullptr when none): the
  // un-scoped checks (transition, beta) appear once per analysis.
  [[nodiscard]] const CheckResult* check(const std::string& id) const;
};

struct AgreementEntry {
  std::string observable, case_name, case_sha256, engine_a, engine_b;
  double a = kNaN, ua = kNaN, b = kNaN, ub = kNaN;
  double normalised = kNaN;  // |a-b| / sqrt(ua^2 + ub^2)
  double relative = kNaN;    // |a-b| / mean(|a|,|b|)
  bool agree = false;
};

struct SuiteResult {
  std::vector<EngineAnalysis> engines;
  std::vector<AgreementEntry> agreement;
  std::vector<CheckResult> agreement_checks;
  [[nodiscard]] std::vector<const CheckResult*> all_checks() const;
  [[nodiscard]] bool any_failed() const;
};

// Groups runs by engine, runs every check, then the cross-engine comparison.
SuiteResult run_checks(const std::vector<Observables>& runs, const Criteria& criteria);

// Every per-engine check and fit over the runs idx (indices into runs) alone:
// run_checks calls it with all of an engine's runs, the rigidity series
// (rigidity.hpp) with those at one κ.
EngineAnalysis analyse_runs(const std::vector<Observables>& runs,
                            const std::vector<std::size_t>& idx, const Criteria& criteria,
                            const std::string& engine);

// Cross-engine comparison alone (agreement.cpp).
void compare_engines(const std::vector<Observables>& runs, const Criteria& criteria,
                     SuiteResult& out);

// Runs are grouped by density ratio rounded to two decimals.
double density_key(double rho_bar);

}  // namespace dembench::validation
