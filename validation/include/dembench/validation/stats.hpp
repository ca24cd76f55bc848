#pragma once
// Time-series statistics for the extractor: correlated samples make the naive
// standard error far too small, so every mean here comes with a block-average
// error whose block size follows from the series' own correlation time.
#include <cstddef>
#include <vector>

namespace dembench::validation {

struct SeriesStats {
  double mean = 0.0;
  double std_error = 0.0;     // of the mean, from block averaging
  double std_dev = 0.0;       // of the samples
  double tau_int = 0.5;       // integrated correlation time, in samples (0.5 = uncorrelated)
  std::size_t block_size = 1;
  std::size_t blocks = 0;
  std::size_t samples = 0;
};

// Integrated autocorrelation time tau = 1/2 + sum_k rho(k), summed with Sokal's
// automatic window (stop at the first M >= c tau(M)), so noise in the tail of
// rho(k) does not swamp the estimate.
double integrated_correlation_time(const std::vector<double>& x, double window_c = 5.0);

// Mean and its error. The block size is 4 tau (rounded up), so block means are
// close to independent, but never so large that fewer than 4 blocks remain.
SeriesStats block_average(const std::vector<double>& x);

// Ordinary least squares y = a + b x, with standard errors from the residuals.
struct LineFit {
  double intercept = 0.0;
  double slope = 0.0;
  double intercept_err = 0.0;
  double slope_err = 0.0;
  double residual_sd = 0.0;
  std::size_t n = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// Number of leading blocks (out of `blocks` equal ones) whose mean differs from
// the mean of the last half by more than n_sigma times the spread of the
// last-half block means. Never more than half; 0 for series too short to split.
std::size_t leading_blocks_to_drop(const std::vector<double>& x, std::size_t blocks,
                                   double n_sigma);

double mean_of(const std::vector<double>& x);
double sample_sd(const std::vector<double>& x);

}  // namespace dembench::validation
