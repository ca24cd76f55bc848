// The rigidity series: the per-engine checks repeated per κ group.
#include "dembench/validation/rigidity.hpp"

#include <cmath>
#include <map>
#include <set>

namespace dembench::validation {

double kappa_key(double kappa) {
  if (!std::isfinite(kappa) || kappa <= 0.0) return kNaN;
  const double unit = std::pow(10.0, std::floor(std::log10(kappa)) - 2.0);
  return std::round(kappa / unit) * unit;
}

RigidityAnalysis analyse_rigidity(const std::vector<Observables>& runs, const Criteria& criteria) {
  RigidityAnalysis out;
  std::map<std::string, std::map<double, std::vector<std::size_t>>> groups;
  std::set<double> keys;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const double key = kappa_key(runs[i].run.rigidity_kappa);
    if (!std::isfinite(key)) {
      ++out.runs_without_kappa;
      continue;
    }
    keys.insert(key);
    groups[runs[i].run.engine][key].push_back(i);
  }
  out.distinct_kappa = keys.size();
  if (!out.present()) return out;
  for (const auto& [engine, by_kappa] : groups) {
    RigiditySeries series;
    series.engine = engine;
    for (const auto& [key, idx] : by_kappa) {
      RigidityGroup g;
      double sum = 0.0;
      std::set<double> scales;
      for (auto i : idx) {
        sum += runs[i].run.rigidity_kappa;
        if (std::isfinite(runs[i].run.stiffness_scale)) scales.insert(runs[i].run.stiffness_scale);
      }
      g.kappa = sum / static_cast<double>(idx.size());
      g.stiffness_scales.assign(scales.begin(), scales.end());
      g.analysis = analyse_runs(runs, idx, criteria, engine);
      series.groups.push_back(std::move(g));
    }
    out.engines.push_back(std::move(series));
  }
  return out;
}

}  // namespace dembench::validation
