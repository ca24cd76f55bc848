#include "dembench/validation/fits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Dense>

namespace dembench::validation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNan;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1.0 - f) + v[k + 1] * f : v[k];
}

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double m = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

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
  const Eigen::Index order = m.n >= 5 ? 3 : 2;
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

TwoSegmentFit fit_two_segment(const std::vector<double>& u, const std::vector<double>& v,
                              std::size_t min_side) {
  TwoSegmentFit best;
  const std::size_t n = std::min(u.size(), v.size());
  min_side = std::max<std::size_t>(min_side, 2);
  if (n < 2 * min_side + 1) return best;
  std::vector<double> us(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(us.begin(), us.end());
  // Breakpoints strictly inside, so each side keeps min_side distinct points.
  const double lo = us[min_side - 1];
  const double hi = us[n - min_side];
  if (!(hi > lo)) return best;
  best.sse = std::numeric_limits<double>::infinity();
  const auto scan = [&](double a, double b, int steps) {
    for (int k = 0; k <= steps; ++k) {
      const double uc = a + (b - a) * static_cast<double>(k) / steps;
      const SegmentFit r = segment_lsq(u, v, uc);
      if (r.sse < best.sse) {
        best.ok = true;
        best.sse = r.sse;
        best.u_c = uc;
        best.level = r.coef(0);
        best.slope_lo = r.coef(1);
        best.slope_hi = r.coef(2);
      }
    }
  };
  constexpr int kGrid = 200;
  scan(lo, hi, kGrid);
  const double step = (hi - lo) / kGrid;
  scan(std::max(lo, best.u_c - step), std::min(hi, best.u_c + step), 40);
  return best;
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
  if (bi.size() >= 20) {
    t.i_c_ci = {quantile(bi, 0.025), quantile(bi, 0.975)};
    t.a_lo_ci = {quantile(blo, 0.025), quantile(blo, 0.975)};
    t.a_hi_ci = {quantile(bhi, 0.025), quantile(bhi, 0.975)};
    std::vector<double> lbi(bi.size());
    for (std::size_t k = 0; k < bi.size(); ++k) lbi[k] = std::log(bi[k]);
    t.i_c_se = t.i_c * sd(lbi);
    t.a_lo_se = sd(blo);
    t.a_hi_se = sd(bhi);
  } else {
    t.i_c_ci = {kNan, kNan};
    t.a_lo_ci = t.a_hi_ci = t.i_c_ci;
    t.i_c_se = t.a_lo_se = t.a_hi_se = kNan;
  }
  t.i_c_samples = std::move(bi);
  return t;
}

OriginFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y) {
  OriginFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.n = n;
  if (n < 2) {
    f.slope = f.slope_err = f.intercept = f.intercept_err = f.r2 = kNan;
    return f;
  }
  const auto en = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd a1(en, 1), a2(en, 2);
  Eigen::VectorXd b(en);
  double my = 0.0;
  for (Eigen::Index k = 0; k < en; ++k) {
    a1(k, 0) = x[static_cast<std::size_t>(k)];
    a2(k, 0) = 1.0;
    a2(k, 1) = x[static_cast<std::size_t>(k)];
    b(k) = y[static_cast<std::size_t>(k)];
    my += b(k);
  }
  my /= static_cast<double>(n);
  const LsqResult r1 = least_squares(a1, b);
  f.slope = r1.coef(0);
  f.slope_err = std::sqrt(r1.cov(0, 0));
  const double sst = (b.array() - my).square().sum();
  f.r2 = sst > 0.0 ? 1.0 - r1.sse / sst : kNan;
  const LsqResult r2 = least_squares(a2, b);
  f.intercept = r2.coef(0);
  f.intercept_err = r2.dof > 0 ? std::sqrt(r2.cov(0, 0)) : kNan;
  return f;
}

BetaFit fit_beta(const std::vector<double>& x, const std::vector<double>& vbar_s) {
  BetaFit f;
  std::vector<double> xs, ys;
  for (std::size_t k = 0; k < std::min(x.size(), vbar_s.size()); ++k) {
    if (std::isfinite(x[k]) && std::isfinite(vbar_s[k])) {
      xs.push_back(x[k]);
      ys.push_back(vbar_s[k]);
    }
  }
  f.n = xs.size();
  if (f.n < 2) return f;
  const OriginFit o = fit_through_origin(xs, ys);
  if (!(o.slope > 0.0)) return f;
  f.ok = true;
  f.beta = 1.0 / o.slope;
  f.beta_err = o.slope_err / (o.slope * o.slope);
  double sse = 0.0, mean_abs = 0.0;
  for (std::size_t k = 0; k < f.n; ++k) {
    const double r = ys[k] - o.slope * xs[k];
    sse += r * r;
    mean_abs += std::abs(ys[k]);
  }
  mean_abs /= static_cast<double>(f.n);
  f.rel_scatter = mean_abs > 0.0 ? std::sqrt(sse / static_cast<double>(f.n)) / mean_abs : kNan;
  return f;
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

}  // namespace dembench::validation
