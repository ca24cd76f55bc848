// The density claims: Eq. 7 (v̄_s linear in (ρ̄-1)/sqrt(ρ̄) through the origin
// at fixed I, Fig. 3), the traditional exponent (Fig. 3 inset) and the Eq. 7
// collapse against the traditional one (Fig. 5b vs Fig. 4).
#include <algorithm>
#include <map>
#include <random>

#include <fmt/format.h>

#include "check_parts.hpp"

namespace dembench::validation::check_detail {
namespace {

// v̄_s at one I from each density's master curve (never extrapolated).
FixedInertia at_inertia(const EngineAnalysis& ea, double target) {
  FixedInertia fi;
  fi.inertia = target;
  for (std::size_t g = 0; g < ea.densities.size(); ++g) {
    const MasterCurve& mc = ea.curve_vs_i[g];
    const double rho = ea.densities[g];
    if (!(rho > 1.0) || mc.n < 3 || !mc.covers(target)) continue;
    fi.rho.push_back(rho);
    fi.x.push_back((rho - 1.0) / std::sqrt(rho));
    fi.y.push_back(mc(target));
    fi.y_err.push_back(mc.sigma(target));
  }
  return fi;
}

CheckResult judge_linear(const Criterion& cl, CheckResult r, FixedInertia& fi) {
  const double fmax = cl.number("max_intercept_fraction");
  const double cmax = cl.number("max_curvature");
  fi.line = fit_through_origin(fi.x, fi.y, fi.y_err);
  // Scaled by the largest |v̄_s|: intruders that rise (v̄_s < 0) must not
  // flip the sign of the uncertainty.
  double ymax = 0.0;
  for (const double v : fi.y) ymax = std::max(ymax, std::abs(v));
  r.value = ymax > 0.0 ? fi.line.intercept / ymax : kNaN;
  r.uncertainty = ymax > 0.0 ? std::abs(fi.line.intercept_err) / ymax : kNaN;
  r.detail = fmt::format("slope {:.4g} ± {:.2g}, relative curvature {:.3g} ± {:.2g}, χ²/dof {:.3g}, "
                         "{} densities",
                         fi.line.slope, fi.line.slope_err, fi.line.curvature,
                         fi.line.curvature_err, fi.line.chi2_red, fi.rho.size());
  judge(r, {{"intercept / max |v̄_s|", gaussian_interval(r.value, r.uncertainty), {-fmax, fmax}},
            {"relative curvature", gaussian_interval(fi.line.curvature, fi.line.curvature_err),
             {-cmax, cmax}}});
  return r;
}

CheckResult judge_traditional(const Criterion& ct, CheckResult r, FixedInertia& fi) {
  const double lo = ct.number("min") - ct.number("tolerance");
  const double hi = ct.number("max") + ct.number("tolerance");
  std::vector<double> dm1;
  for (double rho : fi.rho) dm1.push_back(rho - 1.0);
  const auto sinking = std::count_if(fi.y.begin(), fi.y.end(), [](double v) { return v > 0.0; });
  if (static_cast<std::size_t>(sinking) == fi.y.size()) fi.traditional = fit_power_law(dm1, fi.y);
  if (fi.traditional.ok) {
    r.value = fi.traditional.exponent;
    r.uncertainty = fi.traditional.exponent_err;
    judge(r, {{"", gaussian_interval(r.value, r.uncertainty), {lo, hi}}});
    return r;
  }
  // A power law with a positive prefactor needs every v̄_s > 0: it is
  // refuted when some density's intruders rise beyond their 95 % interval.
  bool refuted = false;
  for (std::size_t k = 0; k < fi.y.size(); ++k)
    refuted = refuted || fi.y[k] + kZ95 * (finite(fi.y_err[k]) ? fi.y_err[k] : 0.0) < 0.0;
  const std::string why = fmt::format(
      "no power law: {} of {} densities have sinking intruders (v̄_s > 0), the fit needs all",
      sinking, fi.y.size());
  if (!refuted) return inconclusive(r, why);
  r.status = CheckStatus::fail;
  r.detail = why + "; some rise beyond their 95 % interval";
  return r;
}

void check_collapse_of_scalings(const Criteria& cr, const std::vector<Row>& rows,
                                EngineAnalysis& ea);

}  // namespace

void check_density(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& cl = cr.at("density_linear");
  const Criterion& ct = cr.at("traditional_exponent");
  const auto min_dens = static_cast<std::size_t>(cl.number("min_densities"));
  const std::vector<double>& targets = cl.number_list("target_inertia");
  for (double target : targets) {
    const std::string scope = fmt::format("I = {:.4f}", target);
    FixedInertia fi = at_inertia(ea, target);
    CheckResult rl = base(cl, ea.engine, scope);
    CheckResult rt = base(ct, ea.engine, scope);
    rl.criterion = fmt::format(
        "95 % intervals of intercept / max |v̄_s| within ±{} and of the relative curvature "
        "within ±{} (>= {} densities)",
        cl.number("max_intercept_fraction"), cl.number("max_curvature"), min_dens);
    rt.criterion = fmt::format("95 % interval of n within [{}, {}]",
                               ct.number("min") - ct.number("tolerance"),
                               ct.number("max") + ct.number("tolerance"));
    if (fi.rho.size() < min_dens) {
      const std::string why = fmt::format(
          "only {} density ratio(s) have runs spanning this I; {} needed", fi.rho.size(), min_dens);
      ea.checks.push_back(inconclusive(rl, why));
      ea.checks.push_back(inconclusive(rt, why));
    } else {
      ea.checks.push_back(judge_linear(cl, rl, fi));
      ea.checks.push_back(judge_traditional(ct, rt, fi));
    }
    ea.fixed.push_back(fi);
  }
  check_collapse_of_scalings(cr, rows, ea);
}

namespace {

// Scatter ratio of the Eq. 7 scaling to the traditional one about one
// master curve in I, over the runs idx.
double scaling_ratio(const std::vector<Row>& pts, const std::vector<std::size_t>& idx) {
  std::vector<double> x, y7, yt;
  for (auto k : idx) {
    const Row& w = pts[k];
    x.push_back(w.inertia);
    y7.push_back(w.vs * std::sqrt(w.rho) / (w.rho - 1.0));
    yt.push_back(w.vs / (w.rho - 1.0));
  }
  const double s7 = fit_master_curve(x, y7).rel_scatter;
  const double st = fit_master_curve(x, yt).rel_scatter;
  return st > 0.0 ? s7 / st : kNaN;
}

void check_collapse_of_scalings(const Criteria& cr, const std::vector<Row>& rows,
                                EngineAnalysis& ea) {
  const Criterion& cc = cr.at("density_collapse");
  CheckResult rc = base(cc, ea.engine);
  const double max_ratio = cc.number("max_ratio");
  const auto min_dens = static_cast<std::size_t>(cc.number("min_densities"));
  const auto min_runs = static_cast<std::size_t>(cc.number("min_runs"));
  rc.criterion = fmt::format("95 % interval of scatter(Eq. 7 scaling) / scatter(traditional) "
                             "within (-∞, {}]",
                             max_ratio);
  std::vector<Row> pts;
  std::map<double, int> dens;
  for (const auto& w : rows) {
    if (!(w.rho > 1.0) || !(w.inertia > 0.0) || !finite(w.vs)) continue;
    pts.push_back(w);
    ++dens[density_key(w.rho)];
  }
  if (dens.size() < min_dens || pts.size() < min_runs) {
    ea.checks.push_back(inconclusive(
        rc, fmt::format("{} runs over {} density ratio(s); >= {} over >= {} needed", pts.size(),
                        dens.size(), min_runs, min_dens)));
    return;
  }
  std::vector<std::size_t> all(pts.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  rc.value = scaling_ratio(pts, all);
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  std::vector<double> boots;
  for (int b = 0; b < static_cast<int>(cc.number("bootstrap")); ++b) {
    std::vector<std::size_t> idx(all.size());
    for (auto& k : idx) k = pick(rng);
    const double v = scaling_ratio(pts, idx);
    if (finite(v)) boots.push_back(v);
  }
  rc.uncertainty = boots.size() >= 2 ? sample_sd(boots) : kNaN;
  rc.detail = fmt::format("{} runs, {} density ratios", pts.size(), dens.size());
  judge(rc, {{"", percentile_interval(boots), {-INFINITY, max_ratio}}});
  ea.checks.push_back(rc);
}

}  // namespace
}  // namespace dembench::validation::check_detail
