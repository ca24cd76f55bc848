// The extractor (docs/design.md, "Observables"): reads only the common
// trajectory, in memory or streamed from its file (extract_stream.cpp),
// through one code path. The per-frame series, the wall series, run health and
// the segregation velocity live in extract_*.cpp; this file validates the
// input, finds the steady window and turns the series into measurements.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/series_checks.hpp"
#include "dembench/validation/stats.hpp"
#include "extract_internal.hpp"

namespace dembench::validation {
namespace {

using namespace detail;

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

void require(bool ok, const std::string& option, const std::string& what, double given) {
  if (!ok)
    throw Error(fmt::format("The extract option {} must be {}; {} was given.", option, what, given));
}

// The frame and wall-sample times must increase: the window and the wall
// series are found by binary search, and a file's reader checks only files.
void require_time_order(const Trajectory& t, const std::string& label) {
  std::vector<double> times;
  for (const auto& f : t.frames) times.push_back(f.time);
  if (const auto k = first_out_of_order(times, true))
    throw SchemaError(fmt::format("{}: frame {} is at t = {} s{}; frame times must be finite and "
                                  "increase.", label, *k, times[*k],
                                  *k > 0 ? fmt::format(", after {} s", times[*k - 1]) : ""));
  times.clear();
  for (const auto& w : t.walls) times.push_back(w.time);
  if (const auto k = first_out_of_order(times, false))
    throw SchemaError(fmt::format("{}: wall sample {} is at t = {} s; wall sample times must be "
                                  "finite and not decrease.", label, *k, times[*k]));
}

void validate_input(const Trajectory& t, const std::string& label, const ExtractOptions& opt) {
  validate_options(opt);
  if (t.frames.empty()) throw Error(fmt::format("{} has no frames: nothing to extract.", label));
  const std::size_t n = t.particles.size();
  for (const auto& f : t.frames)
    if (f.position.size() != n || f.velocity.size() != n)
      throw SchemaError(fmt::format(
          "{}: frame at t = {} has {} positions and {} velocities for {} particles.", label, f.time,
          f.position.size(), f.velocity.size(), n));
  if (t.particles.kind.size() != n || t.particles.radius.size() != n ||
      t.particles.density.size() != n)
    throw SchemaError(fmt::format("{}: /particles arrays differ in length.", label));
  if (const auto i = first_not_positive(t.particles.radius))
    throw SchemaError(fmt::format("{}: particle {} has radius {} m; radii must be finite and "
                                  "positive.", label, *i, t.particles.radius[*i]));
  require_time_order(t, label);
}

// Drops leading blocks of the front where any main series still drifts
// (shear rate, packing fraction, gap, mean wall pressure); returns the time
// the steady window starts.
double steady_start(const FrameSeries& fs, const WallSeries& ws, const ExtractOptions& opt,
                    SteadyWindow& win) {
  double t_start = fs.time.front();
  if (!opt.stationarity_test) return t_start;
  const auto k = static_cast<std::size_t>(std::max(4LL, opt.stationarity_blocks));
  win.test_blocks = static_cast<long long>(k);
  std::size_t dropped = 0;
  const auto cut = [&](const std::vector<double>& v, const std::vector<double>& times) {
    if (v.empty() || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
      return;
    const std::size_t drop = leading_blocks_to_drop(v, k, opt.stationarity_sigma);
    const std::size_t len = v.size() / k;
    t_start = std::max(t_start, times[std::min(v.size() - 1, drop * len)]);
    dropped = std::max(dropped, drop);
  };
  cut(fs.shear_rate, fs.time);
  cut(fs.phi, fs.time);
  cut(fs.gap(), fs.time);
  if (!ws.time.empty()) cut(ws.p_mean, ws.time);
  win.dropped_blocks = static_cast<long long>(dropped);
  return t_start;
}

std::vector<double> keep_finite(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  return v;
}

void add_frame_values(const FrameSeries& fs, bool have_contacts, Observables& o) {
  const double dt = interval_of(fs.time);
  auto& V = o.values;
  V[obs::shear_rate] = from_series(keep_finite(fs.shear_rate), dt, "1/s");
  if (!fs.shear_rate_local.empty())
    V[obs::shear_rate_local] = from_series(keep_finite(fs.shear_rate_local), dt, "1/s");
  V[obs::packing_fraction] = from_series(fs.phi, dt, "1");
  if (!have_contacts || fs.max_overlap.empty()) return;
  V[obs::coordination_number] = from_series(keep_finite(fs.z), dt, "1");
  Measurement m;
  m.value = *std::max_element(fs.max_overlap.begin(), fs.max_overlap.end());
  m.uncertainty = 0.0;
  m.unit = "d";
  m.method = "maximum over the window";
  m.samples = static_cast<long long>(fs.max_overlap.size());
  V[obs::max_overlap] = m;
}

void add_wall_values(const WallSeries& ws, Observables& o) {
  if (ws.time.empty()) return;
  const double dt = interval_of(ws.time);
  auto& V = o.values;
  V[obs::pressure] = from_series(ws.p_mean, dt, "Pa");
  V[obs::pressure_top] = from_series(ws.p_top, dt, "Pa");
  V[obs::pressure_bottom] = from_series(ws.p_bottom, dt, "Pa");
  V[obs::shear_stress] = from_series(ws.tau_mean, dt, "Pa");
  V[obs::shear_stress_top] = from_series(ws.tau_top, dt, "Pa");
  V[obs::shear_stress_bottom] = from_series(ws.tau_bottom, dt, "Pa");
  const auto& P = V[obs::pressure];
  const auto& tau = V[obs::shear_stress];
  V[obs::mu_eff] = propagated(tau.value / P.value, rel2(tau) + rel2(P), "1");
}

// I and the dimensionless shear rate with the shear rate the intruders see.
void add_dimensionless(Observables& o, double d) {
  auto& V = o.values;
  const Measurement& gd = (o.run.full_gravity && V.count(obs::shear_rate_local))
                              ? V[obs::shear_rate_local] : V[obs::shear_rate];
  const double rho_l = o.run.rho_light;
  if (V.count(obs::pressure) && V[obs::pressure].value > 0.0 && rho_l > 0.0) {
    const auto& P = V[obs::pressure];
    V[obs::inertia_number] = propagated(gd.value * d * std::sqrt(rho_l / P.value),
                                        rel2(gd) + rel2(P, 0.5), "1");
  }
  if (o.run.g > 0.0)
    V[obs::shear_rate_dimless] = propagated(gd.value * std::sqrt(d / o.run.g), rel2(gd), "1");
  if (o.run.rho_heavy > 0.0 && rho_l > 0.0 && o.run.n_intruder > 0) {
    Measurement r;
    r.value = o.run.rho_heavy / rho_l;
    r.uncertainty = 0.0;
    r.unit = "1";
    r.method = "exact";
    V[obs::density_ratio] = r;
  }
}

double mean_over(const std::vector<std::size_t>& idx, const std::vector<double>& v) {
  double s = 0.0;
  for (auto i : idx) s += v[i];
  return idx.empty() ? kNaN : s / static_cast<double>(idx.size());
}

// The trajectory's own frames, all in memory already.
class MemoryFrames final : public FrameSource {
 public:
  explicit MemoryFrames(const Trajectory& t) : t_(t) {}
  [[nodiscard]] std::size_t size() const override { return t_.frames.size(); }
  [[nodiscard]] double time(std::size_t i) const override { return t_.frames[i].time; }
  const Frame& frame(std::size_t i) override { return t_.frames[i]; }
  const ContactList& contacts(std::size_t i) override { return t_.contacts[i]; }

 private:
  const Trajectory& t_;
};

// Fills what the case did not say from the trajectory itself.
void complete_run_info(const Trajectory& t, const Groups& g, RunInfo& r) {
  r.n_total = static_cast<long long>(t.particles.size());
  r.n_bed = static_cast<long long>(g.bed.size());
  r.n_intruder = static_cast<long long>(g.intruder.size());
  r.n_wall = static_cast<long long>(g.bottom.size() + g.top.size());
  if (!(r.diameter > 0.0)) r.diameter = 2.0 * mean_over(g.bed, t.particles.radius);
  if (!(r.rho_light > 0.0)) r.rho_light = mean_over(g.bed, t.particles.density);
  if (!(r.rho_heavy > 0.0)) r.rho_heavy = mean_over(g.intruder, t.particles.density);
  if (!(r.lx > 0.0)) r.lx = t.box.lx;
  if (!(r.lz > 0.0)) r.lz = t.box.lz;
  if (!(r.steps > 0)) r.steps = t.timing.steps;
  if (!std::isfinite(r.loop_seconds)) r.loop_seconds = t.timing.loop_seconds;
  if (!(r.dt > 0.0) && t.timing.dt > 0.0) r.dt = t.timing.dt;
  fill_gravity(r);
}

}  // namespace

void validate_options(const ExtractOptions& o) {
  const auto finite = [](double x) { return std::isfinite(x); };
  require(finite(o.wall_exclusion_d) && o.wall_exclusion_d >= 0.0, "--wall-exclusion",
          "a finite number of diameters, 0 or more", o.wall_exclusion_d);
  require(finite(o.bin_width_d) && o.bin_width_d > 0.0, "--bin-width",
          "a finite number of diameters greater than 0", o.bin_width_d);
  require(finite(o.local_half_width_d) && o.local_half_width_d > 0.0, "local_half_width_d",
          "a finite number of diameters greater than 0", o.local_half_width_d);
  require(finite(o.stop_intruder_distance_d) && o.stop_intruder_distance_d >= 0.0,
          "stop_intruder_distance_d", "a finite number of diameters, 0 or more",
          o.stop_intruder_distance_d);
  require(finite(o.stationarity_sigma) && o.stationarity_sigma > 0.0, "stationarity_sigma",
          "a finite number greater than 0", o.stationarity_sigma);
  require(finite(o.health_pressure_tolerance) && o.health_pressure_tolerance > 0.0,
          "health_pressure_tolerance", "a finite fraction greater than 0",
          o.health_pressure_tolerance);
  require(finite(o.health_gap_drift_max) && o.health_gap_drift_max > 0.0, "health_gap_drift_max",
          "a finite fraction greater than 0", o.health_gap_drift_max);
  if (o.t_start) require(finite(*o.t_start), "--t-start", "a finite time in s", *o.t_start);
  if (o.t_end) require(finite(*o.t_end), "--t-end", "a finite time in s", *o.t_end);
  if (o.t_start && o.t_end && !(*o.t_start < *o.t_end))
    throw Error(fmt::format("The extract option --t-end ({} s) must be later than --t-start ({} s).",
                            *o.t_end, *o.t_start));
}

Observables extract(const Trajectory& t, const RunInfo& info, const ExtractOptions& opt) {
  const std::string label = info.source.empty() ? std::string("the trajectory") : info.source;
  validate_input(t, label, opt);
  // A run written without contacts may still carry one empty list per
  // frame; that means "not recorded", not z = 0.
  const bool have_contacts = std::any_of(t.contacts.begin(), t.contacts.end(),
                                         [](const ContactList& c) { return c.size() > 0; });
  if (have_contacts && t.contacts.size() != t.frames.size())
    throw SchemaError(fmt::format("{}: {} contact lists for {} frames.", label, t.contacts.size(),
                                  t.frames.size()));
  MemoryFrames frames(t);
  return extract_frames(t, frames, info, opt, have_contacts);
}

namespace detail {

Observables begin_extract(const Trajectory& t, const RunInfo& info, const std::string& label,
                          Groups& g) {
  Observables o;
  o.run = info;
  g = group_particles(t.particles);
  if (g.bed.empty()) throw Error(fmt::format("{} has no bed particles.", label));
  if (g.bottom.empty())
    throw Error(fmt::format("{} has no bottom wall particles (kind wall_bottom): every height the "
                            "extractor measures is taken from the bottom wall's surface.", label));
  complete_run_info(t, g, o.run);
  if (!(o.run.diameter > 0.0 && std::isfinite(o.run.diameter)))
    throw Error(fmt::format("{}: the mean diameter d is {} m, not a finite positive length.", label,
                            o.run.diameter));
  if (!(o.run.lx > 0.0 && o.run.lz > 0.0))
    throw Error(fmt::format("{}: the box size Lx, Lz is not positive.", label));
  return o;
}

void finish_extract(const FrameContext& ctx, FrameSeries fs, Observables& o) {
  const Trajectory& t = ctx.t;
  const ExtractOptions& opt = ctx.opt;
  const double area = o.run.lx * o.run.lz;
  SteadyWindow& win = o.window;
  if (fs.time.size() < 2)
    throw Error(fmt::format(
        "{}: only {} frame(s) after the pre-shear stage (t >= {} s); the steady window needs "
        "at least 2.",
        ctx.label, fs.time.size(), win.stage_start));
  const double t_last = fs.time.back();
  win.t_start = steady_start(fs, wall_series(t, area, win.stage_start, t_last), opt, win);
  win.t_end = t_last;
  fs.erase_front(static_cast<std::size_t>(
      std::lower_bound(fs.time.begin(), fs.time.end(), win.t_start) - fs.time.begin()));
  const WallSeries ws = wall_series(t, area, win.t_start, t_last);
  win.frames = static_cast<long long>(fs.time.size());
  win.wall_samples = static_cast<long long>(ws.time.size());

  add_frame_values(fs, ctx.have_contacts, o);
  add_wall_values(ws, o);
  add_dimensionless(o, o.run.diameter);
  add_segregation(ctx, fs, o);
  o.health = judge_health(o, fs, ws, gravitational_load(t, ctx.groups, o.run) / area, opt);
  // A run that stopped early says so (Timing::end_reason): its window ends
  // where the run did, and the report must say why.
  if (win.end_reason == "end of trajectory" && !t.timing.end_reason.empty())
    win.end_reason = t.timing.end_reason;
}

Observables extract_frames(const Trajectory& t, FrameSource& frames, const RunInfo& info,
                           const ExtractOptions& opt, bool have_contacts) {
  const std::string label = info.source.empty() ? std::string("the trajectory") : info.source;
  if (frames.size() == 0) throw Error(fmt::format("{} has no frames: nothing to extract.", label));
  Groups g;
  Observables o = begin_extract(t, info, label, g);
  const FrameContext ctx{t, frames, o.run, opt, g, label, o.run.diameter, o.run.lx, o.run.lz,
                         have_contacts};
  o.window.stage_start = opt.t_start ? *opt.t_start : info.preshear_time;
  FrameSeries fs = frame_series(ctx, o.window.stage_start, o.window);
  finish_extract(ctx, std::move(fs), o);
  return o;
}

}  // namespace detail

}  // namespace dembench::validation
