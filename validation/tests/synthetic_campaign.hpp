#pragma once
// Synthetic campaigns: observables with answers known in advance.
#include <cstdint>
#include <string>
#include <vector>

#include "dembench/validation/criteria.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation::testing {

// A campaign's observables that obey the paper by construction: z(I) two
// power laws (1/3, 1, I_c = 0.5), mu_eff saturating at I = 0.5, phi(0.5) =
// 0.52, vbar_s from Eq. 9 with beta_true, three pressures so that gamma-bar
// and I differ. With by_gbar, vbar_s depends on gamma-bar only, so the
// I-collapse claim must fail.
// The project's criteria file with fewer bootstrap resamples: the tests
// check the logic, and unoptimised (Debug) builds must stay quick.
Criteria fast_criteria();

std::vector<Observables> paper_like_campaign(const std::string& engine, double beta_true,
                                             bool by_gbar, std::uint64_t seed,
                                             double noise = 0.02);

// The same campaign with its law's breakpoint and beta set, at one rigidity:
// z(I) breaks at i_c, mu_eff saturates and phi = 0.52 there. Runs record
// kappa and stiffness_scale (NaN: not recorded), and their case names and
// hashes carry kappa so that sets at several rigidities can share a folder.
struct PaperLaw {
  double i_c = 0.5;
  double beta = 1.0;
  double kappa = kNaN;
  double stiffness_scale = kNaN;
};
std::vector<Observables> paper_like_campaign(const std::string& engine, const PaperLaw& law,
                                             bool by_gbar, std::uint64_t seed,
                                             double noise = 0.02);

}  // namespace dembench::validation::testing
