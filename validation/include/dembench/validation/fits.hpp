#pragma once
// The fits behind the paper's checks, all plain least squares (Eigen), with
// bootstrap intervals where the estimator is nonlinear (the breakpoint).
#include <cstdint>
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

// A smooth master curve y = c0 + c1 ln x + c2 (ln x)^2 (linear in ln x when
// there are fewer than 5 points). Its relative scatter is the RMS residual
// over the mean |y|, the collapse measure of Figs 2 and 4.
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

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  [[nodiscard]] bool contains(double x) const { return x >= lo && x <= hi; }
};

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

// y = s x through the origin, and the linear fit with an intercept to test it.
struct OriginFit {
  double slope = 0.0;
  double slope_err = 0.0;
  double r2 = 0.0;             // 1 - SSE / sum (y - mean y)^2
  double intercept = 0.0;      // of the free line y = a + b x
  double intercept_err = 0.0;
  std::size_t n = 0;
};
OriginFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y);

// Eq. 9: vbar_s = (1/beta) X with X = z (rho - 1) I / (6 sqrt(rho)).
struct BetaFit {
  bool ok = false;
  double beta = 0.0;
  double beta_err = 0.0;
  double rel_scatter = 0.0;
  std::size_t n = 0;
};
BetaFit fit_beta(const std::vector<double>& x, const std::vector<double>& vbar_s);

// Power law y = c x^n by least squares in logs (Fig. 3 inset).
struct PowerLawFit {
  bool ok = false;
  double exponent = 0.0;
  double exponent_err = 0.0;
  double prefactor = 0.0;
};
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace dembench::validation
