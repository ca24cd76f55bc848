#include "dembench/validation/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dembench::validation {

double mean_of(const std::vector<double>& x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double sample_sd(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean_of(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double integrated_correlation_time(const std::vector<double>& x, double window_c) {
  const std::size_t n = x.size();
  if (n < 4) return 0.5;
  const double m = mean_of(x);
  double c0 = 0.0;
  for (double v : x) c0 += (v - m) * (v - m);
  c0 /= static_cast<double>(n);
  // A constant series (up to rounding) has no correlation to speak of; its
  // rounding noise must not be read as a long correlation time.
  if (!(c0 > 1e-24 * std::max(1.0, m * m))) return 0.5;
  double tau = 0.5;
  for (std::size_t k = 1; k < n / 2; ++k) {
    double ck = 0.0;
    for (std::size_t i = 0; i + k < n; ++i) ck += (x[i] - m) * (x[i + k] - m);
    ck /= static_cast<double>(n);
    tau += ck / c0;
    if (static_cast<double>(k) >= window_c * tau) break;
  }
  return std::max(tau, 0.5);
}

SeriesStats block_average(const std::vector<double>& x) {
  SeriesStats s;
  s.samples = x.size();
  if (x.empty()) {
    s.mean = s.std_error = s.std_dev = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  s.mean = mean_of(x);
  s.std_dev = sample_sd(x);
  s.tau_int = integrated_correlation_time(x);
  const std::size_t n = x.size();
  auto b = static_cast<std::size_t>(std::ceil(4.0 * s.tau_int));
  b = std::clamp<std::size_t>(b, 1, std::max<std::size_t>(1, n / 4));
  const std::size_t nb = n / b;
  s.block_size = b;
  s.blocks = nb;
  if (nb < 2) {
    // Too short to block: fall back on the correlation-time formula.
    s.std_error = s.std_dev * std::sqrt(2.0 * s.tau_int / static_cast<double>(n));
    return s;
  }
  // Blocks taken from the end, so a leading remainder (the least steady part)
  // is the one left out of the error estimate.
  std::vector<double> means(nb, 0.0);
  const std::size_t offset = n - nb * b;
  for (std::size_t k = 0; k < nb; ++k) {
    double acc = 0.0;
    for (std::size_t i = 0; i < b; ++i) acc += x[offset + k * b + i];
    means[k] = acc / static_cast<double>(b);
  }
  const double block_err = sample_sd(means) / std::sqrt(static_cast<double>(nb));
  // With few blocks their spread is itself noisy; the correlation-time
  // estimate guards against an accidentally tiny value.
  const double tau_err = s.std_dev * std::sqrt(2.0 * s.tau_int / static_cast<double>(n));
  s.std_error = nb >= 8 ? block_err : std::max(block_err, tau_err);
  return s;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.n = n;
  if (n < 2) {
    f.intercept = f.slope = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0)) {
    f.intercept = f.slope = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  if (n > 2) {
    double sse = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = y[i] - f.intercept - f.slope * x[i];
      sse += r * r;
    }
    const double s2 = sse / static_cast<double>(n - 2);
    f.residual_sd = std::sqrt(s2);
    f.slope_err = std::sqrt(s2 / sxx);
    f.intercept_err = std::sqrt(s2 * (1.0 / static_cast<double>(n) + mx * mx / sxx));
  }
  return f;
}

std::size_t leading_blocks_to_drop(const std::vector<double>& x, std::size_t blocks,
                                   double n_sigma) {
  if (blocks < 4 || x.size() < 2 * blocks) return 0;
  const std::size_t len = x.size() / blocks;
  std::vector<double> means(blocks, 0.0);
  for (std::size_t k = 0; k < blocks; ++k) {
    double acc = 0.0;
    for (std::size_t i = 0; i < len; ++i) acc += x[k * len + i];
    means[k] = acc / static_cast<double>(len);
  }
  const std::size_t half = blocks / 2;
  const std::vector<double> tail(means.begin() + static_cast<std::ptrdiff_t>(half), means.end());
  const double ref = mean_of(tail);
  // A leading block and the reference mean differ by noise of about
  // sd * sqrt(1 + 1/n_tail).
  const double sd = sample_sd(tail) * std::sqrt(1.0 + 1.0 / static_cast<double>(tail.size()));
  std::size_t drop = 0;
  while (drop < half && std::abs(means[drop] - ref) > n_sigma * sd) ++drop;
  return drop;
}

}  // namespace dembench::validation
