// Lines through the origin (Eq. 7 at fixed I, Eq. 9 for beta), weighted by
// the points' uncertainties, each with the tests of its form (fits.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "dembench/validation/fits.hpp"

namespace dembench::validation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kZ95 = 1.959963984540054;

Eigen::MatrixXd design(const std::vector<double>& x, bool intercept, bool square) {
  const auto n = static_cast<Eigen::Index>(x.size());
  const Eigen::Index cols = 1 + (intercept ? 1 : 0) + (square ? 1 : 0);
  Eigen::MatrixXd a(n, cols);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double v = x[static_cast<std::size_t>(k)];
    Eigen::Index c = 0;
    if (intercept) a(k, c++) = 1.0;
    a(k, c++) = v;
    if (square) a(k, c) = v * v;
  }
  return a;
}

double sqrt_or_nan(double v) { return std::isfinite(v) && v >= 0.0 ? std::sqrt(v) : kNan; }

// c = q x_max / s of y = s x + q x^2, with its delta-method error.
void curvature(const std::vector<double>& x, const Eigen::VectorXd& b,
               const std::vector<double>& sigma, OriginFit& f) {
  if (x.size() < 3) {
    f.curvature = f.curvature_err = kNan;
    return;
  }
  const WeightedLsq q = weighted_least_squares(design(x, false, true), b, sigma);
  double xmax = 0.0;
  for (double v : x) xmax = std::max(xmax, std::abs(v));
  const double s = q.coef(0), c2 = q.coef(1);
  f.curvature = c2 * xmax / s;
  // d c / d s = -c2 xmax / s^2, d c / d q = xmax / s.
  const double ds = -c2 * xmax / (s * s), dq = xmax / s;
  f.curvature_err =
      sqrt_or_nan(ds * ds * q.cov(0, 0) + dq * dq * q.cov(1, 1) + 2.0 * ds * dq * q.cov(0, 1));
}

}  // namespace

OriginFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& y_err) {
  OriginFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.n = n;
  if (n < 2) {
    f.slope = f.slope_err = f.intercept = f.intercept_err = f.r2 = kNan;
    f.curvature = f.curvature_err = f.chi2_red = kNan;
    return f;
  }
  const std::vector<double> xs(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
  const std::vector<double> sigma =
      y_err.size() >= n ? std::vector<double>(y_err.begin(), y_err.begin() + static_cast<std::ptrdiff_t>(n))
                        : std::vector<double>{};
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) b(static_cast<Eigen::Index>(k)) = y[k];
  const WeightedLsq line = weighted_least_squares(design(xs, false, false), b, sigma);
  f.slope = line.coef(0);
  f.slope_err = sqrt_or_nan(line.cov(0, 0));
  f.chi2_red = line.chi2_red();
  const double my = b.mean();
  double sse = 0.0, sst = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sse += std::pow(y[k] - f.slope * xs[k], 2);
    sst += std::pow(y[k] - my, 2);
  }
  f.r2 = sst > 0.0 ? 1.0 - sse / sst : kNan;
  const WeightedLsq free = weighted_least_squares(design(xs, true, false), b, sigma);
  f.intercept = free.coef(0);
  f.intercept_err = sqrt_or_nan(free.cov(0, 0));
  curvature(xs, b, sigma, f);
  return f;
}

BetaFit fit_beta(const std::vector<double>& x, const std::vector<double>& vbar_s,
                 const std::vector<double>& x_err, const std::vector<double>& y_err) {
  BetaFit f;
  std::vector<double> xs, ys, ex, ey;
  const bool weighted = !y_err.empty();
  for (std::size_t k = 0; k < std::min(x.size(), vbar_s.size()); ++k) {
    if (!std::isfinite(x[k]) || !std::isfinite(vbar_s[k])) continue;
    xs.push_back(x[k]);
    ys.push_back(vbar_s[k]);
    ex.push_back(k < x_err.size() && std::isfinite(x_err[k]) ? x_err[k] : 0.0);
    ey.push_back(k < y_err.size() && std::isfinite(y_err[k]) ? y_err[k] : 0.0);
  }
  f.n = xs.size();
  if (f.n < 2) return f;
  // Effective variance: X carries errors (z and I) as well as v̄_s; the
  // slope they are scaled by is the fit's own, so iterate to a fixed point.
  std::vector<double> sigma;
  OriginFit o = fit_through_origin(xs, ys, weighted ? ey : std::vector<double>{});
  for (int it = 0; it < 4 && weighted && std::isfinite(o.slope); ++it) {
    sigma.assign(f.n, 0.0);
    for (std::size_t k = 0; k < f.n; ++k) sigma[k] = std::hypot(ey[k], o.slope * ex[k]);
    o = fit_through_origin(xs, ys, sigma);
  }
  f.line = o;
  if (!(o.slope > 0.0)) return f;
  f.ok = true;
  f.beta = 1.0 / o.slope;
  f.beta_err = o.slope_err / (o.slope * o.slope);
  // 1/s is monotone, so the slope's interval maps onto beta's exactly; a
  // slope interval reaching zero leaves beta unbounded above.
  const double lo = o.slope - kZ95 * o.slope_err, hi = o.slope + kZ95 * o.slope_err;
  if (std::isfinite(lo) && std::isfinite(hi))
    f.beta_ci = {1.0 / hi, lo > 0.0 ? 1.0 / lo : std::numeric_limits<double>::infinity()};
  double sse = 0.0, mean_abs = 0.0;
  for (std::size_t k = 0; k < f.n; ++k) {
    sse += std::pow(ys[k] - o.slope * xs[k], 2);
    mean_abs += std::abs(ys[k]);
  }
  mean_abs /= static_cast<double>(f.n);
  f.rel_scatter = mean_abs > 0.0 ? std::sqrt(sse / static_cast<double>(f.n)) / mean_abs : kNan;
  return f;
}

}  // namespace dembench::validation
