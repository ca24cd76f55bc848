// The series handed to validation/plot_report.py: the script only draws, so
// every number it shows (points and fits) comes from here.
#include <cmath>

#include "report_parts.hpp"

namespace dembench::validation::report_detail {
using nlohmann::json;

namespace {

json run_json(const Observables& o) {
  const auto val = [&](const char* n) { return num(o.value(n)); };
  const auto err = [&](const char* n) {
    const auto it = o.values.find(n);
    return it == o.values.end() ? json(nullptr) : num(it->second.uncertainty);
  };
  return {{"case", o.run.case_name},
          {"rho", val(obs::density_ratio)},
          {"I", val(obs::inertia_number)},
          {"I_err", err(obs::inertia_number)},
          {"gbar", val(obs::shear_rate_dimless)},
          {"vs", val(obs::segregation_velocity_dimless)},
          {"vs_err", err(obs::segregation_velocity_dimless)},
          {"z", val(obs::coordination_number)},
          {"z_err", err(obs::coordination_number)},
          {"mu", val(obs::mu_eff)},
          {"mu_err", err(obs::mu_eff)},
          {"phi", val(obs::packing_fraction)},
          {"phi_err", err(obs::packing_fraction)},
          {"kappa", num(o.run.rigidity_kappa)},
          {"stiffness_scale", num(o.run.stiffness_scale)},
          {"constant_volume", o.run.constant_volume},
          {"full_gravity", o.run.full_gravity}};
}

json transition_json(const PowerLawTransition& z) {
  return {{"ok", z.ok},           {"i_c", num(z.i_c)},   {"i_c_se", num(z.i_c_se)},
          {"a_lo", num(z.a_lo)},  {"a_hi", num(z.a_hi)}, {"z_c", num(z.z_c)}};
}

// The saturation point's uncertainty is the check's bootstrap (checks.cpp),
// not a field of the fit, so it is read from the check.
json mu_fit_json(const EngineAnalysis& ea) {
  const auto& m = ea.mu_fit;
  const CheckResult* c = ea.check("mu_saturation");
  const bool measured = c != nullptr && c->status != CheckStatus::skipped;
  return {{"ok", m.ok},
          {"i_sat", num(m.ok ? std::exp(m.u_c) : NAN)},
          {"i_sat_err", num(measured ? c->uncertainty : NAN)},
          {"level", num(m.level)},
          {"slope_lo", num(m.slope_lo)},
          {"slope_hi", num(m.slope_hi)}};
}

json beta_json(const BetaFit& b) {
  return {{"ok", b.ok}, {"beta", num(b.beta)}, {"beta_err", num(b.beta_err)}};
}

json rigidity_json(const std::vector<Observables>& runs, const RigidityAnalysis& rigidity) {
  json engines = json::array();
  for (const auto& series : rigidity.engines) {
    json groups = json::array();
    for (const auto& g : series.groups) {
      const EngineAnalysis& ea = g.analysis;
      json rs = json::array();
      for (auto i : ea.runs) rs.push_back(run_json(runs[i]));
      groups.push_back({{"kappa", num(g.kappa)},
                        {"stiffness_scales", g.stiffness_scales},
                        {"runs", rs},
                        {"transition", transition_json(ea.z_fit)},
                        {"mu_fit", mu_fit_json(ea)},
                        {"phi_at_ic", num(ea.phi_at_ic)},
                        {"phi_at_ic_err", num(ea.phi_at_ic_err)},
                        {"beta", beta_json(ea.beta)}});
    }
    engines.push_back({{"name", series.engine}, {"groups", groups}});
  }
  return engines;
}

}  // namespace

json series_json(const std::vector<Observables>& runs, const SuiteResult& suite,
                 const RigidityAnalysis& rigidity) {
  json engines = json::array();
  for (const auto& ea : suite.engines) {
    json e;
    e["name"] = ea.engine;
    json rs = json::array();
    for (auto i : ea.runs) rs.push_back(run_json(runs[i]));
    e["runs"] = rs;
    e["transition"] = transition_json(ea.z_fit);
    e["mu_fit"] = mu_fit_json(ea);
    e["beta"] = beta_json(ea.beta);
    json fixed = json::array();
    for (const auto& f : ea.fixed) {
      json jf = {{"I", f.inertia}, {"rho", f.rho}, {"x", f.x}, {"y", f.y}, {"y_err", f.y_err},
                 {"ok", f.rho.size() >= 2}, {"slope", num(f.line.slope)},
                 {"trad_ok", f.traditional.ok}, {"trad_n", num(f.traditional.exponent)},
                 {"trad_c", num(f.traditional.prefactor)}};
      fixed.push_back(jf);
    }
    e["fixed"] = fixed;
    engines.push_back(e);
  }
  json figures = report_figures();
  json out = {{"engines", engines}};
  if (rigidity.present()) {
    out["rigidity"] = rigidity_json(runs, rigidity);
    figures.push_back(kRigidityFigure);
  }
  out["figures"] = figures;
  return out;
}

}  // namespace dembench::validation::report_detail
