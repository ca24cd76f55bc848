// Least squares, master curves, power laws, percentile intervals and the
// distinct levels of a sweep (fits.hpp).
#include "dembench/validation/fits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

namespace dembench::validation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Linear interpolation between order statistics.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNan;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1.0 - f) + v[k + 1] * f : v[k];
}

}  // namespace

LsqResult least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  LsqResult r;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  r.coef = qr.solve(y);
  const Eigen::VectorXd res = y - x * r.coef;
  r.sse = res.squaredNorm();
  r.dof = static_cast<long>(x.rows() - x.cols());
  const double s2 = r.dof > 0 ? r.sse / static_cast<double>(r.dof) : 0.0;
  const Eigen::MatrixXd xtx = x.transpose() * x;
  // Full rank (the usual case): a Cholesky solve; otherwise the pseudo-inverse.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(xtx);
  if (qr.rank() == x.cols() && ldlt.info() == Eigen::Success && ldlt.isPositive())
    r.cov = s2 * ldlt.solve(Eigen::MatrixXd::Identity(x.cols(), x.cols()));
  else
    r.cov = s2 * xtx.completeOrthogonalDecomposition().pseudoInverse();
  return r;
}

double MasterCurve::operator()(double x) const {
  const double l = std::log(x);
  double y = 0.0, p = 1.0;
  for (Eigen::Index k = 0; k < coef.size(); ++k, p *= l) y += coef(k) * p;
  return y;
}

double MasterCurve::sigma(double x) const {
  const double l = std::log(x);
  Eigen::VectorXd b(coef.size());
  double p = 1.0;
  for (Eigen::Index k = 0; k < coef.size(); ++k, p *= l) b(k) = p;
  return std::sqrt(std::max(0.0, b.dot(cov * b)));
}

bool MasterCurve::covers(double x, double margin) const {
  return n > 0 && std::log(x) >= std::log(x_min) - margin && std::log(x) <= std::log(x_max) + margin;
}

double WeightedLsq::chi2_red() const {
  return dof > 0 ? chi2 / static_cast<double>(dof) : kNan;
}

WeightedLsq weighted_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   const std::vector<double>& sigma) {
  Eigen::MatrixXd xw = x;
  Eigen::VectorXd yw = y;
  // Weighted only when every point has a usable error: one zero error would
  // take all the weight, and dropping points silently would hide them.
  const bool usable = static_cast<Eigen::Index>(sigma.size()) >= x.rows() &&
                      std::all_of(sigma.begin(), sigma.begin() + x.rows(),
                                  [](double s) { return std::isfinite(s) && s > 0.0; });
  if (usable) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      const double w = 1.0 / sigma[static_cast<std::size_t>(i)];
      xw.row(i) *= w;
      yw(i) *= w;
    }
  }
  const LsqResult r = least_squares(xw, yw);
  WeightedLsq out;
  out.coef = r.coef;
  out.chi2 = r.sse;
  out.dof = r.dof;
  if (!usable) {
    // No errors to weigh by: ordinary least squares, errors from the scatter.
    out.cov = r.dof > 0 ? r.cov : Eigen::MatrixXd::Constant(x.cols(), x.cols(), kNan);
    return out;
  }
  // least_squares scales by s^2 = chi2/dof; undo that and apply the Birge ratio.
  const double s2 = r.dof > 0 ? r.sse / static_cast<double>(r.dof) : 0.0;
  if (s2 > 0.0) {
    out.cov = r.cov / s2 * std::max(1.0, s2);
  } else if (r.dof > 0) {
    // An exact fit: the stated errors alone.
    const Eigen::MatrixXd xtx = xw.transpose() * xw;
    out.cov = xtx.completeOrthogonalDecomposition().pseudoInverse();
  } else {
    out.cov = Eigen::MatrixXd::Constant(x.cols(), x.cols(), kNan);  // nothing left to judge by
  }
  return out;
}

MasterCurve fit_master_curve(const std::vector<double>& x, const std::vector<double>& y) {
  MasterCurve m;
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (x[i] > 0.0 && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  }
  m.n = xs.size();
  if (m.n < 3) {
    m.coef = Eigen::VectorXd::Zero(1);
    m.cov = Eigen::MatrixXd::Zero(1, 1);
    m.rel_scatter = kNan;
    return m;
  }
  m.x_min = *std::min_element(xs.begin(), xs.end());
  m.x_max = *std::max_element(xs.begin(), xs.end());
  // More terms with more points, so a curve with a saturation is followed
  // rather than misfit (a misfit counts as scatter for both variables alike
  // and hides which collapses better); never more terms than distinct x, so
  // the curve between clusters of x stays determined.
  const auto by_n = static_cast<Eigen::Index>(m.n >= 20 ? 5 : m.n >= 10 ? 4 : m.n >= 5 ? 3 : 2);
  const auto distinct = static_cast<Eigen::Index>(distinct_levels(xs, {}, 0.05).size());
  const Eigen::Index order = std::min(by_n, std::max<Eigen::Index>(2, distinct));
  const auto n = static_cast<Eigen::Index>(m.n);
  Eigen::MatrixXd a(n, order);
  Eigen::VectorXd b(n);
  double mean_abs = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double l = std::log(xs[static_cast<std::size_t>(i)]);
    double p = 1.0;
    for (Eigen::Index k = 0; k < order; ++k, p *= l) a(i, k) = p;
    b(i) = ys[static_cast<std::size_t>(i)];
    mean_abs += std::abs(b(i));
  }
  mean_abs /= static_cast<double>(n);
  const LsqResult r = least_squares(a, b);
  m.coef = r.coef;
  m.cov = r.cov;
  m.rel_scatter = mean_abs > 0.0 ? std::sqrt(r.sse / static_cast<double>(n)) / mean_abs : kNan;
  return m;
}

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  PowerLawFit f;
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) {
    if (x[k] > 0.0 && y[k] > 0.0) {
      lx.push_back(std::log(x[k]));
      ly.push_back(std::log(y[k]));
    }
  }
  if (lx.size() < 2) return f;
  const auto n = static_cast<Eigen::Index>(lx.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    a(k, 0) = 1.0;
    a(k, 1) = lx[static_cast<std::size_t>(k)];
    b(k) = ly[static_cast<std::size_t>(k)];
  }
  const LsqResult r = least_squares(a, b);
  f.ok = true;
  f.prefactor = std::exp(r.coef(0));
  f.exponent = r.coef(1);
  f.exponent_err = r.dof > 0 ? std::sqrt(r.cov(1, 1)) : kNan;
  return f;
}

bool Interval::finite() const { return std::isfinite(lo) && std::isfinite(hi) && lo <= hi; }

Interval percentile_interval(std::vector<double> samples, double level) {
  std::erase_if(samples, [](double v) { return !std::isfinite(v); });
  if (samples.size() < 20) return {kNan, kNan};
  const double tail = 0.5 * (1.0 - level);
  return {quantile(samples, tail), quantile(std::move(samples), 1.0 - tail)};
}

std::vector<double> distinct_levels(const std::vector<double>& x, const std::vector<double>& err,
                                    double rel_tol) {
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0.0) || !std::isfinite(x[i])) continue;
    const double e = i < err.size() && std::isfinite(err[i]) ? err[i] : 0.0;
    pts.emplace_back(x[i], e);
  }
  std::sort(pts.begin(), pts.end());
  std::vector<double> levels;
  std::size_t first = 0;
  double log_sum = 0.0;
  // Neighbours join a group when they agree; the group's first value caps
  // its width (twice the tolerance, or the errors), so a dense sweep cannot
  // chain into one level.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > first) {
      const auto& [v, e] = pts[i];
      const auto& [vp, ep] = pts[i - 1];
      const bool agree = std::abs(std::log(v / vp)) <= rel_tol || std::abs(v - vp) <= std::hypot(e, ep);
      const auto& [v0, e0] = pts[first];
      const bool near_first = std::log(v / v0) <= 2.0 * rel_tol || std::abs(v - v0) <= std::hypot(e, e0);
      if (!agree || !near_first) {
        levels.push_back(std::exp(log_sum / static_cast<double>(i - first)));
        first = i;
        log_sum = 0.0;
      }
    }
    log_sum += std::log(pts[i].first);
  }
  if (!pts.empty()) levels.push_back(std::exp(log_sum / static_cast<double>(pts.size() - first)));
  return levels;
}

SideCounts count_sides(const std::vector<double>& levels, double at) {
  SideCounts c;
  for (double v : levels) {
    if (v < at) ++c.below;
    else if (v > at) ++c.above;
  }
  return c;
}

}  // namespace dembench::validation
