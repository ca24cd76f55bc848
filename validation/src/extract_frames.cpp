// Per-frame series of the extractor: wall surfaces, the velocity profile's
// slope, the packing fraction and the coordination number of the central
// region (docs/design.md, "Observables").
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/validation/geometry.hpp"
#include "dembench/validation/stats.hpp"
#include "extract_internal.hpp"

namespace dembench::validation::detail {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The median of the wall spheres' inner extents is the monolayer's surface:
// fins (a minority of the wall spheres) stick out by one diameter and must
// not shift it.
double surface(const Frame& f, const std::vector<std::size_t>& idx, const std::vector<double>& r,
               double sign) {
  std::vector<double> v;
  v.reserve(idx.size());
  for (auto i : idx) v.push_back(f.position[i].y() + sign * r[i]);
  return median(std::move(v));
}

// No top wall spheres: follow the top wall's recorded motion.
double top_from_walls(const Trajectory& t, double time) {
  if (t.walls.empty()) return t.box.y_max;
  const auto it = std::lower_bound(t.walls.begin(), t.walls.end(), time,
                                   [](const WallSample& w, double v) { return w.time < v; });
  const auto& w = it == t.walls.end() ? t.walls.back() : *it;
  return t.box.y_max + w.top_position.y() - t.walls.front().top_position.y();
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

struct Region {
  double a = 0.0, b = 0.0;  // central region in y
  std::size_t bins = 0;
  double width = 0.0;
};

Bins velocity_bins(const FrameContext& c, const Frame& f, const Region& r) {
  Bins bins{std::vector<double>(r.bins, 0.0), std::vector<double>(r.bins, 0.0),
            std::vector<long long>(r.bins, 0)};
  for (auto i : c.groups.bed) {
    const double y = f.position[i].y();
    if (y < r.a || y >= r.b) continue;
    const auto k = std::min(r.bins - 1, static_cast<std::size_t>((y - r.a) / r.width));
    bins.sum_v[k] += f.velocity[i].x();
    bins.sum_y[k] += y;
    ++bins.count[k];
  }
  return bins;
}

// Full gravity localises the shear, so the global slope is not what the
// intruders feel: the profile around their mean depth.
double local_slope(const FrameContext& c, const Frame& f, const Region& r, const Bins& bins) {
  double yi = 0.0;
  for (auto i : c.groups.intruder) yi += f.position[i].y();
  yi /= static_cast<double>(c.groups.intruder.size());
  const double half = c.opt.local_half_width_d * c.d;
  const double kc = (yi - r.a) / r.width;
  const double hk = std::max(1.5, half / r.width);
  const auto nb = static_cast<double>(r.bins);
  const auto lo = static_cast<std::size_t>(std::clamp(std::floor(kc - hk + 0.5), 0.0, nb - 3.0));
  const auto hi = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::max(0.0, std::ceil(kc + hk - 0.5))), lo + 3, r.bins);
  return profile_slope(bins, lo, hi);
}

// Also returns, through max_overlap, the frame's largest overlap (m): the
// report states it, since a soft law is trusted only while overlaps stay small.
double coordination(const FrameContext& c, std::size_t fi, const Frame& f, const Region& r,
                    std::vector<int>& contacts_of, double& max_overlap) {
  const std::size_t n = c.t.particles.size();
  const ContactList& cl = c.frames.contacts(fi);
  std::fill(contacts_of.begin(), contacts_of.end(), 0);
  for (std::size_t k = 0; k < cl.size(); ++k) {
    if (!(cl.overlap[k] > 0.0)) continue;
    max_overlap = std::max(max_overlap, cl.overlap[k]);
    const auto p = cl.pair[k];
    if (p[0] < 0 || p[1] < 0 || static_cast<std::size_t>(p[0]) >= n ||
        static_cast<std::size_t>(p[1]) >= n)
      throw SchemaError(fmt::format("{}: contact {} of frame {} names particle {} or {}, "
                                    "outside 0..{}.",
                                    c.label, k, fi, p[0], p[1], n - 1));
    ++contacts_of[static_cast<std::size_t>(p[0])];
    ++contacts_of[static_cast<std::size_t>(p[1])];
  }
  long long nb_in = 0, nc = 0;
  for (auto i : c.groups.bed) {
    const double y = f.position[i].y();
    if (y < r.a || y >= r.b) continue;
    ++nb_in;
    nc += contacts_of[i];
  }
  return nb_in > 0 ? static_cast<double>(nc) / static_cast<double>(nb_in) : kNaN;
}

// The bed between the walls less the exclusion, cut into bins of the
// requested width (at least 3, for a slope; at most kMaxProfileBins).
Region central_region(const FrameContext& c, double time, double bottom, double top) {
  const double exclusion = c.opt.wall_exclusion_d * c.d;
  Region r{bottom + exclusion, top - exclusion, 0, 0.0};
  if (!(r.b - r.a > c.d))
    throw Error(fmt::format(
        "{}: at t = {} s the central region (walls at y = {} and {} m, less the wall exclusion "
        "--wall-exclusion of {} d at each) is thinner than one diameter.",
        c.label, time, bottom, top, c.opt.wall_exclusion_d));
  const double bins = std::floor((r.b - r.a) / (c.opt.bin_width_d * c.d));
  if (!(bins <= kMaxProfileBins))
    throw Error(fmt::format(
        "{}: at t = {} s a bin width (--bin-width) of {} d cuts the {:.4g} m central region "
        "into {:.3g} velocity-profile bins, more than the {:.0f} allowed.",
        c.label, time, c.opt.bin_width_d, r.b - r.a, bins, kMaxProfileBins));
  r.bins = static_cast<std::size_t>(std::max(3.0, bins));
  r.width = (r.b - r.a) / static_cast<double>(r.bins);
  return r;
}

}  // namespace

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

void FrameSeries::erase_front(std::size_t count) {
  const auto trim = [count](auto& v) {
    if (!v.empty()) v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(count, v.size())));
  };
  // The intruders' heights are stored frame after frame, so many per frame.
  const std::size_t per_frame = frame.empty() ? 0 : intruder_y.size() / frame.size();
  intruder_y.erase(intruder_y.begin(),
                   intruder_y.begin() + static_cast<std::ptrdiff_t>(
                                            std::min(count * per_frame, intruder_y.size())));
  trim(frame);
  for (auto* v : {&time, &bottom, &top, &shear_rate, &shear_rate_local, &phi, &z,
                  &intruder_clearance, &max_overlap})
    trim(*v);
}

std::vector<double> FrameSeries::gap() const {
  std::vector<double> g(time.size());
  for (std::size_t k = 0; k < g.size(); ++k) g[k] = top[k] - bottom[k];
  return g;
}

FrameSeriesBuilder::FrameSeriesBuilder(const FrameContext& c, double from)
    : c_(c), from_(from), ys_(c.t.particles.size()), contacts_of_(c.t.particles.size(), 0) {}

bool FrameSeriesBuilder::add(std::size_t fi, FrameSeries& fs, SteadyWindow& win) {
  const Trajectory& t = c_.t;
  const auto& rad = t.particles.radius;
  if (ended_) return false;
  // Frames before the window are not read at all.
  const double time = c_.frames.time(fi);
  if (time < from_) return true;
  if (c_.opt.t_end && time > *c_.opt.t_end) {
    win.end_reason = "requested";
    ended_ = true;
    return false;
  }
  const Frame& f = c_.frames.frame(fi);
  const double bottom = surface(f, c_.groups.bottom, rad, 1.0);  // extract() requires the wall
  const double top = c_.groups.top.empty() ? top_from_walls(t, f.time) : surface(f, c_.groups.top, rad, -1.0);
  double clearance = kNaN;
  for (auto i : c_.groups.intruder) {
    const double cl = f.position[i].y() - rad[i] - bottom;
    clearance = std::isnan(clearance) ? cl : std::min(clearance, cl);
  }
  if (!fs.time.empty() && std::isfinite(clearance) && clearance < c_.opt.stop_intruder_distance_d * c_.d) {
    win.end_reason = "intruder near bottom wall";
    ended_ = true;
    return false;
  }
  const Region r = central_region(c_, f.time, bottom, top);
  const Bins bins = velocity_bins(c_, f, r);
  fs.frame.push_back(fi);
  fs.time.push_back(f.time);
  fs.bottom.push_back(bottom);
  fs.top.push_back(top);
  fs.shear_rate.push_back(profile_slope(bins, 0, r.bins));
  fs.intruder_clearance.push_back(clearance);
  for (auto i : c_.groups.intruder) fs.intruder_y.push_back(f.position[i].y());
  if (c_.info.full_gravity && !c_.groups.intruder.empty())
    fs.shear_rate_local.push_back(local_slope(c_, f, r, bins));
  // Every sphere (walls' fins included where they reach in): the slab
  // volume is exact.
  for (std::size_t i = 0; i < ys_.size(); ++i) ys_[i] = f.position[i].y();
  fs.phi.push_back(slab_packing_fraction(ys_, rad, r.a, r.b, c_.lx, c_.lz));
  if (c_.have_contacts) {
    double overlap = 0.0;
    fs.z.push_back(coordination(c_, fi, f, r, contacts_of_, overlap));
    fs.max_overlap.push_back(overlap / c_.d);
  }
  return true;
}

FrameSeries frame_series(const FrameContext& c, double from, SteadyWindow& win) {
  FrameSeries fs;
  FrameSeriesBuilder builder(c, from);
  win.end_reason = "end of trajectory";
  for (std::size_t fi = 0; fi < c.frames.size(); ++fi)
    if (!builder.add(fi, fs, win)) break;
  return fs;
}

}  // namespace dembench::validation::detail
