#pragma once
// The paper's claims as checks (design §8), run per engine over a set of runs,
// plus cross-engine agreement. A failed claim is a finding, not an error:
// only bad input throws.
//
// Every verdict reads a 95 % interval of the measured quantity against the
// criterion's accepted range (verdict.cpp): pass when the whole interval lies
// inside, fail when it lies wholly outside, inconclusive otherwise, with the
// reason (too little data is inconclusive too). Only healthy runs
// (Observables::health) enter a claim; the others are listed as excluded.
#include <initializer_list>
#include <string>
#include <vector>

#include "dembench/validation/criteria.hpp"
#include "dembench/validation/fits.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation {

enum class CheckStatus { pass, fail, inconclusive };
const char* to_string(CheckStatus s);

struct CheckResult {
  std::string id;          // criterion id
  std::string engine;      // empty for cross-engine checks
  std::string scope;       // e.g. "I = 0.2350" or "shear_rate: liggghts vs yade"
  std::string title;
  std::string reproduces;
  std::string criterion;   // the rule with its numbers
  double value = kNaN;
  double uncertainty = kNaN;  // one standard error (bootstrap sd where nonlinear)
  double ci_lo = kNaN, ci_hi = kNaN;          // 95 % interval of value
  double accept_lo = kNaN, accept_hi = kNaN;  // the criterion's accepted range (may be ±inf)
  CheckStatus status = CheckStatus::inconclusive;
  std::string detail;      // why inconclusive or failed first, then the supporting numbers
};

// --- The verdict rule, shared by every check (verdict.cpp) ------------------

inline constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % of a Gaussian

// value ± 1.96 se; a NaN interval when either is not finite.
Interval gaussian_interval(double value, double standard_error);
// pass: ci inside accepted; fail: ci wholly outside; inconclusive otherwise
// (also when ci is not finite). Bounds of accepted may be infinite.
CheckStatus interval_status(const Interval& ci, const Interval& accepted);
// "[0.18, 0.48]", "(-∞, 1]", "[0, ∞)".
std::string format_range(const Interval& r);

// One condition of a claim: a measured interval and the range it must lie in.
struct Condition {
  std::string name;  // empty for a single-condition claim
  Interval ci;
  Interval accepted;
};
// Fail when any condition fails, pass when all pass, inconclusive otherwise.
CheckStatus combine(std::initializer_list<CheckStatus> parts);
// Judges r on its conditions: r takes the first condition's interval and
// range; every condition that does not pass puts its reason (e.g. "95 %
// interval [0.1, 2.3] straddles the accepted range [0.18, 0.48]") in front of
// r.detail.
void judge(CheckResult& r, const std::vector<Condition>& conditions);
// Records an interval and its accepted range without a verdict: for a
// check made inconclusive for another reason, so the report still shows them.
void record_interval(CheckResult& r, const Interval& ci, const Interval& accepted);
// r made inconclusive for a reason other than its interval (too little data).
CheckResult inconclusive(CheckResult r, const std::string& why);

// --- Per-engine analysis ----------------------------------------------------

// Everything fitted for one engine, kept for the figures.
struct FixedInertia {
  double inertia = 0.0;
  std::vector<double> rho, x, y, y_err;  // x = (rho-1)/sqrt(rho), y = vbar_s at this I
  OriginFit line;
  PowerLawFit traditional;
};

// A run left out of every claim, and why (its health, design §7).
struct ExcludedRun {
  std::size_t run = 0;  // index into the input
  std::string engine, case_name, source;
  std::vector<std::string> reasons;
};
// Empty when the run may enter a claim: judged and healthy. A run not judged
// gets the reason "health not judged".
std::vector<std::string> exclusion_reasons(const Observables& o);

struct EngineAnalysis {
  std::string engine;
  std::vector<std::size_t> runs;               // indices into the input: the healthy runs used
  std::vector<ExcludedRun> excluded;           // the engine's runs left out
  std::vector<double> densities;               // distinct rho_bar groups
  std::vector<MasterCurve> curve_vs_i, curve_vs_gbar;  // per density group
  std::vector<FixedInertia> fixed;
  PowerLawTransition z_fit;
  bool z_located = false;                      // >= min distinct I on each side of I_c
  TwoSegmentFit mu_fit;                        // in (ln I, mu_eff), break at the I_c used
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
  [[nodiscard]] std::vector<const ExcludedRun*> excluded() const;  // over every engine
  // A claim failed (inconclusive is not a failure).
  [[nodiscard]] bool any_failed() const;
};

// Groups runs by engine, runs every check, then the cross-engine comparison.
SuiteResult run_checks(const std::vector<Observables>& runs, const Criteria& criteria);

// Every per-engine check and fit over the runs idx (indices into runs) alone,
// of which only the healthy enter: run_checks calls it with all of an
// engine's runs, the rigidity series (rigidity.hpp) with those at one κ.
EngineAnalysis analyse_runs(const std::vector<Observables>& runs,
                            const std::vector<std::size_t>& idx, const Criteria& criteria,
                            const std::string& engine);

// Cross-engine comparison alone (agreement.cpp), over healthy runs.
void compare_engines(const std::vector<Observables>& runs, const Criteria& criteria,
                     SuiteResult& out);

// Runs are grouped by density ratio rounded to two decimals.
double density_key(double rho_bar);

}  // namespace dembench::validation
