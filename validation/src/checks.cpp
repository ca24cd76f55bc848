// The paper's claims (design §8) evaluated per engine: which runs enter (the
// healthy ones), the order of the checks, and the suite's totals. The checks
// themselves live in check_*.cpp; the verdict rule in verdict.cpp.
#include "dembench/validation/checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "check_parts.hpp"

namespace dembench::validation {
namespace check_detail {
namespace {

double err_of(const Observables& o, const char* name) {
  const auto it = o.values.find(name);
  return it == o.values.end() ? kNaN : it->second.uncertainty;
}

}  // namespace

Row row_of(const Observables& o) {
  Row r;
  r.rho = o.value(obs::density_ratio);
  r.inertia = o.value(obs::inertia_number);
  r.inertia_err = err_of(o, obs::inertia_number);
  r.gbar = o.value(obs::shear_rate_dimless);
  r.vs = o.value(obs::segregation_velocity_dimless);
  r.vs_err = err_of(o, obs::segregation_velocity_dimless);
  r.z = o.value(obs::coordination_number);
  r.z_err = err_of(o, obs::coordination_number);
  r.mu = o.value(obs::mu_eff);
  r.mu_err = err_of(o, obs::mu_eff);
  r.phi = o.value(obs::packing_fraction);
  r.variant = fmt::format("P {:.3g} | {} | d {:.3g}", o.run.pressure_setpoint,
                          o.run.constant_volume ? "constant volume" : "constant pressure",
                          o.run.diameter);
  return r;
}

CheckResult base(const Criterion& c, const std::string& engine, const std::string& scope) {
  CheckResult r;
  r.id = c.id;
  r.engine = engine;
  r.scope = scope;
  r.title = c.title;
  r.reproduces = c.reproduces;
  return r;
}

std::vector<double> distinct_inertia(const Criteria& cr, const std::vector<double>& i,
                                     const std::vector<double>& i_err) {
  const double tol = cr.at("transition_breakpoint").number("distinct_relative_tolerance");
  return distinct_levels(i, i_err, tol);
}

std::size_t min_distinct_per_side(const Criteria& cr) {
  return static_cast<std::size_t>(cr.at("transition_breakpoint").number("min_distinct_per_side"));
}

}  // namespace check_detail

const char* to_string(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::inconclusive: return "inconclusive";
  }
  return "?";
}

double density_key(double rho_bar) { return std::round(rho_bar * 100.0) / 100.0; }

std::vector<std::string> exclusion_reasons(const Observables& o) {
  if (!o.health.judged) {
    std::vector<std::string> why{"health not judged"};
    why.insert(why.end(), o.health.reasons.begin(), o.health.reasons.end());
    return why;
  }
  if (o.health.healthy) return {};
  if (o.health.reasons.empty()) return {"unhealthy (no reason recorded)"};
  return o.health.reasons;
}

std::vector<const CheckResult*> SuiteResult::all_checks() const {
  std::vector<const CheckResult*> out;
  for (const auto& e : engines)
    for (const auto& c : e.checks) out.push_back(&c);
  for (const auto& c : agreement_checks) out.push_back(&c);
  return out;
}

std::vector<const ExcludedRun*> SuiteResult::excluded() const {
  std::vector<const ExcludedRun*> out;
  for (const auto& e : engines)
    for (const auto& x : e.excluded) out.push_back(&x);
  return out;
}

bool SuiteResult::any_failed() const {
  const auto all = all_checks();
  return std::any_of(all.begin(), all.end(),
                     [](const CheckResult* c) { return c->status == CheckStatus::fail; });
}

EngineAnalysis analyse_runs(const std::vector<Observables>& runs,
                            const std::vector<std::size_t>& idx, const Criteria& criteria,
                            const std::string& engine) {
  using namespace check_detail;
  EngineAnalysis ea;
  ea.engine = engine;
  std::vector<Row> rows;
  for (auto i : idx) {
    const Observables& o = runs.at(i);
    auto why = exclusion_reasons(o);
    if (!why.empty()) {
      ea.excluded.push_back({i, o.run.engine, o.run.case_name, o.run.source, std::move(why)});
      continue;
    }
    ea.runs.push_back(i);
    rows.push_back(row_of(o));
  }
  check_collapse(criteria, rows, ea);
  check_density(criteria, rows, ea);
  check_transition(criteria, rows, ea);
  check_mu(criteria, rows, ea);
  check_phi(criteria, rows, ea);
  check_beta(criteria, rows, ea);
  return ea;
}

const CheckResult* EngineAnalysis::check(const std::string& id) const {
  const auto it = std::find_if(checks.begin(), checks.end(),
                               [&](const CheckResult& c) { return c.id == id; });
  return it == checks.end() ? nullptr : &*it;
}

SuiteResult run_checks(const std::vector<Observables>& runs, const Criteria& criteria) {
  SuiteResult out;
  std::map<std::string, std::vector<std::size_t>> by_engine;
  for (std::size_t i = 0; i < runs.size(); ++i) by_engine[runs[i].run.engine].push_back(i);
  for (const auto& [engine, idx] : by_engine)
    out.engines.push_back(analyse_runs(runs, idx, criteria, engine));
  compare_engines(runs, criteria, out);
  return out;
}

}  // namespace dembench::validation
