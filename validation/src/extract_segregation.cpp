// Segregation velocity relative to the bed (docs/design.md, "Segregation
// velocity"): each intruder's height is scaled by the instantaneous gap,
//   s = (y - y_b) / (y_t - y_b) * mean gap,
// so a bed that swells or compacts uniformly leaves s unchanged and adds
// nothing to v_s. Only frames with the intruder in the central region count.
#include <algorithm>
#include <cmath>

#include "dembench/validation/stats.hpp"
#include "extract_internal.hpp"

namespace dembench::validation::detail {
namespace {

constexpr std::size_t kTimeBlocks = 5;

struct Track {
  std::vector<double> t, s;  // times and scaled heights in the central region
};

std::vector<Track> scaled_tracks(const FrameContext& c, const FrameSeries& fs) {
  const double gap = mean_of(fs.gap());
  const double exclusion = c.opt.wall_exclusion_d * c.d;
  std::vector<Track> tracks(c.groups.intruder.size());
  const std::size_t ni = c.groups.intruder.size();
  for (std::size_t k = 0; k < fs.time.size(); ++k) {
    const double yb = fs.bottom[k], yt = fs.top[k];
    for (std::size_t j = 0; j < ni; ++j) {
      const double y = fs.intruder_y[k * ni + j];
      if (y < yb + exclusion || y > yt - exclusion) continue;
      tracks[j].t.push_back(fs.time[k]);
      tracks[j].s.push_back((y - yb) / (yt - yb) * gap);
    }
  }
  return tracks;
}

struct Speed {
  double v = kNaN, err2 = kNaN;
};

// Sinking speed -ds/dt of one track; residuals of a drifting intruder are
// correlated, so the OLS error is inflated by sqrt(2 tau).
Speed fitted_speed(const std::vector<double>& t, const std::vector<double>& s) {
  if (t.size() < 3) return {};
  const LineFit lf = fit_line(t, s);
  std::vector<double> res(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) res[k] = s[k] - lf.intercept - lf.slope * t[k];
  const double tau = integrated_correlation_time(res);
  return {-lf.slope, lf.slope_err * lf.slope_err * 2.0 * tau};
}

// The mean over intruders of the speed within each of kTimeBlocks equal
// spans of the window: the spread of these block means is the error that
// slow, window-long fluctuations of the bed give v_s.
std::vector<double> block_means(const std::vector<Track>& tracks, double t0, double t1) {
  std::vector<double> out;
  const double span = (t1 - t0) / static_cast<double>(kTimeBlocks);
  for (std::size_t b = 0; b < kTimeBlocks; ++b) {
    const double lo = t0 + span * static_cast<double>(b), hi = lo + span;
    std::vector<double> v;
    for (const Track& tr : tracks) {
      std::vector<double> bt, bs;
      for (std::size_t k = 0; k < tr.t.size(); ++k)
        if (tr.t[k] >= lo && (tr.t[k] < hi || b + 1 == kTimeBlocks)) {
          bt.push_back(tr.t[k]);
          bs.push_back(tr.s[k]);
        }
      const Speed sp = fitted_speed(bt, bs);
      if (std::isfinite(sp.v)) v.push_back(sp.v);
    }
    if (!v.empty()) out.push_back(mean_of(v));
  }
  return out;
}

}  // namespace

void add_segregation(const FrameContext& c, const FrameSeries& fs, Observables& o) {
  if (c.groups.intruder.empty() || fs.time.size() < 3) return;
  const std::vector<Track> tracks = scaled_tracks(c, fs);
  std::vector<double> speeds, err2;
  for (const Track& tr : tracks) {
    const Speed sp = fitted_speed(tr.t, tr.s);
    if (!std::isfinite(sp.v)) continue;
    speeds.push_back(sp.v);
    err2.push_back(sp.err2);
  }
  if (speeds.empty()) return;
  Measurement m;
  m.unit = "m/s";
  m.value = mean_of(speeds);
  m.spread = sample_sd(speeds);
  m.samples = static_cast<long long>(speeds.size());
  const double ns = static_cast<double>(speeds.size());
  const double fit_err = std::sqrt(mean_of(err2) / ns);
  const double sem = speeds.size() > 1 ? m.spread / std::sqrt(ns) : 0.0;
  const std::vector<double> blocks = block_means(tracks, fs.time.front(), fs.time.back());
  const double block_err = blocks.size() >= 3
      ? sample_sd(blocks) / std::sqrt(static_cast<double>(blocks.size())) : 0.0;
  m.blocks = static_cast<long long>(blocks.size());
  // The spread over intruders includes each fit's noise and, with few
  // intruders, may come out small by chance: the largest of the three
  // estimates is the one stated.
  m.uncertainty = std::max({sem, block_err, fit_err});
  m.method = "bed frame; max of intruder spread, time blocks, fit";
  o.values[obs::segregation_velocity] = m;
  const double g = o.run.g;
  if (g > 0.0) {
    const double scale = std::sqrt(g * c.d);
    // Built field by field rather than copied and relabelled: GCC 12 at -O3
    // warns falsely (-Wrestrict, bug 105329) on overwriting the copy's unit.
    Measurement md;
    md.unit = "1";
    md.method = m.method;
    md.value = m.value / scale;
    md.uncertainty = m.uncertainty / scale;
    md.spread = m.spread / scale;
    md.samples = m.samples;
    md.blocks = m.blocks;
    o.values[obs::segregation_velocity_dimless] = md;
  }
}

}  // namespace dembench::validation::detail
