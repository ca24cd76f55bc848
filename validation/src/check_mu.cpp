// μ_eff saturation (Fig. 5a): "saturates near I_c" means μ_eff is flat above
// the transition while it still rises below it. Both slopes of a continuous
// two-segment line μ_eff(ln I) broken at I_c are judged on percentile
// bootstrap intervals that resample the runs and, when the z fit located
// I_c, the breakpoint too (from the z fit's own bootstrap).
#include <random>

#include <fmt/format.h>

#include "check_parts.hpp"

namespace dembench::validation::check_detail {
namespace {

struct SlopeSamples {
  std::vector<double> lo, hi;
};

SlopeSamples bootstrap_slopes(const std::vector<double>& u, const std::vector<double>& mu,
                              double u_ref, const std::vector<double>& i_c_samples, int b) {
  SlopeSamples out;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, u.size() - 1);
  std::vector<double> bu(u.size()), bm(u.size());
  for (int k = 0; k < b; ++k) {
    for (std::size_t j = 0; j < u.size(); ++j) {
      const auto s = pick(rng);
      bu[j] = u[s];
      bm[j] = mu[s];
    }
    const double uc = i_c_samples.empty()
                          ? u_ref
                          : std::log(i_c_samples[static_cast<std::size_t>(k) % i_c_samples.size()]);
    const TwoSegmentFit g = fit_two_segment_at(bu, bm, uc);
    if (!g.ok) continue;
    out.lo.push_back(g.slope_lo);
    out.hi.push_back(g.slope_hi);
  }
  return out;
}

}  // namespace

void check_mu(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& c = cr.at("mu_saturation");
  CheckResult r = base(c, ea.engine);
  const double bound = c.number("max_slope_above");
  const std::size_t side = min_distinct_per_side(cr);
  const bool located = ea.z_located;
  const double i_ref = located ? ea.z_fit.i_c : cr.at("transition_breakpoint").number("expected");
  r.criterion = fmt::format(
      "95 % intervals of dμ_eff/d ln I above I_c = {:.3g}{} within ±{} and below it within "
      "(0, ∞); >= {} distinct I on each side",
      i_ref, located ? "" : " (the paper's; z did not locate one)", bound, side);
  std::vector<double> u, mu, xi, xe;
  for (const auto& w : rows)
    if (w.inertia > 0.0 && finite(w.mu)) {
      u.push_back(std::log(w.inertia));
      mu.push_back(w.mu);
      xi.push_back(w.inertia);
      xe.push_back(w.inertia_err);
    }
  const SideCounts s = count_sides(distinct_inertia(cr, xi, xe), i_ref);
  ea.mu_fit = fit_two_segment_at(u, mu, std::log(i_ref));
  if (s.below < side || s.above < side || !ea.mu_fit.ok) {
    ea.checks.push_back(inconclusive(
        r, fmt::format("only {} distinct I with μ_eff below I_c = {:.3g} and {} above; {} needed "
                       "on each side",
                       s.below, i_ref, s.above, side)));
    return;
  }
  const SlopeSamples b =
      bootstrap_slopes(u, mu, std::log(i_ref), located ? ea.z_fit.i_c_samples : std::vector<double>{},
                       static_cast<int>(c.number("bootstrap")));
  r.value = ea.mu_fit.slope_hi;
  r.uncertainty = b.hi.size() >= 2 ? sample_sd(b.hi) : kNaN;
  r.detail = fmt::format("dμ_eff/d ln I {:.3g} above I_c, {:.3g} below (95 % interval {})",
                         ea.mu_fit.slope_hi, ea.mu_fit.slope_lo,
                         format_range(percentile_interval(b.lo)));
  judge(r, {{"slope above I_c", percentile_interval(b.hi), {-bound, bound}},
            {"slope below I_c", percentile_interval(b.lo), {0.0, INFINITY}}});
  ea.checks.push_back(r);
}

}  // namespace dembench::validation::check_detail
