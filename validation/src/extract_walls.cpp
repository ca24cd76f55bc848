// Wall series, series statistics and trends shared by the extractor's parts.
#include <cmath>
#include <numbers>

#include "dembench/validation/stats.hpp"
#include "extract_internal.hpp"

namespace dembench::validation::detail {

WallSeries wall_series(const Trajectory& t, double area, double from, double to) {
  WallSeries w;
  for (const auto& s : t.walls) {
    if (s.time < from || s.time > to) continue;
    w.time.push_back(s.time);
    w.p_top.push_back(std::abs(s.top_force.y()) / area);
    w.p_bottom.push_back(std::abs(s.bottom_force.y()) / area);
    w.p_mean.push_back(0.5 * (w.p_top.back() + w.p_bottom.back()));
    w.tau_top.push_back(std::abs(s.top_force.x()) / area);
    w.tau_bottom.push_back(std::abs(s.bottom_force.x()) / area);
    w.tau_mean.push_back(0.5 * (w.tau_top.back() + w.tau_bottom.back()));
  }
  return w;
}

Measurement from_series(const std::vector<double>& x, double sample_interval,
                        const std::string& unit) {
  const SeriesStats s = block_average(x);
  Measurement m;
  m.value = s.mean;
  m.uncertainty = s.std_error;
  m.unit = unit;
  m.method = "block average";
  m.tau_int = s.tau_int;
  m.tau_int_seconds = s.tau_int * sample_interval;
  m.block_size = static_cast<long long>(s.block_size);
  m.blocks = static_cast<long long>(s.blocks);
  m.samples = static_cast<long long>(s.samples);
  return m;
}

double interval_of(const std::vector<double>& times) {
  if (times.size() < 2) return kNaN;
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

Drift relative_drift(const std::vector<double>& t, const std::vector<double>& y) {
  Drift d;
  if (t.size() < 3 || t.size() != y.size()) return d;
  const LineFit lf = fit_line(t, y);
  const double mean = mean_of(y);
  if (!(std::abs(mean) > 0.0)) return d;
  // Residuals of a fluctuating series are correlated: inflate the OLS error
  // by sqrt(2 tau) of the residuals, as for the intruder fits.
  std::vector<double> res(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) res[k] = y[k] - lf.intercept - lf.slope * t[k];
  const double tau = integrated_correlation_time(res);
  const double span = t.back() - t.front();
  d.value = lf.slope * span / mean;
  d.error = lf.slope_err * std::sqrt(2.0 * tau) * span / std::abs(mean);
  return d;
}

double gravitational_load(const Trajectory& t, const Groups& g, const RunInfo& info) {
  const auto mass = [&](std::size_t i) {
    const double r = t.particles.radius[i];
    return t.particles.density[i] * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  };
  double w = 0.0;
  for (auto i : g.intruder) w += mass(i) * info.intruder_gravity;
  for (auto i : g.bed) w += mass(i) * info.bed_gravity;
  return w;
}

}  // namespace dembench::validation::detail
