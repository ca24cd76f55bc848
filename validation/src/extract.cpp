// The extractor core (SPEC §7). Reads only the in-memory common trajectory.
#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/validation/geometry.hpp"
#include "dembench/validation/observables.hpp"
#include "dembench/validation/stats.hpp"

namespace dembench::validation {
namespace {

struct Groups {
  std::vector<std::size_t> bed, intruder, bottom, top;
};

Groups group_particles(const ParticleTable& p) {
  Groups g;
  for (std::size_t i = 0; i < p.size(); ++i) {
    switch (p.kind[i]) {
      case ParticleKind::bed: g.bed.push_back(i); break;
      case ParticleKind::intruder: g.intruder.push_back(i); break;
      case ParticleKind::wall_bottom: g.bottom.push_back(i); break;
      case ParticleKind::wall_top: g.top.push_back(i); break;
    }
  }
  return g;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Wall surfaces of one frame. The median of the wall spheres' inner extents
// is the monolayer's surface: fins (a minority of the wall spheres) stick out
// by one diameter and must not shift it.
struct Surfaces {
  double bottom = kNaN;
  double top = kNaN;
};

class SurfaceFinder {
 public:
  SurfaceFinder(const Trajectory& t, const Groups& g) : t_(t), g_(g) {}
  Surfaces operator()(const Frame& f) const {
    Surfaces s;
    const auto& r = t_.particles.radius;
    if (!g_.bottom.empty()) {
      std::vector<double> v;
      v.reserve(g_.bottom.size());
      for (auto i : g_.bottom) v.push_back(f.position[i].y() + r[i]);
      s.bottom = median(std::move(v));
    } else {
      s.bottom = t_.box.y_min;
    }
    if (!g_.top.empty()) {
      std::vector<double> v;
      v.reserve(g_.top.size());
      for (auto i : g_.top) v.push_back(f.position[i].y() - r[i]);
      s.top = median(std::move(v));
    } else {
      // No top wall spheres: follow the top wall's recorded motion.
      s.top = t_.box.y_max + top_shift(f.time);
    }
    return s;
  }

 private:
  double top_shift(double time) const {
    if (t_.walls.empty()) return 0.0;
    const auto it = std::lower_bound(t_.walls.begin(), t_.walls.end(), time,
                                     [](const WallSample& w, double v) { return w.time < v; });
    const auto& w = it == t_.walls.end() ? t_.walls.back() : *it;
    return w.top_position.y() - t_.walls.front().top_position.y();
  }
  const Trajectory& t_;
  const Groups& g_;
};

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

// Relative errors add in quadrature (first order; correlations neglected,
// which overestimates the error of a ratio of positively correlated means).
Measurement propagated(double value, double rel2, const std::string& unit) {
  Measurement m;
  m.value = value;
  m.uncertainty = std::abs(value) * std::sqrt(rel2);
  m.unit = unit;
  m.method = "propagated";
  return m;
}

double rel2(const Measurement& m, double power = 1.0) {
  if (!(m.value != 0.0)) return 0.0;
  const double r = power * m.uncertainty / m.value;
  return r * r;
}

double interval_of(const std::vector<double>& times) {
  if (times.size() < 2) return kNaN;
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

// Slope of bin-mean v_x against the bin's mean particle height, over bins
// [lo, hi). The mean height rather than the bin centre, so that a linear
// profile is recovered exactly however the particles sit in their bins.
struct Bins {
  std::vector<double> sum_v, sum_y;
  std::vector<long long> count;
};

double profile_slope(const Bins& b, std::size_t lo, std::size_t hi) {
  std::vector<double> xs, ys;
  for (std::size_t k = lo; k < hi; ++k) {
    if (b.count[k] == 0) continue;
    const auto c = static_cast<double>(b.count[k]);
    xs.push_back(b.sum_y[k] / c);
    ys.push_back(b.sum_v[k] / c);
  }
  if (xs.size() < 3) return kNaN;
  return fit_line(xs, ys).slope;
}

struct FrameSeries {
  std::vector<double> time, shear_rate, shear_rate_local, phi, z, intruder_clearance;
};

}  // namespace

Observables extract(const Trajectory& t, const RunInfo& info, const ExtractOptions& opt) {
  const std::string label = info.source.empty() ? std::string("the trajectory") : info.source;
  if (t.frames.empty()) throw Error(fmt::format("{} has no frames: nothing to extract.", label));
  const std::size_t n = t.particles.size();
  for (const auto& f : t.frames) {
    if (f.position.size() != n || f.velocity.size() != n)
      throw SchemaError(fmt::format(
          "{}: frame at t = {} has {} positions and {} velocities for {} particles.", label, f.time,
          f.position.size(), f.velocity.size(), n));
  }
  if (t.particles.kind.size() != n || t.particles.radius.size() != n)
    throw SchemaError(fmt::format("{}: /particles arrays differ in length.", label));
  // A run written without contacts may still carry one empty list per frame;
  // that means "not recorded", not z = 0.
  const bool have_contacts =
      std::any_of(t.contacts.begin(), t.contacts.end(), [](const ContactList& c) { return c.size() > 0; });
  if (have_contacts && t.contacts.size() != t.frames.size())
    throw SchemaError(fmt::format("{}: {} contact lists for {} frames.", label, t.contacts.size(),
                                  t.frames.size()));

  Observables o;
  o.run = info;
  const Groups g = group_particles(t.particles);
  if (g.bed.empty()) throw Error(fmt::format("{} has no bed particles.", label));
  o.run.n_total = static_cast<long long>(n);
  o.run.n_bed = static_cast<long long>(g.bed.size());
  o.run.n_intruder = static_cast<long long>(g.intruder.size());
  o.run.n_wall = static_cast<long long>(g.bottom.size() + g.top.size());

  const auto mean_over = [&](const std::vector<std::size_t>& idx, const std::vector<double>& v) {
    double s = 0.0;
    for (auto i : idx) s += v[i];
    return idx.empty() ? kNaN : s / static_cast<double>(idx.size());
  };
  double d = info.diameter;
  if (!(d > 0.0)) d = 2.0 * mean_over(g.bed, t.particles.radius);
  o.run.diameter = d;
  if (!(o.run.rho_light > 0.0)) o.run.rho_light = mean_over(g.bed, t.particles.density);
  if (!(o.run.rho_heavy > 0.0)) o.run.rho_heavy = mean_over(g.intruder, t.particles.density);
  double lx = info.lx > 0.0 ? info.lx : t.box.lx;
  double lz = info.lz > 0.0 ? info.lz : t.box.lz;
  o.run.lx = lx;
  o.run.lz = lz;
  if (!(lx > 0.0 && lz > 0.0))
    throw Error(fmt::format("{}: the box size Lx, Lz is not positive.", label));
  const double area = lx * lz;
  if (!(o.run.steps > 0)) o.run.steps = t.timing.steps;
  if (!std::isfinite(o.run.loop_seconds)) o.run.loop_seconds = t.timing.loop_seconds;
  if (!(o.run.dt > 0.0) && t.timing.dt > 0.0) o.run.dt = t.timing.dt;

  // --- Steady window: case stages, then the end conditions.
  SteadyWindow& win = o.window;
  win.stage_start = opt.t_start ? *opt.t_start : info.preshear_time;
  win.end_reason = "end of trajectory";
  const SurfaceFinder surfaces(t, g);
  const double exclusion = opt.wall_exclusion_d * d;
  const double stop_distance = opt.stop_intruder_distance_d * d;

  // Per-frame quantities over every production frame; the stationarity test
  // then trims the front.
  FrameSeries fs;
  std::vector<double> xs, rs;
  std::vector<int> contacts_of(n, 0);
  for (std::size_t fi = 0; fi < t.frames.size(); ++fi) {
    const Frame& f = t.frames[fi];
    if (f.time < win.stage_start) continue;
    if (opt.t_end && f.time > *opt.t_end) {
      win.end_reason = "requested";
      break;
    }
    const Surfaces s = surfaces(f);
    double clearance = kNaN;
    for (auto i : g.intruder) {
      const double c = f.position[i].y() - t.particles.radius[i] - s.bottom;
      clearance = std::isnan(clearance) ? c : std::min(clearance, c);
    }
    if (!fs.time.empty() && std::isfinite(clearance) && clearance < stop_distance) {
      win.end_reason = "intruder near bottom wall";
      break;
    }
    const double a = s.bottom + exclusion;
    const double b = s.top - exclusion;
    if (!(b - a > d))
      throw Error(fmt::format(
          "{}: at t = {} s the central region (walls at y = {} and {} m, minus {} d each) is "
          "thinner than one diameter.",
          label, f.time, s.bottom, s.top, opt.wall_exclusion_d));

    // Velocity profile of the bed particles.
    const auto nb = static_cast<std::size_t>(
        std::max(3.0, std::floor((b - a) / (opt.bin_width_d * d))));
    const double w = (b - a) / static_cast<double>(nb);
    Bins bins{std::vector<double>(nb, 0.0), std::vector<double>(nb, 0.0),
              std::vector<long long>(nb, 0)};
    for (auto i : g.bed) {
      const double y = f.position[i].y();
      if (y < a || y >= b) continue;
      const auto k = std::min(nb - 1, static_cast<std::size_t>((y - a) / w));
      bins.sum_v[k] += f.velocity[i].x();
      bins.sum_y[k] += y;
      ++bins.count[k];
    }
    fs.time.push_back(f.time);
    fs.shear_rate.push_back(profile_slope(bins, 0, nb));
    fs.intruder_clearance.push_back(clearance);

    if (info.full_gravity && !g.intruder.empty()) {
      // The profile around the intruders' mean depth: full gravity localises
      // the shear, so the global slope is not what the intruders feel.
      double yi = 0.0;
      for (auto i : g.intruder) yi += f.position[i].y();
      yi /= static_cast<double>(g.intruder.size());
      const double half = opt.local_half_width_d * d;
      const double kc = (yi - a) / w;
      const double hk = std::max(1.5, half / w);
      const auto lo = static_cast<std::size_t>(std::clamp(std::floor(kc - hk + 0.5), 0.0,
                                                          static_cast<double>(nb) - 3.0));
      const auto hi = std::clamp<std::size_t>(
          static_cast<std::size_t>(std::max(0.0, std::ceil(kc + hk - 0.5))), lo + 3, nb);
      fs.shear_rate_local.push_back(profile_slope(bins, lo, hi));
    }

    // Packing fraction over every sphere (walls' fins included where they
    // reach in): the slab volume is exact.
    xs.clear();
    rs.clear();
    for (std::size_t i = 0; i < n; ++i) {
      xs.push_back(f.position[i].y());
      rs.push_back(t.particles.radius[i]);
    }
    fs.phi.push_back(slab_packing_fraction(xs, rs, a, b, lx, lz));

    if (have_contacts) {
      const ContactList& cl = t.contacts[fi];
      std::fill(contacts_of.begin(), contacts_of.end(), 0);
      for (std::size_t c = 0; c < cl.size(); ++c) {
        if (!(cl.overlap[c] > 0.0)) continue;
        const auto p = cl.pair[c];
        if (p[0] < 0 || p[1] < 0 || static_cast<std::size_t>(p[0]) >= n ||
            static_cast<std::size_t>(p[1]) >= n)
          throw SchemaError(fmt::format("{}: contact {} of frame {} names particle {} or {}, "
                                        "outside 0..{}.",
                                        label, c, fi, p[0], p[1], n - 1));
        ++contacts_of[static_cast<std::size_t>(p[0])];
        ++contacts_of[static_cast<std::size_t>(p[1])];
      }
      long long nb_in = 0, nc = 0;
      for (auto i : g.bed) {
        const double y = f.position[i].y();
        if (y < a || y >= b) continue;
        ++nb_in;
        nc += contacts_of[i];
      }
      fs.z.push_back(nb_in > 0 ? static_cast<double>(nc) / static_cast<double>(nb_in) : kNaN);
    }
  }
  if (fs.time.size() < 2)
    throw Error(fmt::format(
        "{}: only {} frame(s) after the pre-shear stage (t >= {} s); the steady window needs "
        "at least 2.",
        label, fs.time.size(), win.stage_start));

  // Wall series over the production window.
  std::vector<double> wt, p_top, p_bot, p_mean, t_top, t_bot, t_mean;
  const double t_last = fs.time.back();
  const auto collect_walls = [&](double from) {
    wt.clear(), p_top.clear(), p_bot.clear(), p_mean.clear();
    t_top.clear(), t_bot.clear(), t_mean.clear();
    for (const auto& ws : t.walls) {
      if (ws.time < from || ws.time > t_last) continue;
      wt.push_back(ws.time);
      p_top.push_back(std::abs(ws.top_force.y()) / area);
      p_bot.push_back(std::abs(ws.bottom_force.y()) / area);
      p_mean.push_back(0.5 * (p_top.back() + p_bot.back()));
      t_top.push_back(std::abs(ws.top_force.x()) / area);
      t_bot.push_back(std::abs(ws.bottom_force.x()) / area);
      t_mean.push_back(0.5 * (t_top.back() + t_bot.back()));
    }
  };
  collect_walls(win.stage_start);

  // --- Stationarity: drop leading blocks of the front where any of the
  // main series still drifts.
  double t_start = fs.time.front();
  if (opt.stationarity_test) {
    const auto k = static_cast<std::size_t>(std::max(4LL, opt.stationarity_blocks));
    win.test_blocks = static_cast<long long>(k);
    const auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    const auto cut_time = [&](const std::vector<double>& v, const std::vector<double>& times) {
      if (v.empty() || !finite(v)) return std::pair<double, std::size_t>{times.front(), 0};
      const std::size_t drop = leading_blocks_to_drop(v, k, opt.stationarity_sigma);
      const std::size_t len = v.size() / k;
      return std::pair<double, std::size_t>{times[std::min(v.size() - 1, drop * len)], drop};
    };
    std::size_t dropped = 0;
    for (const auto* v : {&fs.shear_rate, &fs.phi}) {
      const auto [tc, dr] = cut_time(*v, fs.time);
      if (tc > t_start) t_start = tc;
      dropped = std::max(dropped, dr);
    }
    if (!wt.empty()) {
      const auto [tc, dr] = cut_time(p_mean, wt);
      if (tc > t_start) t_start = tc;
      dropped = std::max(dropped, dr);
    }
    win.dropped_blocks = static_cast<long long>(dropped);
  }
  win.t_start = t_start;
  win.t_end = t_last;
  {
    const auto first = std::lower_bound(fs.time.begin(), fs.time.end(), t_start) - fs.time.begin();
    const auto trim = [first](std::vector<double>& v) {
      if (!v.empty()) v.erase(v.begin(), v.begin() + first);
    };
    for (auto* v : {&fs.shear_rate, &fs.shear_rate_local, &fs.phi, &fs.z,
                    &fs.intruder_clearance, &fs.time})
      trim(*v);
  }
  collect_walls(t_start);
  win.frames = static_cast<long long>(fs.time.size());
  win.wall_samples = static_cast<long long>(wt.size());

  const double dt_frames = interval_of(fs.time);
  const double dt_walls = interval_of(wt);
  auto& V = o.values;
  const auto keep_finite = [](std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    return v;
  };
  V[obs::shear_rate] = from_series(keep_finite(fs.shear_rate), dt_frames, "1/s");
  if (!fs.shear_rate_local.empty())
    V[obs::shear_rate_local] = from_series(keep_finite(fs.shear_rate_local), dt_frames, "1/s");
  V[obs::packing_fraction] = from_series(fs.phi, dt_frames, "1");
  if (have_contacts) V[obs::coordination_number] = from_series(keep_finite(fs.z), dt_frames, "1");

  if (!wt.empty()) {
    V[obs::pressure] = from_series(p_mean, dt_walls, "Pa");
    V[obs::pressure_top] = from_series(p_top, dt_walls, "Pa");
    V[obs::pressure_bottom] = from_series(p_bot, dt_walls, "Pa");
    V[obs::shear_stress] = from_series(t_mean, dt_walls, "Pa");
    V[obs::shear_stress_top] = from_series(t_top, dt_walls, "Pa");
    V[obs::shear_stress_bottom] = from_series(t_bot, dt_walls, "Pa");
    const auto& P = V[obs::pressure];
    const auto& tau = V[obs::shear_stress];
    V[obs::mu_eff] = propagated(tau.value / P.value, rel2(tau) + rel2(P), "1");
  }

  // Inertia number with the shear rate the intruders see.
  const Measurement& gd = (info.full_gravity && V.count(obs::shear_rate_local))
                              ? V[obs::shear_rate_local]
                              : V[obs::shear_rate];
  const double rho_l = o.run.rho_light;
  if (V.count(obs::pressure) && V[obs::pressure].value > 0.0 && rho_l > 0.0) {
    const auto& P = V[obs::pressure];
    V[obs::inertia_number] = propagated(gd.value * d * std::sqrt(rho_l / P.value),
                                        rel2(gd) + rel2(P, 0.5), "1");
  }
  const double g_acc = o.run.g;
  if (g_acc > 0.0) V[obs::shear_rate_dimless] = propagated(gd.value * std::sqrt(d / g_acc), rel2(gd), "1");

  // Segregation velocity: one straight-line fit of y(t) per intruder.
  if (!g.intruder.empty()) {
    std::vector<double> speeds, speed_err2;
    std::vector<double> ty, yy;
    for (auto i : g.intruder) {
      ty.clear();
      yy.clear();
      for (std::size_t fi = 0; fi < t.frames.size(); ++fi) {
        const Frame& f = t.frames[fi];
        if (f.time < t_start || f.time > t_last) continue;
        ty.push_back(f.time);
        yy.push_back(f.position[i].y());
      }
      if (ty.size() < 3) continue;
      const LineFit lf = fit_line(ty, yy);
      // Residuals of a drifting intruder are correlated; inflate the OLS
      // error by sqrt(2 tau) of the residual series.
      std::vector<double> res(ty.size());
      for (std::size_t k = 0; k < ty.size(); ++k) res[k] = yy[k] - lf.intercept - lf.slope * ty[k];
      const double tau = integrated_correlation_time(res);
      speeds.push_back(-lf.slope);
      speed_err2.push_back(lf.slope_err * lf.slope_err * 2.0 * tau);
    }
    if (!speeds.empty()) {
      Measurement m;
      m.unit = "m/s";
      m.value = mean_of(speeds);
      m.spread = sample_sd(speeds);
      m.samples = static_cast<long long>(speeds.size());
      const double ns = static_cast<double>(speeds.size());
      const double sem = m.spread / std::sqrt(ns);
      const double fit_err = std::sqrt(mean_of(speed_err2) / ns);
      // The spread over intruders includes each fit's noise; with few
      // intruders it may come out small by chance, so the fit errors bound it.
      m.uncertainty = speeds.size() > 1 ? std::max(sem, fit_err) : fit_err;
      m.method = speeds.size() > 1 ? "intruder spread" : "fit";
      V[obs::segregation_velocity] = m;
      if (g_acc > 0.0) {
        const double s = std::sqrt(g_acc * d);
        Measurement md = m;
        md.unit = "1";
        md.value /= s;
        md.uncertainty /= s;
        md.spread /= s;
        V[obs::segregation_velocity_dimless] = md;
      }
    }
    if (o.run.rho_heavy > 0.0 && rho_l > 0.0) {
      Measurement r;
      r.value = o.run.rho_heavy / rho_l;
      r.uncertainty = 0.0;
      r.unit = "1";
      r.method = "exact";
      V[obs::density_ratio] = r;
    }
  }
  return o;
}

}  // namespace dembench::validation
