// i_collapse (Fig. 2a vs 2b): does I collapse v̄_s better than γ̄ does? Per
// density ratio, the scatter of v̄_s about a master curve against each
// variable; the pooled ratio is judged on its bootstrap interval.
#include <map>
#include <random>
#include <set>

#include <fmt/format.h>

#include "check_parts.hpp"

namespace dembench::validation::check_detail {
namespace {

// The same y against two candidate variables (a: I, b: γ̄).
struct Pt {
  double xa, xb, y;
};

// Pooled scatter ratio sqrt(sum n s_a^2 / sum n s_b^2) over the groups.
double pooled_ratio(const std::vector<std::vector<Pt>>& groups) {
  double na = 0.0, nb = 0.0;
  for (const auto& g : groups) {
    std::vector<double> xa, xb, y;
    for (const auto& p : g) {
      xa.push_back(p.xa);
      xb.push_back(p.xb);
      y.push_back(p.y);
    }
    const MasterCurve ca = fit_master_curve(xa, y);
    const MasterCurve cb = fit_master_curve(xb, y);
    if (!finite(ca.rel_scatter) || !finite(cb.rel_scatter)) continue;
    const auto n = static_cast<double>(g.size());
    na += n * ca.rel_scatter * ca.rel_scatter;
    nb += n * cb.rel_scatter * cb.rel_scatter;
  }
  return nb > 0.0 ? std::sqrt(na / nb) : kNaN;
}

// Resamples within each density group, so every resample keeps its groups.
std::vector<double> bootstrap_ratios(const std::vector<std::vector<Pt>>& groups, int b,
                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> ratios;
  for (int k = 0; k < b; ++k) {
    std::vector<std::vector<Pt>> res(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::uniform_int_distribution<std::size_t> pick(0, groups[g].size() - 1);
      for (std::size_t i = 0; i < groups[g].size(); ++i) res[g].push_back(groups[g][pick(rng)]);
    }
    const double r = pooled_ratio(res);
    if (finite(r)) ratios.push_back(r);
  }
  return ratios;
}

std::string no_groups_reason(std::size_t enough_runs, std::size_t min_runs,
                             const std::set<std::string>& variants) {
  if (enough_runs == 0) return fmt::format("no density ratio has {} or more runs", min_runs);
  return fmt::format(
      "no density group mixes pressure, boundary or diameter (every run: {}): I/γ̄ = sqrt(d g "
      "ρ_l / P) is then one constant, I and γ̄ are proportional, and neither can collapse "
      "better",
      variants.empty() ? std::string("—") : *variants.begin());
}

}  // namespace

void check_collapse(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& c = cr.at("i_collapse");
  CheckResult r = base(c, ea.engine);
  const double max_ratio = c.number("max_ratio");
  const auto min_runs = static_cast<std::size_t>(c.number("min_runs_per_density"));
  std::map<double, std::vector<Pt>> by_rho;
  std::map<double, std::set<std::string>> variants;
  std::set<std::string> all_variants;
  for (const auto& w : rows)
    if (w.rho > 1.0 && w.inertia > 0.0 && w.gbar > 0.0 && finite(w.vs)) {
      by_rho[density_key(w.rho)].push_back({w.inertia, w.gbar, w.vs});
      variants[density_key(w.rho)].insert(w.variant);
      all_variants.insert(w.variant);
    }
  std::vector<std::vector<Pt>> groups;
  std::size_t enough_runs = 0;
  for (const auto& [rho, pts] : by_rho) {
    std::vector<double> xi, xg, y;
    for (const auto& p : pts) {
      xi.push_back(p.xa);
      xg.push_back(p.xb);
      y.push_back(p.y);
    }
    ea.densities.push_back(rho);
    ea.curve_vs_i.push_back(fit_master_curve(xi, y));
    ea.curve_vs_gbar.push_back(fit_master_curve(xg, y));
    if (pts.size() < min_runs) continue;
    ++enough_runs;
    if (variants[rho].size() >= 2) groups.push_back(pts);
  }
  r.criterion = fmt::format(
      "95 % interval of scatter(I) / scatter(γ̄) within (-∞, {}] (groups of >= {} runs per ρ̄ "
      "that mix P, boundary or d)",
      max_ratio, min_runs);
  if (groups.empty()) {
    ea.checks.push_back(inconclusive(r, no_groups_reason(enough_runs, min_runs, all_variants)));
    return;
  }
  r.value = pooled_ratio(groups);
  const auto boots = bootstrap_ratios(groups, static_cast<int>(c.number("bootstrap")), 2024);
  r.uncertainty = boots.size() >= 2 ? sample_sd(boots) : kNaN;
  r.detail = fmt::format("{} density group(s) used", groups.size());
  judge(r, {{"", percentile_interval(boots), {-INFINITY, max_ratio}}});
  ea.checks.push_back(r);
}

}  // namespace dembench::validation::check_detail
