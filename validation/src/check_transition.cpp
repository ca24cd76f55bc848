// The z(I) transition (Fig. 5a inset) and φ at its breakpoint (Fig. 2a/5b
// insets). A breakpoint is only located when the runs hold enough distinct
// I on each side of it: with fewer, a continuous two-segment fit is (nearly)
// exactly determined for any breakpoint between them, and its exponents and
// I_c say nothing, so every transition check is then inconclusive.
#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "check_parts.hpp"

namespace dembench::validation::check_detail {
namespace {

// The three intervals and their accepted ranges; judged only when the
// breakpoint is located, recorded for the report either way.
void judge_transition(const Criterion& clo, const Criterion& chi, const Criterion& cbp,
                      const PowerLawTransition& f, bool located, CheckResult& rlo,
                      CheckResult& rhi, CheckResult& rbp) {
  const double elo = clo.number("expected"), tlo = clo.number("tolerance");
  const double ehi = chi.number("expected"), thi = chi.number("tolerance");
  const double ec = cbp.number("expected"), fc = cbp.number("factor");
  const std::vector<std::pair<CheckResult*, Condition>> parts{
      {&rlo, {"", f.a_lo_ci, {elo - tlo, elo + tlo}}},
      {&rhi, {"", f.a_hi_ci, {ehi - thi, ehi + thi}}},
      {&rbp, {"", f.i_c_ci, {ec / fc, ec * fc}}}};
  for (const auto& [r, c] : parts) {
    if (located) judge(*r, {c});
    else record_interval(*r, c.ci, c.accepted);
  }
}

}  // namespace

void check_transition(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& clo = cr.at("transition_exponent_low");
  const Criterion& chi = cr.at("transition_exponent_high");
  const Criterion& cbp = cr.at("transition_breakpoint");
  const std::size_t side = min_distinct_per_side(cr);
  std::vector<double> xi, xe, z;
  for (const auto& w : rows)
    if (w.inertia > 0.0 && w.z > 0.0) {
      xi.push_back(w.inertia);
      xe.push_back(w.inertia_err);
      z.push_back(w.z);
    }
  CheckResult rlo = base(clo, ea.engine), rhi = base(chi, ea.engine), rbp = base(cbp, ea.engine);
  rlo.criterion = fmt::format("95 % interval of a_low within {} ± {}", clo.number("expected"),
                              clo.number("tolerance"));
  rhi.criterion = fmt::format("95 % interval of a_high within {} ± {}", chi.number("expected"),
                              chi.number("tolerance"));
  rbp.criterion = fmt::format("95 % interval of I_c within [{} / {}, {} × {}]; >= {} distinct I "
                              "on each side",
                              cbp.number("expected"), cbp.number("factor"), cbp.number("expected"),
                              cbp.number("factor"), side);
  const auto levels = distinct_inertia(cr, xi, xe);
  // Fitted whenever a fit exists, so the report shows what the data give
  // even when they cannot locate the breakpoint.
  ea.z_fit = fit_power_law_transition(xi, z, static_cast<int>(clo.number("bootstrap")));
  std::string why;
  if (!ea.z_fit.ok) {
    why = fmt::format("{} runs with z and I at {} distinct I: too few for a two-segment fit",
                      xi.size(), levels.size());
  } else {
    const auto& f = ea.z_fit;
    rlo.value = f.a_lo;
    rlo.uncertainty = f.a_lo_se;
    rhi.value = f.a_hi;
    rhi.uncertainty = f.a_hi_se;
    rbp.value = f.i_c;
    rbp.uncertainty = f.i_c_se;
    rbp.detail = fmt::format("{} runs at {} distinct I", xi.size(), levels.size());
    const SideCounts s = count_sides(levels, f.i_c);
    if (s.below < side || s.above < side)
      why = fmt::format("only {} distinct I below the breakpoint I_c = {:.3g} and {} above; {} "
                        "needed on each side",
                        s.below, f.i_c, s.above, side);
  }
  ea.z_located = why.empty();
  if (ea.z_fit.ok) judge_transition(clo, chi, cbp, ea.z_fit, ea.z_located, rlo, rhi, rbp);
  for (CheckResult* r : {&rlo, &rhi, &rbp})
    ea.checks.push_back(ea.z_located ? *r : inconclusive(*r, why));
}

void check_phi(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& c = cr.at("phi_at_breakpoint");
  CheckResult r = base(c, ea.engine);
  const double expected = c.number("expected"), tol = c.number("tolerance");
  r.criterion = fmt::format("95 % interval of φ(I_c), I_c's interval propagated, within {} ± {}",
                            expected, tol);
  std::vector<double> pi, pp;
  for (const auto& w : rows)
    if (w.inertia > 0.0 && finite(w.phi)) {
      pi.push_back(w.inertia);
      pp.push_back(w.phi);
    }
  const MasterCurve phic = fit_master_curve(pi, pp);
  const Interval ic = ea.z_fit.i_c_ci;
  if (!ea.z_located || !ic.finite()) {
    ea.checks.push_back(inconclusive(r, "I_c is not located (transition_breakpoint is inconclusive)"));
    return;
  }
  if (phic.n < 3 || !phic.covers(ic.lo) || !phic.covers(ic.hi)) {
    ea.checks.push_back(inconclusive(r, fmt::format("φ(I) does not span I_c's 95 % interval {}",
                                                    format_range(ic))));
    return;
  }
  // φ(I) is smooth but need not be monotone: the interval is the curve's
  // range ± 1.96 σ over the whole I_c interval, not just at its ends.
  Interval ci{INFINITY, -INFINITY};
  constexpr int kSteps = 40;
  for (int k = 0; k <= kSteps; ++k) {
    const double x = ic.lo * std::pow(ic.hi / ic.lo, static_cast<double>(k) / kSteps);
    ci.lo = std::min(ci.lo, phic(x) - kZ95 * phic.sigma(x));
    ci.hi = std::max(ci.hi, phic(x) + kZ95 * phic.sigma(x));
  }
  ea.phi_at_ic = phic(ea.z_fit.i_c);
  ea.phi_at_ic_err = (ci.hi - ci.lo) / (2.0 * kZ95);
  r.value = ea.phi_at_ic;
  r.uncertainty = ea.phi_at_ic_err;
  r.detail = fmt::format("at I_c = {:.3g}, over I_c in {}", ea.z_fit.i_c, format_range(ic));
  judge(r, {{"", ci, {expected - tol, expected + tol}}});
  ea.checks.push_back(r);
}

}  // namespace dembench::validation::check_detail
