#pragma once
// The fits behind the paper's checks: least squares (Eigen), weighted where
// the points carry uncertainties, with bootstrap intervals where the
// estimator is nonlinear (the breakpoint). fits.cpp: least squares, master
// curves, power laws, intervals, distinct levels; fits_segments.cpp: the
// two-segment fits; fits_origin.cpp: lines through the origin and beta.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace dembench::validation {

struct LsqResult {
  Eigen::VectorXd coef;
  Eigen::MatrixXd cov;   // s^2 (X^T X)^-1, s^2 = SSE / dof (zero when dof = 0)
  double sse = 0.0;
  long dof = 0;
};
// Solves min |X c - y|^2 (column-pivoted QR, so near-collinear designs stay stable).
LsqResult least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

// A smooth master curve y = sum_k c_k (ln x)^k: linear in ln x below 5
// points, quadratic below 10, cubic below 20, quartic from 20, and never of
// more terms than x has distinct levels (5 % in ln x). Its relative scatter
// is the RMS residual over the mean |y|, the collapse measure of Figs 2 and 4.
struct MasterCurve {
  Eigen::VectorXd coef;
  Eigen::MatrixXd cov;
  double rel_scatter = 0.0;
  double x_min = 0.0;
  double x_max = 0.0;
  std::size_t n = 0;
  [[nodiscard]] double operator()(double x) const;
  [[nodiscard]] double sigma(double x) const;  // standard error of the fitted value
  [[nodiscard]] bool covers(double x, double margin = 0.1) const;  // within the data range (log margin)
};
MasterCurve fit_master_curve(const std::vector<double>& x, const std::vector<double>& y);

// Continuous two-segment straight line in (u, v):
// v = level + slope_lo (u - u_c) for u < u_c, level + slope_hi (u - u_c) above.
// The breakpoint minimises the SSE (grid search with refinement), each side
// keeping at least min_side points.
struct TwoSegmentFit {
  bool ok = false;
  double u_c = 0.0;
  double level = 0.0;
  double slope_lo = 0.0;
  double slope_hi = 0.0;
  double sse = 0.0;
};
TwoSegmentFit fit_two_segment(const std::vector<double>& u, const std::vector<double>& v,
                              std::size_t min_side = 2);
// The same line with its break fixed at u_c (a linear least-squares problem);
// not ok when either side has fewer than two points.
TwoSegmentFit fit_two_segment_at(const std::vector<double>& u, const std::vector<double>& v,
                                 double u_c);

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  [[nodiscard]] bool contains(double x) const { return x >= lo && x <= hi; }
  [[nodiscard]] bool finite() const;  // both ends finite and lo <= hi
};
// The central `level` percentile interval of bootstrap samples (NaN when
// fewer than 20 samples: a percentile of fewer says little).
Interval percentile_interval(std::vector<double> samples, double level = 0.95);

// Distinct levels of a swept variable: sorted neighbours are one level when
// they agree within their combined uncertainty (sqrt(e_a^2 + e_b^2); errors
// may be empty or NaN) or within rel_tol in ln x, and a level's values agree
// with its first within their uncertainty or 2 rel_tol in ln x. Returns each level's geometric mean, ascending.
// Positive x only.
std::vector<double> distinct_levels(const std::vector<double>& x, const std::vector<double>& err,
                                    double rel_tol);
struct SideCounts {
  std::size_t below = 0, above = 0;
};
SideCounts count_sides(const std::vector<double>& levels, double at);

// z ~ I^-a with two exponents and a breakpoint I_c (Fig. 5a): a two-segment
// fit of ln z on ln I, with percentile bootstrap intervals (95 %) over pairs.
struct PowerLawTransition {
  bool ok = false;
  double i_c = 0.0;
  double a_lo = 0.0;     // exponent below I_c (z ~ I^-a_lo)
  double a_hi = 0.0;
  double z_c = 0.0;      // z at I_c
  Interval i_c_ci, a_lo_ci, a_hi_ci;
  double i_c_se = 0.0, a_lo_se = 0.0, a_hi_se = 0.0;  // bootstrap standard deviations
  std::size_t bootstrap_ok = 0;
  std::vector<double> i_c_samples;  // for quantities evaluated at I_c
};
PowerLawTransition fit_power_law_transition(const std::vector<double>& i,
                                            const std::vector<double>& z, int bootstrap = 1000,
                                            std::uint64_t seed = 12345);

// Weighted least squares, weights 1/sigma^2, when every sigma is finite and
// positive: the covariance is then scaled by max(1, chi2/dof) (the Birge
// ratio), so scatter beyond the stated errors widens the intervals and never
// narrows them. Otherwise ordinary least squares, errors from the scatter.
struct WeightedLsq {
  Eigen::VectorXd coef;
  Eigen::MatrixXd cov;
  double chi2 = 0.0;
  long dof = 0;
  [[nodiscard]] double chi2_red() const;
};
WeightedLsq weighted_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   const std::vector<double>& sigma);

// y = s x through the origin (weighted by y_err when given), with two tests
// of that form: the intercept of a free line y = a + b x, and the relative
// curvature c = q x_max / s of y = s x + q x^2 (the quadratic's departure
// from the line at the largest x). Errors are one standard error; NaN where
// the points do not determine them.
struct OriginFit {
  double slope = 0.0;
  double slope_err = 0.0;
  double r2 = 0.0;             // 1 - SSE / sum (y - mean y)^2, unweighted, for orientation
  double intercept = 0.0;      // of the free line y = a + b x
  double intercept_err = 0.0;
  double curvature = 0.0;
  double curvature_err = 0.0;
  double chi2_red = 0.0;       // of the line through the origin
  std::size_t n = 0;
};
OriginFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<double>& y_err = {});

// Eq. 9: vbar_s = (1/beta) X with X = z (rho - 1) I / (6 sqrt(rho)), a
// weighted line through the origin with effective variances y_err^2 +
// (slope x_err)^2 (both errors matter), and its curvature test.
struct BetaFit {
  bool ok = false;             // a positive slope was fitted
  double beta = 0.0;
  double beta_err = 0.0;
  Interval beta_ci{std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::quiet_NaN()};  // 95 %: 1/slope over the slope's interval
  OriginFit line;              // slope, curvature and chi2 of the weighted fit
  double rel_scatter = 0.0;
  std::size_t n = 0;
};
BetaFit fit_beta(const std::vector<double>& x, const std::vector<double>& vbar_s,
                 const std::vector<double>& x_err = {}, const std::vector<double>& y_err = {});

// Power law y = c x^n by least squares in logs (Fig. 3 inset).
struct PowerLawFit {
  bool ok = false;
  double exponent = 0.0;
  double exponent_err = 0.0;
  double prefactor = 0.0;
};
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace dembench::validation
