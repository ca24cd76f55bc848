#pragma once
// The per-engine checks' shared pieces, private to validation: one run
// reduced to the numbers the checks use, and one function per family of
// claims (check_collapse.cpp, check_density.cpp, check_transition.cpp,
// check_mu.cpp, check_beta.cpp), each appending its CheckResults to ea.
#include <cmath>
#include <string>
#include <vector>

#include "dembench/validation/checks.hpp"
#include "dembench/validation/stats.hpp"

namespace dembench::validation::check_detail {

// One healthy run reduced to the numbers the checks use (NaN when absent).
struct Row {
  double rho = kNaN, inertia = kNaN, inertia_err = kNaN, gbar = kNaN, vs = kNaN, vs_err = kNaN,
         z = kNaN, z_err = kNaN, mu = kNaN, mu_err = kNaN, phi = kNaN;
  // What makes I/γ̄ = sqrt(d g ρ_l / P) differ between runs: set pressure,
  // boundary and diameter (i_collapse needs groups that mix them).
  std::string variant;
};
Row row_of(const Observables& o);

inline bool finite(double x) { return std::isfinite(x); }

// A result carrying the criterion's identity.
CheckResult base(const Criterion& c, const std::string& engine, const std::string& scope = {});

// The distinct I of a set of runs (transition_breakpoint's tolerance).
std::vector<double> distinct_inertia(const Criteria& cr, const std::vector<double>& i,
                                     const std::vector<double>& i_err);
std::size_t min_distinct_per_side(const Criteria& cr);

void check_collapse(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea);
void check_density(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea);
void check_transition(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea);
void check_mu(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea);
void check_phi(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea);
void check_beta(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea);

}  // namespace dembench::validation::check_detail
