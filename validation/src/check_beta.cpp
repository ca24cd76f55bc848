// β (Eq. 9, Fig. 5b): v̄_s = X / β with X = z (ρ̄-1) I / (6 sqrt(ρ̄)), fitted
// through the origin with both v̄_s's and X's errors, over the runs whose
// intruders sink: a run with v̄_s not significantly above zero carries no
// drag to measure (and a rising one contradicts the model's premise).
#include <fmt/format.h>

#include "check_parts.hpp"

namespace dembench::validation::check_detail {

void check_beta(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& c = cr.at("beta");
  CheckResult r = base(c, ea.engine);
  const double expected = c.number("expected"), tol = c.number("tolerance");
  const double cmax = c.number("max_curvature");
  const double sink_sigma = c.number("sinking_sigma");
  const auto min_runs = static_cast<std::size_t>(c.number("min_runs"));
  r.criterion = fmt::format("95 % interval of β within {} ± {} and of the relative curvature "
                            "within ±{} (>= {} sinking runs)",
                            expected, tol, cmax, min_runs);
  std::vector<double> x, xe, y, ye;
  std::size_t usable = 0;
  for (const auto& w : rows) {
    if (!(w.rho > 1.0 && w.inertia > 0.0 && w.z > 0.0 && finite(w.vs))) continue;
    ++usable;
    // Significance needs an error: a run without one cannot show it sinks.
    if (!(finite(w.vs_err) && w.vs > sink_sigma * w.vs_err)) continue;
    const double xv = w.z * (w.rho - 1.0) * w.inertia / (6.0 * std::sqrt(w.rho));
    const double rz = finite(w.z_err) ? w.z_err / w.z : 0.0;
    const double ri = finite(w.inertia_err) ? w.inertia_err / w.inertia : 0.0;
    x.push_back(xv);
    xe.push_back(xv * std::hypot(rz, ri));
    y.push_back(w.vs);
    ye.push_back(w.vs_err);
  }
  const std::string counts = fmt::format("{} of {} runs with z, I, ρ̄ > 1 and v̄_s sink "
                                         "significantly (v̄_s > {:.3g} σ)",
                                         x.size(), usable, sink_sigma);
  if (x.size() < min_runs) {
    ea.checks.push_back(inconclusive(r, fmt::format("{}; {} needed", counts, min_runs)));
    return;
  }
  ea.beta = fit_beta(x, y, xe, ye);
  if (!ea.beta.ok) {
    ea.checks.push_back(inconclusive(r, counts + "; the fitted slope is not positive"));
    return;
  }
  const OriginFit& l = ea.beta.line;
  r.value = ea.beta.beta;
  r.uncertainty = ea.beta.beta_err;
  r.detail = fmt::format("{}; χ²/dof {:.3g}; relative curvature {:.3g} ± {:.2g}", counts,
                         l.chi2_red, l.curvature, l.curvature_err);
  judge(r, {{"β", ea.beta.beta_ci, {expected - tol, expected + tol}},
            {"relative curvature", gaussian_interval(l.curvature, l.curvature_err), {-cmax, cmax}}});
  ea.checks.push_back(r);
}

}  // namespace dembench::validation::check_detail
