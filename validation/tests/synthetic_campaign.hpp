#pragma once
// Synthetic campaigns: observables with answers known in advance.
#include <cstdint>
#include <string>
#include <vector>

#include "dembench/validation/checks.hpp"
#include "dembench/validation/criteria.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation::testing {

// The project's criteria file with fewer bootstrap resamples: the tests
// check the logic, and unoptimised (Debug) builds must stay quick.
Criteria fast_criteria();

// The law a campaign obeys: z(I) two power laws (1/3 below, 1 above i_c),
// mu_eff rising as 0.08 ln(I/i_c) below i_c and with slope mu_slope_above
// above it, phi = 0.52 at i_c, vbar_s from Eq. 9 with beta (density_power
// -0.5; 0 gives the traditional (rho-1) scaling instead). Runs record kappa
// and stiffness_scale (NaN: not recorded); their case names and hashes carry
// kappa so that sets at several rigidities can share a folder.
struct PaperLaw {
  double i_c = 0.5;
  double beta = 1.0;
  double kappa = kNaN;
  double stiffness_scale = kNaN;
  int levels = 12;                 // distinct I values, geometric over [i_min, i_max]
  double i_min = 0.04;
  double i_max = 3.0;
  std::vector<double> densities{2.0, 3.0, 6.0};
  // Several pressures shift I by ±4 % (one distinct level still) and
  // separate gamma-bar from I; one pressure makes them proportional.
  std::vector<double> pressures{78.0, 117.0, 156.0};
  double mu_slope_above = 0.0;     // dmu_eff/d ln I above i_c: 0 saturates
  double phi_at_ic = 0.52;
  double density_power = -0.5;     // vbar_s ∝ (rho - 1) rho^p
};

// Every run healthy (health judged and healthy), per density, pressure and
// level. With by_gbar, vbar_s depends on gamma-bar only (through the I this
// shear rate would give at the middle pressure), so the I-collapse claim
// must fail.
std::vector<Observables> paper_like_campaign(const std::string& engine, const PaperLaw& law,
                                             bool by_gbar, std::uint64_t seed,
                                             double noise = 0.02);
std::vector<Observables> paper_like_campaign(const std::string& engine, double beta_true,
                                             bool by_gbar, std::uint64_t seed,
                                             double noise = 0.02);

// The first check with this id (and scope, when given); nullptr when none.
const CheckResult* find_check(const EngineAnalysis& e, const std::string& id,
                              const std::string& scope = {});

// Marks a run unhealthy as the extractor would, with one reason.
void mark_unhealthy(Observables& o, const std::string& reason);

}  // namespace dembench::validation::testing
