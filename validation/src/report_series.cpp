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
          {"full_gravity", o.run.full_gravity},
          {"gravity_mode", o.run.gravity_mode}};
}

json transition_json(const EngineAnalysis& ea) {
  const PowerLawTransition& z = ea.z_fit;
  return {{"ok", z.ok},           {"i_c", num(z.i_c)},   {"i_c_se", num(z.i_c_se)},
          {"a_lo", num(z.a_lo)},  {"a_hi", num(z.a_hi)}, {"z_c", num(z.z_c)},
          {"located", ea.z_located}};
}

// μ_eff's two-segment line is broken at the I_c the check used (the z fit's,
// or the paper's when z located none); "i_sat" is that break.
json mu_fit_json(const EngineAnalysis& ea) {
  const auto& m = ea.mu_fit;
  return {{"ok", m.ok},
          {"i_sat", num(m.ok ? std::exp(m.u_c) : NAN)},
          {"i_sat_err", num(ea.z_located ? ea.z_fit.i_c_se : NAN)},
          {"level", num(m.level)},
          {"slope_lo", num(m.slope_lo)},
          {"slope_hi", num(m.slope_hi)}};
}

// Each check's verdict and interval by criterion id (first of its id), so
// the figures can say what the fits they draw were judged to show.
json verdicts_json(const EngineAnalysis& ea) {
  json out = json::object();
  for (const auto& c : ea.checks) {
    if (out.contains(c.id)) continue;
    out[c.id] = {{"status", to_string(c.status)}, {"ci_lo", num(c.ci_lo)}, {"ci_hi", num(c.ci_hi)}};
  }
  return out;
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
                        {"transition", transition_json(ea)},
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
    json ex = json::array();
    for (const auto& x : ea.excluded) ex.push_back(run_json(runs.at(x.run)));
    e["excluded"] = ex;  // drawn apart: they entered no claim
    e["verdicts"] = verdicts_json(ea);
    e["transition"] = transition_json(ea);
    e["mu_fit"] = mu_fit_json(ea);
    e["beta"] = beta_json(ea.beta);
    json fixed = json::array();
    for (const auto& f : ea.fixed) {
      json jf = {{"I", f.inertia}, {"rho", f.rho}, {"x", f.x}, {"y", f.y}, {"y_err", f.y_err},
                 {"ok", f.rho.size() >= 3}, {"slope", num(f.line.slope)},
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

void add_run_pictures(json& series, const std::vector<RunPicture>& pictures) {
  json list = json::array();
  for (const auto& p : pictures)
    if (p.missing.empty() && !p.data.is_null()) list.push_back(p.data);
  series["run_pictures"] = std::move(list);
}

}  // namespace dembench::validation::report_detail
