#pragma once
// How the paper's claims move with particle rigidity κ = (Y*/P)^(2/3) (the
// stiffness campaign, cases/campaigns/stiffness.toml): each engine's runs are
// grouped by the κ recorded in their observables (RunInfo::rigidity_kappa,
// computed once by derive() in common) and every group is analysed by the
// same checks and fits as the engine's whole set (analyse_runs), so a κ
// group's I_c, φ(I_c), μ_eff saturation and β mean exactly what the checks'
// numbers mean.
#include <cstddef>
#include <string>
#include <vector>

#include "dembench/validation/checks.hpp"

namespace dembench::validation {

struct RigidityGroup {
  double kappa = kNaN;                   // mean κ of the group's runs
  std::vector<double> stiffness_scales;  // distinct, ascending
  EngineAnalysis analysis;               // the per-engine checks on this group alone
};

struct RigiditySeries {
  std::string engine;
  std::vector<RigidityGroup> groups;     // ascending κ
};

struct RigidityAnalysis {
  std::size_t distinct_kappa = 0;        // over every engine
  std::size_t runs_without_kappa = 0;    // older observables files, or a non-finite κ
  std::vector<RigiditySeries> engines;   // filled only when present()
  // A series needs at least two rigidities; with one, the report shows none.
  [[nodiscard]] bool present() const { return distinct_kappa >= 2; }
};

// κ rounded to three significant digits: runs of one stiffness scale and
// pressure share κ exactly, and the rounding keeps a value written through
// JSON and read back in the same group.
double kappa_key(double kappa);

// Groups per (engine, κ) and analyses each group when two or more κ occur;
// otherwise only counts them (the per-group fits cost bootstraps).
RigidityAnalysis analyse_rigidity(const std::vector<Observables>& runs, const Criteria& criteria);

}  // namespace dembench::validation
