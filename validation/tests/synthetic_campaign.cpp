// Synthetic campaigns of observables that obey (or break) the paper's laws
// by construction, for the checks' tests.
#include "synthetic_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace dembench::validation::testing {
namespace {

Measurement m(double v, double u) {
  Measurement x;
  x.value = v;
  x.uncertainty = u;
  return x;
}

double z_law(double i, double i_c) { return 2.0 * std::pow(i / i_c, i < i_c ? -1.0 / 3.0 : -1.0); }

// The run's identity and health, as run_info and the extractor fill them.
Observables make_run(const std::string& engine, const PaperLaw& law, const std::string& tag,
                     int id, double rho, double p) {
  Observables o;
  o.run.engine = engine;
  o.run.case_name = tag + "case" + std::to_string(id);
  o.run.case_sha256 = tag + "sha" + std::to_string(id);
  o.run.rigidity_kappa = law.kappa;
  o.run.stiffness_scale = law.stiffness_scale;
  o.run.diameter = 0.009;
  o.run.rho_light = 1300.0;
  o.run.rho_heavy = rho * 1300.0;
  o.run.pressure_setpoint = p;
  o.health.judged = true;
  o.health.healthy = true;
  return o;
}

}  // namespace

Criteria fast_criteria() {
  auto c = load_criteria(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "validation" / "criteria.toml");
  c.items.at("transition_exponent_low").numbers["bootstrap"] = 200;
  c.items.at("i_collapse").numbers["bootstrap"] = 40;
  c.items.at("mu_saturation").numbers["bootstrap"] = 100;
  c.items.at("density_collapse").numbers["bootstrap"] = 60;
  return c;
}

std::vector<Observables> paper_like_campaign(const std::string& engine, double beta_true, bool by_gbar,
                                             std::uint64_t seed, double noise) {
  PaperLaw law;
  law.beta = beta_true;
  return paper_like_campaign(engine, law, by_gbar, seed, noise);
}

std::vector<Observables> paper_like_campaign(const std::string& engine, const PaperLaw& law,
                                             bool by_gbar, std::uint64_t seed, double noise) {
  const double i_c = law.i_c;
  const std::string tag = std::isfinite(law.kappa) ? "k" + std::to_string(std::lround(law.kappa)) + "-" : "";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double d = 0.009, rho_l = 1300.0, g = 9.81;
  const auto [pmin, pmax] = std::minmax_element(law.pressures.begin(), law.pressures.end());
  const double p_mid = 0.5 * (*pmin + *pmax);
  std::vector<Observables> out;
  int id = 0;
  for (double rho : law.densities)
    for (double p : law.pressures)
      for (int k = 0; k < law.levels; ++k) {
        const double frac = law.levels > 1 ? static_cast<double>(k) / (law.levels - 1) : 0.0;
        const double shift = *pmax > *pmin ? 0.08 * (p - p_mid) / (*pmax - *pmin) : 0.0;
        const double i = law.i_min * std::pow(law.i_max / law.i_min, frac) * (1.0 + shift);
        const double gd = i * std::sqrt(p / rho_l) / d;
        const double gbar = gd * std::sqrt(d / g);
        const double z = z_law(i, i_c);
        const double l = std::log(i / i_c);
        const double mu = 0.35 + (i < i_c ? 0.08 : law.mu_slope_above) * l;
        const double phi = law.phi_at_ic - 0.04 * l;
        const double dens = (rho - 1.0) * std::pow(rho, law.density_power);
        const double i_g = gd * d * std::sqrt(rho_l / p_mid);
        const double vs = by_gbar ? z_law(i_g, i_c) * dens * i_g / (6 * law.beta)
                                  : z * dens * i / (6 * law.beta);
        Observables o = make_run(engine, law, tag, id++, rho, p);
        auto& V = o.values;
        const auto noisy = [&](double v) { return v * (1.0 + noise * n01(rng)); };
        V[obs::density_ratio] = m(rho, 0.0);
        V[obs::inertia_number] = m(i, 0.01 * i);
        V[obs::shear_rate] = m(gd, 0.01 * gd);
        V[obs::shear_rate_dimless] = m(gbar, 0.01 * gbar);
        V[obs::pressure] = m(p, 0.01 * p);
        V[obs::coordination_number] = m(noisy(z), 0.02 * z);
        V[obs::mu_eff] = m(noisy(mu), 0.02 * mu);
        V[obs::packing_fraction] = m(phi * (1 + 0.2 * noise * n01(rng)), 0.002);
        V[obs::segregation_velocity_dimless] = m(noisy(vs), 0.02 * std::abs(vs));
        V[obs::segregation_velocity] = m(vs * std::sqrt(g * d), 0.02 * std::abs(vs) * std::sqrt(g * d));
        out.push_back(o);
      }
  return out;
}

const CheckResult* find_check(const EngineAnalysis& e, const std::string& id,
                              const std::string& scope) {
  for (const auto& c : e.checks)
    if (c.id == id && (scope.empty() || c.scope == scope)) return &c;
  return nullptr;
}

void mark_unhealthy(Observables& o, const std::string& reason) {
  o.health.judged = true;
  o.health.healthy = false;
  o.health.reasons = {reason};
}

}  // namespace dembench::validation::testing
