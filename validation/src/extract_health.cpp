// Run health (docs/design.md, "Run health"): a run is judged only when it
// held its set boundary and stopped drifting over the window. The
// tolerances are options with stated defaults, fixed before any run.
#include <cmath>

#include <fmt/format.h>

#include "dembench/validation/stats.hpp"
#include "extract_internal.hpp"

namespace dembench::validation::detail {
namespace {

void judge_pressure(RunHealth& h, const char* wall, double measured, double expected) {
  const double rel = measured / expected - 1.0;
  if (std::abs(rel) <= h.pressure_tolerance) return;
  h.reasons.push_back(fmt::format(
      "The {} wall carries {:.4g} Pa against the {:.4g} Pa expected ({:+.1f} %, tolerance ±{:.0f} %).",
      wall, measured, expected, 100.0 * rel, 100.0 * h.pressure_tolerance));
}

}  // namespace

RunHealth judge_health(const Observables& o, const FrameSeries& fs, const WallSeries& ws,
                       double weight_per_area, const ExtractOptions& opt) {
  RunHealth h;
  h.pressure_tolerance = opt.health_pressure_tolerance;
  h.gap_drift_max = opt.health_gap_drift_max;
  const RunInfo& r = o.run;
  if (ws.time.size() < 3) {
    h.reasons.push_back("The window has fewer than 3 wall samples: health cannot be judged.");
    return h;
  }
  if (!(r.pressure_setpoint > 0.0) || !std::isfinite(weight_per_area)) {
    h.reasons.push_back("The set pressure or the gravitational load is unknown: health cannot be judged.");
    return h;
  }
  h.judged = true;
  h.top_measured = mean_of(ws.p_top);
  h.bottom_measured = mean_of(ws.p_bottom);
  // Constant volume: the top wall's pressure is measured, not set; the
  // bottom must still carry it plus the weight.
  h.top_expected = r.constant_volume ? kNaN : r.pressure_setpoint;
  h.bottom_expected = (r.constant_volume ? h.top_measured : r.pressure_setpoint) + weight_per_area;
  if (!r.constant_volume) judge_pressure(h, "top", h.top_measured, h.top_expected);
  judge_pressure(h, "bottom", h.bottom_measured, h.bottom_expected);
  const std::size_t load_reasons = h.reasons.size();

  // A gap (or, at constant volume, a pressure) still trending over the
  // window means the bed has not reached its steady state.
  const Drift drift = r.constant_volume ? relative_drift(ws.time, ws.p_mean)
                                        : relative_drift(fs.time, fs.gap());
  h.gap_drift = drift.value;
  h.gap_drift_err = drift.error;
  const double bound = r.constant_volume ? h.pressure_tolerance : h.gap_drift_max;
  if (!std::isfinite(drift.value)) {
    h.reasons.push_back("The window is too short to measure the drift of the gap.");
  } else if (std::abs(drift.value) > bound) {
    h.reasons.push_back(fmt::format("The {} drifts by {:+.2f} % over the window (bound ±{:.1f} %).",
                                    r.constant_volume ? "pressure" : "gap", 100.0 * drift.value,
                                    100.0 * bound));
  }
  const SteadyWindow& w = o.window;
  if (w.test_blocks > 0 && 2 * w.dropped_blocks >= w.test_blocks)
    h.reasons.push_back(fmt::format(
        "The stationarity test dropped {} of {} blocks: the run is still changing at mid-window.",
        w.dropped_blocks, w.test_blocks));
  h.healthy = h.reasons.empty();
  // Still changing: whatever the walls carried, a longer pre-shear may let
  // it settle. A steady run that misses its loads is not settling.
  h.settling = h.reasons.size() > load_reasons;
  return h;
}

}  // namespace dembench::validation::detail
