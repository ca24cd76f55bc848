// Synthetic campaigns of observables that obey (or break) the paper's laws
// by construction, for the checks' tests.
#include "synthetic_campaign.hpp"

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
}  // namespace

Criteria fast_criteria() {
  auto c = load_criteria(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "validation" / "criteria.toml");
  c.items.at("transition_exponent_low").numbers["bootstrap"] = 200;
  c.items.at("i_collapse").numbers["bootstrap"] = 40;
  c.items.at("mu_saturation").numbers["bootstrap"] = 40;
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
  const double beta_true = law.beta, i_c = law.i_c;
  const std::string tag = std::isfinite(law.kappa) ? "k" + std::to_string(std::lround(law.kappa)) + "-" : "";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double d = 0.009, rho_l = 1300.0, g = 9.81;
  std::vector<Observables> out;
  int id = 0;
  for (double rho : {2.0, 3.0, 6.0})
    for (double p : {78.0, 117.0, 156.0})
      for (int k = 0; k < 8; ++k) {
        const double i = 0.07 * std::pow(1.7 / 0.07, k / 7.0) * (1.0 + 0.04 * (p - 117.0) / 39.0);
        const double gd = i * std::sqrt(p / rho_l) / d;
        const double gbar = gd * std::sqrt(d / g);
        const double z = 2.0 * std::pow(i / i_c, i < i_c ? -1.0 / 3.0 : -1.0);
        const double mu = i < i_c ? 0.35 + 0.08 * std::log(i / i_c) : 0.35;
        const double phi = 0.52 - 0.04 * std::log(i / i_c);
        const double eq9 = z * (rho - 1) * i / (6 * beta_true * std::sqrt(rho));
        // by_gbar: the same law but driven by the I that this shear rate
        // would give at the middle pressure, so vbar_s depends on gamma-bar only.
        const double i_g = gd * d * std::sqrt(rho_l / 117.0);
        const double z_g = 2.0 * std::pow(i_g / i_c, i_g < i_c ? -1.0 / 3.0 : -1.0);
        const double vs = by_gbar ? z_g * (rho - 1) * i_g / (6 * beta_true * std::sqrt(rho)) : eq9;
        Observables o;
        o.run.engine = engine;
        o.run.case_name = tag + "case" + std::to_string(id);
        o.run.case_sha256 = tag + "sha" + std::to_string(id++);
        o.run.rigidity_kappa = law.kappa;
        o.run.stiffness_scale = law.stiffness_scale;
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
        V[obs::segregation_velocity_dimless] = m(noisy(vs), 0.02 * vs);
        V[obs::segregation_velocity] = m(vs * std::sqrt(g * d), 0.02 * vs * std::sqrt(g * d));
        out.push_back(o);
      }
  return out;
}

}  // namespace dembench::validation::testing
