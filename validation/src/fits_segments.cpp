// Continuous two-segment lines and the two-power-law transition of z(I)
// (fits.hpp): a breakpoint found by grid search, intervals by bootstrap.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

#include "dembench/validation/fits.hpp"
#include "dembench/validation/stats.hpp"

namespace dembench::validation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Least squares of the continuous two-segment line at a fixed breakpoint,
// through its 3x3 normal equations: the breakpoint search calls this
// hundreds of times per fit and thousands of fits per bootstrap.
struct SegmentFit {
  Eigen::Vector3d coef = Eigen::Vector3d::Zero();
  double sse = std::numeric_limits<double>::infinity();
};

SegmentFit segment_lsq(const std::vector<double>& u, const std::vector<double>& v, double uc) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double du = u[i] - uc;
    const Eigen::Vector3d row(1.0, std::min(du, 0.0), std::max(du, 0.0));
    ata.noalias() += row * row.transpose();
    atb.noalias() += row * v[i];
  }
  SegmentFit f;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return f;
  f.coef = ldlt.solve(atb);
  // SSE from the residuals themselves: the normal-equation shortcut loses
  // precision when the fit is nearly exact.
  double sse = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double du = u[i] - uc;
    const double r = v[i] - f.coef(0) - f.coef(1) * std::min(du, 0.0) - f.coef(2) * std::max(du, 0.0);
    sse += r * r;
  }
  f.sse = sse;
  return f;
}

TwoSegmentFit to_fit(const SegmentFit& r, double uc) {
  TwoSegmentFit t;
  t.ok = std::isfinite(r.sse);
  t.sse = r.sse;
  t.u_c = uc;
  t.level = r.coef(0);
  t.slope_lo = r.coef(1);
  t.slope_hi = r.coef(2);
  return t;
}

}  // namespace

TwoSegmentFit fit_two_segment(const std::vector<double>& u, const std::vector<double>& v,
                              std::size_t min_side) {
  TwoSegmentFit best;
  const std::size_t n = std::min(u.size(), v.size());
  min_side = std::max<std::size_t>(min_side, 2);
  if (n < 2 * min_side + 1) return best;
  std::vector<double> us(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(us.begin(), us.end());
  // Breakpoints strictly inside, so each side keeps min_side points.
  const double lo = us[min_side - 1];
  const double hi = us[n - min_side];
  if (!(hi > lo)) return best;
  best.sse = std::numeric_limits<double>::infinity();
  const auto scan = [&](double a, double b, int steps) {
    for (int k = 0; k <= steps; ++k) {
      const double uc = a + (b - a) * static_cast<double>(k) / steps;
      const SegmentFit r = segment_lsq(u, v, uc);
      if (r.sse < best.sse) best = to_fit(r, uc);
    }
  };
  constexpr int kGrid = 200;
  scan(lo, hi, kGrid);
  const double step = (hi - lo) / kGrid;
  scan(std::max(lo, best.u_c - step), std::min(hi, best.u_c + step), 40);
  return best;
}

TwoSegmentFit fit_two_segment_at(const std::vector<double>& u, const std::vector<double>& v,
                                 double u_c) {
  const std::size_t n = std::min(u.size(), v.size());
  const auto below = static_cast<std::size_t>(
      std::count_if(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(n),
                    [&](double x) { return x < u_c; }));
  if (below < 2 || n - below < 2) return {};
  return to_fit(segment_lsq(u, v, u_c), u_c);
}

PowerLawTransition fit_power_law_transition(const std::vector<double>& i,
                                            const std::vector<double>& z, int bootstrap,
                                            std::uint64_t seed) {
  PowerLawTransition t;
  std::vector<double> u, v;
  for (std::size_t k = 0; k < std::min(i.size(), z.size()); ++k) {
    if (i[k] > 0.0 && z[k] > 0.0) {
      u.push_back(std::log(i[k]));
      v.push_back(std::log(z[k]));
    }
  }
  const TwoSegmentFit f = fit_two_segment(u, v);
  if (!f.ok) return t;
  t.ok = true;
  t.i_c = std::exp(f.u_c);
  t.a_lo = -f.slope_lo;
  t.a_hi = -f.slope_hi;
  t.z_c = std::exp(f.level);
  // Percentile bootstrap over (I, z) pairs: the breakpoint is a nonlinear
  // estimator, so its interval is read from resamples, not from a Gaussian.
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, u.size() - 1);
  std::vector<double> bi, blo, bhi, bu(u.size()), bv(v.size());
  for (int b = 0; b < bootstrap; ++b) {
    for (std::size_t k = 0; k < u.size(); ++k) {
      const std::size_t j = pick(rng);
      bu[k] = u[j];
      bv[k] = v[j];
    }
    const TwoSegmentFit g = fit_two_segment(bu, bv);
    if (!g.ok) continue;
    bi.push_back(std::exp(g.u_c));
    blo.push_back(-g.slope_lo);
    bhi.push_back(-g.slope_hi);
  }
  t.bootstrap_ok = bi.size();
  t.i_c_ci = percentile_interval(bi);
  t.a_lo_ci = percentile_interval(blo);
  t.a_hi_ci = percentile_interval(bhi);
  if (bi.size() >= 20) {
    std::vector<double> lbi(bi.size());
    for (std::size_t k = 0; k < bi.size(); ++k) lbi[k] = std::log(bi[k]);
    t.i_c_se = t.i_c * sample_sd(lbi);
    t.a_lo_se = sample_sd(blo);
    t.a_hi_se = sample_sd(bhi);
  } else {
    t.i_c_se = t.a_lo_se = t.a_hi_se = kNan;
  }
  t.i_c_samples = std::move(bi);
  return t;
}

}  // namespace dembench::validation
