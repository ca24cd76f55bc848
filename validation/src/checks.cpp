// The paper's claims (SPEC §8) evaluated per engine. Every number a check
// uses comes from the observables files; every threshold from the criteria.
#include "dembench/validation/checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <fmt/format.h>

namespace dembench::validation {
namespace {

// One run reduced to the numbers the checks use.
struct Row {
  double rho = kNaN, inertia = kNaN, inertia_err = kNaN, gbar = kNaN, vs = kNaN, vs_err = kNaN,
         z = kNaN, mu = kNaN, phi = kNaN;
};

Row row_of(const Observables& o) {
  Row r;
  r.rho = o.value(obs::density_ratio);
  r.inertia = o.value(obs::inertia_number);
  if (auto it = o.values.find(obs::inertia_number); it != o.values.end())
    r.inertia_err = it->second.uncertainty;
  r.gbar = o.value(obs::shear_rate_dimless);
  r.vs = o.value(obs::segregation_velocity_dimless);
  if (auto it = o.values.find(obs::segregation_velocity_dimless); it != o.values.end())
    r.vs_err = it->second.uncertainty;
  r.z = o.value(obs::coordination_number);
  r.mu = o.value(obs::mu_eff);
  r.phi = o.value(obs::packing_fraction);
  return r;
}

bool finite(double x) { return std::isfinite(x); }

CheckResult base(const Criterion& c, const std::string& engine, const std::string& scope = {}) {
  CheckResult r;
  r.id = c.id;
  r.engine = engine;
  r.scope = scope;
  r.title = c.title;
  r.reproduces = c.reproduces;
  return r;
}

CheckResult skipped(CheckResult r, std::string why) {
  r.status = CheckStatus::skipped;
  r.detail = std::move(why);
  return r;
}

CheckStatus verdict(bool ok) { return ok ? CheckStatus::pass : CheckStatus::fail; }

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Pooled scatter ratio sqrt(sum n s_a^2 / sum n s_b^2) over groups of
// (x_a, x_b, y) points: the same y against two candidate variables.
struct Pt {
  double xa, xb, y;
};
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

double bootstrap_ratio_sd(const std::vector<std::vector<Pt>>& groups, int b, std::uint64_t seed) {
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
  return sd_of(ratios);
}

void check_collapse(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& c = cr.at("i_collapse");
  CheckResult r = base(c, ea.engine);
  const double max_ratio = c.number("max_ratio");
  const auto min_runs = static_cast<std::size_t>(c.number_or("min_runs_per_density", 4));
  std::map<double, std::vector<Pt>> by_rho;
  for (const auto& w : rows)
    if (w.rho > 1.0 && w.inertia > 0.0 && w.gbar > 0.0 && finite(w.vs))
      by_rho[density_key(w.rho)].push_back({w.inertia, w.gbar, w.vs});
  std::vector<std::vector<Pt>> groups;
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
    if (pts.size() >= min_runs) groups.push_back(pts);
  }
  r.criterion = fmt::format("scatter(I) / scatter(γ̄) <= {} (groups of >= {} runs per ρ̄)",
                            max_ratio, min_runs);
  if (groups.empty()) {
    ea.checks.push_back(skipped(r, fmt::format("no density ratio has {} or more runs", min_runs)));
    return;
  }
  r.value = pooled_ratio(groups);
  r.uncertainty =
      bootstrap_ratio_sd(groups, static_cast<int>(c.number_or("bootstrap", 200)), 2024);
  r.status = verdict(finite(r.value) && r.value <= max_ratio);
  r.detail = fmt::format("{} density group(s) used", groups.size());
  ea.checks.push_back(r);
}

void check_density(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& cl = cr.at("density_linear");
  const Criterion& ct = cr.at("traditional_exponent");
  const auto min_dens = static_cast<std::size_t>(cl.number_or("min_densities", 2));
  const auto it = cl.number_lists.find("target_inertia");
  const std::vector<double> targets =
      it == cl.number_lists.end() ? std::vector<double>{} : it->second;
  for (double target : targets) {
    const std::string scope = fmt::format("I = {:.4f}", target);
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
    CheckResult rl = base(cl, ea.engine, scope);
    CheckResult rt = base(ct, ea.engine, scope);
    const double fmax = cl.number("max_intercept_fraction");
    const double min_r2 = cl.number("min_r2");
    rl.criterion = fmt::format("|intercept| / max v̄_s <= {} and R² (through origin) >= {}", fmax,
                               min_r2);
    const double nmin = ct.number("min"), nmax = ct.number("max"), ntol = ct.number_or("tolerance", 0.0);
    rt.criterion = fmt::format("{} - {} <= n <= {} + {}", nmin, ntol, nmax, ntol);
    if (fi.rho.size() < min_dens) {
      const std::string why = fmt::format(
          "{} density ratio(s) have runs spanning this I; {} needed", fi.rho.size(), min_dens);
      ea.checks.push_back(skipped(rl, why));
      ea.checks.push_back(skipped(rt, why));
      ea.fixed.push_back(fi);
      continue;
    }
    fi.line = fit_through_origin(fi.x, fi.y);
    // Scaled by the largest |v̄_s|: intruders that rise (v̄_s < 0) must not
    // flip the sign of the uncertainty.
    double ymax = 0.0;
    for (const double v : fi.y) ymax = std::max(ymax, std::abs(v));
    rl.value = ymax > 0.0 ? fi.line.intercept / ymax : std::nan("");
    rl.uncertainty = ymax > 0.0 ? std::abs(fi.line.intercept_err) / ymax : std::nan("");
    rl.status = verdict(std::abs(rl.value) <= fmax && fi.line.r2 >= min_r2);
    rl.detail = fmt::format("slope {:.4g} ± {:.2g}, R² {:.4f}, {} densities", fi.line.slope,
                            fi.line.slope_err, fi.line.r2, fi.rho.size());
    ea.checks.push_back(rl);

    std::vector<double> dm1;
    for (double rho : fi.rho) dm1.push_back(rho - 1.0);
    fi.traditional = fit_power_law(dm1, fi.y);
    rt.value = fi.traditional.ok ? fi.traditional.exponent : std::nan("");
    rt.uncertainty = fi.traditional.ok ? fi.traditional.exponent_err : std::nan("");
    rt.status = verdict(fi.traditional.ok && rt.value >= nmin - ntol && rt.value <= nmax + ntol);
    if (!fi.traditional.ok) {
      const auto sinking = std::count_if(fi.y.begin(), fi.y.end(), [](double v) { return v > 0.0; });
      rt.detail = fmt::format(
          "no power law: {} of {} densities have sinking intruders (v̄_s > 0), the fit needs 2",
          sinking, fi.y.size());
    }
    ea.checks.push_back(rt);
    ea.fixed.push_back(fi);
  }

  // Collapse of all runs: Eq. 7 scaling against the traditional one.
  const Criterion& cc = cr.at("density_collapse");
  CheckResult rc = base(cc, ea.engine);
  const double max_ratio = cc.number("max_ratio");
  rc.criterion = fmt::format("scatter(Eq. 7 scaling) / scatter(traditional) <= {}", max_ratio);
  std::vector<Row> pts;
  std::map<double, int> dens;
  for (const auto& w : rows) {
    if (!(w.rho > 1.0) || !(w.inertia > 0.0) || !finite(w.vs)) continue;
    pts.push_back(w);
    ++dens[density_key(w.rho)];
  }
  if (dens.size() < 2 || pts.size() < 5) {
    ea.checks.push_back(
        skipped(rc, fmt::format("{} runs over {} density ratio(s); need >= 5 over >= 2",
                                pts.size(), dens.size())));
    return;
  }
  const auto ratio_of = [&](const std::vector<std::size_t>& idx) {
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
  };
  std::vector<std::size_t> all(pts.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  rc.value = ratio_of(all);
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  std::vector<double> boots;
  for (int b = 0; b < 200; ++b) {
    std::vector<std::size_t> idx(all.size());
    for (auto& k : idx) k = pick(rng);
    const double v = ratio_of(idx);
    if (finite(v)) boots.push_back(v);
  }
  rc.uncertainty = sd_of(boots);
  rc.status = verdict(finite(rc.value) && rc.value <= max_ratio);
  rc.detail = fmt::format("{} runs, {} density ratios", pts.size(), dens.size());
  ea.checks.push_back(rc);
}

void check_transition(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& clo = cr.at("transition_exponent_low");
  const Criterion& chi = cr.at("transition_exponent_high");
  const Criterion& cbp = cr.at("transition_breakpoint");
  const Criterion& cmu = cr.at("mu_saturation");
  const Criterion& cphi = cr.at("phi_at_breakpoint");
  const auto min_runs = static_cast<std::size_t>(clo.number_or("min_runs", 7));
  std::vector<double> xi, z;
  for (const auto& w : rows)
    if (w.inertia > 0.0 && w.z > 0.0) {
      xi.push_back(w.inertia);
      z.push_back(w.z);
    }
  CheckResult rlo = base(clo, ea.engine), rhi = base(chi, ea.engine), rbp = base(cbp, ea.engine);
  rlo.criterion = fmt::format("|a_low - {}| <= {}", clo.number("expected"), clo.number("tolerance"));
  rhi.criterion = fmt::format("|a_high - {}| <= {}", chi.number("expected"), chi.number("tolerance"));
  rbp.criterion = fmt::format("{} / {} <= I_c <= {} × {}", cbp.number("expected"),
                              cbp.number("factor"), cbp.number("expected"), cbp.number("factor"));
  if (xi.size() >= min_runs) {
    ea.z_fit = fit_power_law_transition(xi, z, static_cast<int>(clo.number_or("bootstrap", 1000)));
  }
  if (!ea.z_fit.ok) {
    const std::string why = fmt::format("{} runs with z and I; {} needed", xi.size(), min_runs);
    ea.checks.push_back(skipped(rlo, why));
    ea.checks.push_back(skipped(rhi, why));
    ea.checks.push_back(skipped(rbp, why));
  } else {
    const auto& f = ea.z_fit;
    const auto ci = [](const Interval& i) { return fmt::format("95% CI [{:.3g}, {:.3g}]", i.lo, i.hi); };
    rlo.value = f.a_lo;
    rlo.uncertainty = f.a_lo_se;
    rlo.status = verdict(std::abs(f.a_lo - clo.number("expected")) <= clo.number("tolerance"));
    rlo.detail = ci(f.a_lo_ci);
    rhi.value = f.a_hi;
    rhi.uncertainty = f.a_hi_se;
    rhi.status = verdict(std::abs(f.a_hi - chi.number("expected")) <= chi.number("tolerance"));
    rhi.detail = ci(f.a_hi_ci);
    rbp.value = f.i_c;
    rbp.uncertainty = f.i_c_se;
    rbp.status = verdict(std::abs(std::log(f.i_c / cbp.number("expected"))) <=
                         std::log(cbp.number("factor")));
    rbp.detail = ci(f.i_c_ci) + fmt::format(", {} runs", xi.size());
    ea.checks.push_back(rlo);
    ea.checks.push_back(rhi);
    ea.checks.push_back(rbp);
  }
  const double i_ref = ea.z_fit.ok ? ea.z_fit.i_c : cbp.number("expected");

  // mu_eff saturation: breakpoint of mu against ln I.
  CheckResult rmu = base(cmu, ea.engine);
  const double factor = cmu.number("factor");
  rmu.criterion = fmt::format("I_sat within a factor {} of I_c = {:.3g}{}", factor, i_ref,
                              ea.z_fit.ok ? "" : " (expected value; z fit unavailable)");
  std::vector<double> u, mu;
  for (const auto& w : rows)
    if (w.inertia > 0.0 && finite(w.mu)) {
      u.push_back(std::log(w.inertia));
      mu.push_back(w.mu);
    }
  if (u.size() >= min_runs) ea.mu_fit = fit_two_segment(u, mu);
  if (!ea.mu_fit.ok) {
    ea.checks.push_back(skipped(rmu, fmt::format("{} runs with μ_eff and I; {} needed", u.size(), min_runs)));
  } else {
    rmu.value = std::exp(ea.mu_fit.u_c);
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::size_t> pick(0, u.size() - 1);
    std::vector<double> lb, bu(u.size()), bm(u.size());
    for (int b = 0; b < static_cast<int>(cmu.number_or("bootstrap", 200)); ++b) {
      for (std::size_t k = 0; k < u.size(); ++k) {
        const auto j = pick(rng);
        bu[k] = u[j];
        bm[k] = mu[j];
      }
      const TwoSegmentFit g = fit_two_segment(bu, bm);
      if (g.ok) lb.push_back(g.u_c);
    }
    rmu.uncertainty = rmu.value * sd_of(lb);
    rmu.status = verdict(std::abs(std::log(rmu.value / i_ref)) <= std::log(factor));
    rmu.detail = fmt::format("slopes dμ/dlnI {:.3g} below, {:.3g} above", ea.mu_fit.slope_lo,
                             ea.mu_fit.slope_hi);
    ea.checks.push_back(rmu);
  }

  // phi at the breakpoint.
  CheckResult rphi = base(cphi, ea.engine);
  rphi.criterion = fmt::format("|φ(I_c) - {}| <= {}", cphi.number("expected"), cphi.number("tolerance"));
  std::vector<double> pi, pp;
  for (const auto& w : rows)
    if (w.inertia > 0.0 && finite(w.phi)) {
      pi.push_back(w.inertia);
      pp.push_back(w.phi);
    }
  const MasterCurve phic = fit_master_curve(pi, pp);
  if (!ea.z_fit.ok || phic.n < 3 || !phic.covers(ea.z_fit.i_c)) {
    ea.checks.push_back(skipped(rphi, ea.z_fit.ok ? "φ(I) does not span I_c" : "no I_c (z fit unavailable)"));
  } else {
    const double ic = ea.z_fit.i_c;
    const double l = std::log(ic);
    double slope = 0.0, p = 1.0;
    for (Eigen::Index k = 1; k < phic.coef.size(); ++k, p *= l)
      slope += static_cast<double>(k) * phic.coef(k) * p;
    ea.phi_at_ic = phic(ic);
    const double rel_ic = finite(ea.z_fit.i_c_se) ? ea.z_fit.i_c_se / ic : 0.0;
    ea.phi_at_ic_err = std::hypot(phic.sigma(ic), slope * rel_ic);
    rphi.value = ea.phi_at_ic;
    rphi.uncertainty = ea.phi_at_ic_err;
    rphi.status = verdict(std::abs(rphi.value - cphi.number("expected")) <= cphi.number("tolerance"));
    rphi.detail = fmt::format("at I_c = {:.3g}", ic);
    ea.checks.push_back(rphi);
  }
}

void check_beta(const Criteria& cr, const std::vector<Row>& rows, EngineAnalysis& ea) {
  const Criterion& c = cr.at("beta");
  CheckResult r = base(c, ea.engine);
  r.criterion = fmt::format("|β - {}| <= {}", c.number("expected"), c.number("tolerance"));
  std::vector<double> x, y;
  for (const auto& w : rows)
    if (w.rho > 1.0 && w.inertia > 0.0 && w.z > 0.0 && finite(w.vs)) {
      x.push_back(w.z * (w.rho - 1.0) * w.inertia / (6.0 * std::sqrt(w.rho)));
      y.push_back(w.vs);
    }
  const auto min_runs = static_cast<std::size_t>(c.number_or("min_runs", 3));
  if (x.size() >= min_runs) ea.beta = fit_beta(x, y);
  if (!ea.beta.ok) {
    ea.checks.push_back(skipped(r, fmt::format("{} runs with z, I, ρ̄ > 1 and v̄_s; {} needed (or "
                                               "no positive slope)",
                                               x.size(), min_runs)));
    return;
  }
  r.value = ea.beta.beta;
  r.uncertainty = ea.beta.beta_err;
  r.status = verdict(std::abs(r.value - c.number("expected")) <= c.number("tolerance"));
  r.detail = fmt::format("{} runs, relative scatter {:.3g}", ea.beta.n, ea.beta.rel_scatter);
  ea.checks.push_back(r);
}

}  // namespace

const char* to_string(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::skipped: return "skipped";
  }
  return "?";
}

double density_key(double rho_bar) { return std::round(rho_bar * 100.0) / 100.0; }

std::vector<const CheckResult*> SuiteResult::all_checks() const {
  std::vector<const CheckResult*> out;
  for (const auto& e : engines)
    for (const auto& c : e.checks) out.push_back(&c);
  for (const auto& c : agreement_checks) out.push_back(&c);
  return out;
}

bool SuiteResult::any_failed() const {
  const auto all = all_checks();
  return std::any_of(all.begin(), all.end(),
                     [](const CheckResult* c) { return c->status == CheckStatus::fail; });
}

EngineAnalysis analyse_runs(const std::vector<Observables>& runs,
                            const std::vector<std::size_t>& idx, const Criteria& criteria,
                            const std::string& engine) {
  EngineAnalysis ea;
  ea.engine = engine;
  ea.runs = idx;
  std::vector<Row> rows;
  for (auto i : idx) rows.push_back(row_of(runs.at(i)));
  check_collapse(criteria, rows, ea);
  check_density(criteria, rows, ea);
  check_transition(criteria, rows, ea);
  check_beta(criteria, rows, ea);
  return ea;
}

const CheckResult* EngineAnalysis::check(const std::string& id) const {
  const auto it = std::find_if(checks.begin(), checks.end(),
                               [&](const CheckResult& c) { return c.id == id; });
  return it == checks.end() ? nullptr : &*it;
}

SuiteResult run_checks(const std::vector<Observables>& runs, const Criteria& criteria) {
  SuiteResult out;
  std::map<std::string, std::vector<std::size_t>> by_engine;
  for (std::size_t i = 0; i < runs.size(); ++i) by_engine[runs[i].run.engine].push_back(i);
  for (const auto& [engine, idx] : by_engine)
    out.engines.push_back(analyse_runs(runs, idx, criteria, engine));
  compare_engines(runs, criteria, out);
  return out;
}

}  // namespace dembench::validation
