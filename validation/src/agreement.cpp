// Cross-engine agreement (design §8.5): every pair of engines, every case they
// both ran healthily, every listed observable. Inconclusive when no case is
// shared; otherwise the fraction of agreeing cases decides.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "dembench/validation/checks.hpp"

namespace dembench::validation {

namespace {

struct AgreementRule {
  double sigma = 0.0;
  double min_fraction = 1.0;
  double outlier_sigma = 0.0;
  std::vector<std::string> observables;
};

AgreementRule agreement_rule(const Criterion& c) {
  AgreementRule rule;
  rule.sigma = c.number("sigma");
  // At sigma = 2 about 1 case in 20 disagrees by chance alone, so a campaign
  // of many cases is judged by the fraction agreeing, and by no case being
  // far out (beyond outlier_sigma and the tolerance).
  rule.min_fraction = c.number("min_fraction");
  rule.outlier_sigma = c.number("outlier_sigma");
  rule.observables = c.string_list("observables");
  return rule;
}

struct RunsByCase {
  std::map<std::string, std::map<std::string, const Observables*>> by_case;
  std::map<std::string, std::string> case_names;
  std::set<std::string> engines;
};

RunsByCase runs_by_case(const std::vector<Observables>& runs) {
  // Case identity is the case file's hash; the first run of an engine on a
  // case represents it (repeats would need their own statistics).
  RunsByCase g;
  for (const auto& o : runs) {
    // Every engine is paired, so a pair without healthy shared cases shows
    // as inconclusive rather than vanishing.
    g.engines.insert(o.run.engine);
    if (!exclusion_reasons(o).empty()) continue;  // unhealthy runs enter no claim
    const std::string key = o.run.case_sha256.empty() ? o.run.case_name : o.run.case_sha256;
    g.by_case[key].emplace(o.run.engine, &o);
    g.case_names[key] = o.run.case_name;
  }
  return g;
}

// a and b of one case compared; `far_out` when beyond outlier_sigma and the tolerance.
AgreementEntry compare_measurements(const Measurement& ma, const Measurement& mb,
                                    const AgreementRule& rule, double rel_tol, bool& far_out) {
  AgreementEntry e;
  e.a = ma.value;
  e.ua = std::isfinite(ma.uncertainty) ? ma.uncertainty : 0.0;
  e.b = mb.value;
  e.ub = std::isfinite(mb.uncertainty) ? mb.uncertainty : 0.0;
  const double diff = std::abs(e.a - e.b);
  const double comb = std::hypot(e.ua, e.ub);
  const double mean = 0.5 * (std::abs(e.a) + std::abs(e.b));
  e.normalised = comb > 0.0 ? diff / comb : (diff > 0.0 ? INFINITY : 0.0);
  e.relative = mean > 0.0 ? diff / mean : 0.0;
  e.agree = diff <= rule.sigma * comb || diff <= rel_tol * mean;
  far_out = diff > rule.outlier_sigma * comb && diff > rel_tol * mean;
  return e;
}

struct PairTally {
  std::size_t shared = 0, agreed = 0;
  double worst = -1.0;
  bool outlier = false;
  std::string worst_case;
};

CheckResult pair_check(const Criterion& c, const AgreementRule& rule, const std::string& name,
                       const std::string& engine_a, const std::string& engine_b, double rel_tol) {
  CheckResult r;
  r.id = c.id;
  r.scope = fmt::format("{}: {} vs {}", name, engine_a, engine_b);
  r.title = c.title;
  r.reproduces = c.reproduces;
  r.criterion = fmt::format(
      "|a-b| <= {} σ_combined or <= {:.3g} × mean in >= {:.0f}% of shared cases, none "
      "beyond {} σ and the tolerance",
      rule.sigma, rel_tol, 100.0 * rule.min_fraction, rule.outlier_sigma);
  return r;
}

void set_pair_verdict(CheckResult& r, const PairTally& t, double min_fraction) {
  if (t.shared == 0) {
    r.status = CheckStatus::inconclusive;
    r.detail = "no case measured by both engines (healthy runs only)";
  } else {
    r.value = static_cast<double>(t.agreed) / static_cast<double>(t.shared);
    r.uncertainty = kNaN;
    r.status = r.value >= min_fraction && !t.outlier ? CheckStatus::pass : CheckStatus::fail;
    r.detail = fmt::format("{}/{} cases agree; largest |a-b|/σ = {:.3g} ({})", t.agreed,
                           t.shared, t.worst, t.worst_case);
  }
}

// One observable for one pair of engines over every case both ran healthily;
// each compared case is appended to `entries`.
CheckResult compare_observable(const Criterion& c, const AgreementRule& rule,
                               const RunsByCase& cases, const std::string& name,
                               const std::string& engine_a, const std::string& engine_b,
                               std::vector<AgreementEntry>& entries) {
  const double rel_tol = c.number("relative_tolerance." + name);
  CheckResult r = pair_check(c, rule, name, engine_a, engine_b, rel_tol);
  PairTally t;
  for (const auto& [key, per_engine] : cases.by_case) {
    const auto ia = per_engine.find(engine_a);
    const auto ib = per_engine.find(engine_b);
    if (ia == per_engine.end() || ib == per_engine.end()) continue;
    const auto ma = ia->second->values.find(name);
    const auto mb = ib->second->values.find(name);
    if (ma == ia->second->values.end() || mb == ib->second->values.end()) continue;
    if (!ma->second.valid() || !mb->second.valid()) continue;
    bool far_out = false;
    AgreementEntry e = compare_measurements(ma->second, mb->second, rule, rel_tol, far_out);
    e.observable = name;
    e.case_sha256 = key;
    e.case_name = cases.case_names.at(key);
    e.engine_a = engine_a;
    e.engine_b = engine_b;
    ++t.shared;
    if (e.agree) ++t.agreed;
    if (far_out) t.outlier = true;
    if (e.normalised > t.worst) {
      t.worst = e.normalised;
      t.worst_case = e.case_name;
    }
    entries.push_back(e);
  }
  set_pair_verdict(r, t, rule.min_fraction);
  return r;
}

}  // namespace

void compare_engines(const std::vector<Observables>& runs, const Criteria& criteria,
                     SuiteResult& out) {
  const Criterion& c = criteria.at("agreement");
  const AgreementRule rule = agreement_rule(c);
  const RunsByCase cases = runs_by_case(runs);
  const std::vector<std::string> eng(cases.engines.begin(), cases.engines.end());
  for (std::size_t a = 0; a < eng.size(); ++a)
    for (std::size_t b = a + 1; b < eng.size(); ++b)
      for (const auto& name : rule.observables)
        out.agreement_checks.push_back(
            compare_observable(c, rule, cases, name, eng[a], eng[b], out.agreement));
}

}  // namespace dembench::validation
