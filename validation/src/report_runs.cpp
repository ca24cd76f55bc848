// The per-run pictures' numbers, read from each run's trajectory (the
// observables hold no particle positions): a side view of the cell at the
// start and the end of production, the intruders' heights in the bed's frame
// against strain, and the time-averaged velocity profile with the shear rate
// the extractor measured. Only a bounded number of frames is read per run.
// A missing or unreadable trajectory costs that run its pictures, never the
// report: the page says which file was looked for.
#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "report_parts.hpp"

namespace dembench::validation::report_detail {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Frames read per run for the heights and the profile: enough for smooth
// curves, few enough that a report over a long campaign stays quick.
constexpr std::size_t kSampledFrames = 60;
// The extractor's default central region (ExtractOptions::wall_exclusion_d).
constexpr double kWallExclusionD = 2.0;

// Rounded to 1e-3 (of d, of U): a picture needs no more, and the series stays small.
double r3(double v) { return std::isfinite(v) ? std::round(v * 1000.0) / 1000.0 : v; }

std::vector<fs::path> trajectory_candidates(const Observables& o, const fs::path& obs_file) {
  std::vector<fs::path> c;
  if (!o.run.source.empty() && fs::path(o.run.source) != obs_file) c.emplace_back(o.run.source);
  const std::string name = obs_file.filename().string();
  if (name.size() > 9 && name.ends_with(".obs.json"))
    c.push_back(obs_file.parent_path() / (name.substr(0, name.size() - 9) + ".h5"));
  c.push_back(obs_file.parent_path() / "traj.h5");
  std::vector<fs::path> unique;
  for (auto& p : c)
    if (std::find(unique.begin(), unique.end(), p.lexically_normal()) == unique.end())
      unique.push_back(p.lexically_normal());
  return unique;
}

double median(std::vector<double>& v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The walls' surfaces as the extractor defines them: the median of y ± r over
// each wall's spheres; the box when there are none.
std::pair<double, double> surfaces(const ParticleTable& p, const Frame& f, const Box& box) {
  std::vector<double> lo, hi;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::wall_bottom) lo.push_back(f.position[i].y() + p.radius[i]);
    if (p.kind[i] == ParticleKind::wall_top) hi.push_back(f.position[i].y() - p.radius[i]);
  }
  const double b = lo.empty() ? box.y_min : median(lo);
  const double t = hi.empty() ? box.y_max : median(hi);
  return {b, t};
}

std::vector<std::size_t> sample(std::size_t first, std::size_t last) {
  std::vector<std::size_t> idx;
  const std::size_t span = last - first;
  const std::size_t n = std::min(span + 1, kSampledFrames);
  for (std::size_t k = 0; k < n; ++k)
    idx.push_back(first + (n > 1 ? k * span / (n - 1) : 0));
  idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  return idx;
}

// What the sampled frames give, before it is scaled by the mean gap.
struct Samples {
  std::vector<double> t, bottom, top;
  std::vector<std::vector<double>> intruder_y;  // per frame, per intruder
  std::vector<double> v_sum;                    // per 1 d bin above the bottom surface
  std::vector<long long> v_count;
  json start, end;
};

json side_view(const Frame& f, double d, double lx) {
  json x = json::array(), y = json::array();
  for (const auto& p : f.position) {
    const double xw = lx > 0.0 ? p.x() - lx * std::floor(p.x() / lx) : p.x();
    x.push_back(r3(xw / d));
    y.push_back(r3(p.y() / d));
  }
  return {{"t", f.time}, {"x", std::move(x)}, {"y", std::move(y)}};
}

void add_profile(const ParticleTable& p, const Frame& f, double bottom, double d, Samples& s) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::bed) continue;
    const double h = (f.position[i].y() - bottom) / d;
    if (!(h >= 0.0) || h > kMaxProfileBins) continue;
    const auto bin = static_cast<std::size_t>(h);
    if (bin >= s.v_sum.size()) {
      s.v_sum.resize(bin + 1, 0.0);
      s.v_count.resize(bin + 1, 0);
    }
    s.v_sum[bin] += f.velocity[i].x();
    ++s.v_count[bin];
  }
}

Samples read_samples(const TrajectoryReader& rd, const Observables& o) {
  const std::vector<double> times = rd.frame_times();
  const double t0 = o.window.stage_start;
  const auto first = std::find_if(times.begin(), times.end(), [&](double t) {
    return t >= t0 - 1e-9 * std::max(1.0, std::abs(t0));
  });
  if (first == times.end())
    throw Error(fmt::format("it has no frame after the pre-shear (t >= {:.4g} s)", t0));
  const ParticleTable& p = rd.particles();
  const double d = o.run.diameter;
  Samples s;
  const auto idx = sample(static_cast<std::size_t>(first - times.begin()), times.size() - 1);
  for (std::size_t i : idx) {
    const Frame f = rd.frame(i);
    const auto [b, t] = surfaces(p, f, rd.box());
    s.t.push_back(f.time);
    s.bottom.push_back(b);
    s.top.push_back(t);
    std::vector<double> iy;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.kind[k] == ParticleKind::intruder) iy.push_back(f.position[k].y());
    s.intruder_y.push_back(std::move(iy));
    if (f.time >= o.window.t_start && f.time <= o.window.t_end) add_profile(p, f, b, d, s);
    if (i == idx.front()) s.start = side_view(f, d, o.run.lx);
    if (i == idx.back()) s.end = side_view(f, d, o.run.lx);
  }
  return s;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? kNaN : sum / static_cast<double>(v.size());
}

// Intruder heights s = (y - y_b)/(y_t - y_b) × mean gap, in d, against strain;
// the line has the extractor's v_s through the window's mean height.
json heights_json(const Observables& o, const Samples& s, double gap, double d,
                  const std::function<double(double)>& strain) {
  const std::size_t n = s.intruder_y.empty() ? 0 : s.intruder_y.front().size();
  json series = json::array();
  double in_sum = 0.0, x_sum = 0.0;
  long long in_n = 0, x_n = 0;
  for (std::size_t k = 0; k < n; ++k) {
    json one = json::array();
    for (std::size_t f = 0; f < s.t.size(); ++f) {
      const double h = (s.intruder_y[f][k] - s.bottom[f]) / (s.top[f] - s.bottom[f]) * gap / d;
      one.push_back(r3(h));
      if (s.t[f] >= o.window.t_start && s.t[f] <= o.window.t_end) {
        in_sum += h;
        ++in_n;
      }
    }
    series.push_back(std::move(one));
  }
  json x = json::array();
  for (std::size_t f = 0; f < s.t.size(); ++f) {
    x.push_back(strain(s.t[f]));
    if (s.t[f] >= o.window.t_start && s.t[f] <= o.window.t_end) {
      x_sum += strain(s.t[f]);
      ++x_n;
    }
  }
  const double u = o.run.top_velocity, vs = o.value(obs::segregation_velocity);
  const double slope = u > 0.0 ? -vs * gap / (u * d) : -vs / d;
  return {{"strain", std::move(x)},
          {"s", std::move(series)},
          {"window", {num(strain(o.window.t_start)), num(strain(o.window.t_end))}},
          {"fit", {{"slope", num(slope)},
                   {"at", num(x_n > 0 ? x_sum / static_cast<double>(x_n) : kNaN)},
                   {"s", num(in_n > 0 ? in_sum / static_cast<double>(in_n) : kNaN)}}}};
}

// v_x per 1 d bin over the window's sampled frames (in U when set), and the
// line of slope γ̇ d / U fitted to the central bins by its intercept alone.
json profile_json(const Observables& o, const Samples& s, double gap, double d) {
  const double u = o.run.top_velocity > 0.0 ? o.run.top_velocity : 1.0;
  const double lo = kWallExclusionD, hi = gap / d - kWallExclusionD;
  const auto gd = o.values.find(obs::shear_rate);
  const double slope = gd == o.values.end() ? kNaN : gd->second.value * d / u;
  json h = json::array(), v = json::array();
  double c_sum = 0.0;
  long long c_n = 0;
  for (std::size_t k = 0; k < s.v_sum.size(); ++k) {
    if (s.v_count[k] == 0) continue;
    const double hc = static_cast<double>(k) + 0.5;
    const double vm = s.v_sum[k] / static_cast<double>(s.v_count[k]) / u;
    h.push_back(hc);
    v.push_back(r3(vm));
    if (hc >= lo && hc <= hi) {
      c_sum += static_cast<double>(s.v_count[k]) * (vm - slope * hc);
      c_n += s.v_count[k];
    }
  }
  return {{"h", std::move(h)},
          {"v", std::move(v)},
          {"velocity_unit", o.run.top_velocity > 0.0 ? "U" : "m/s"},
          {"central", {lo, hi}},
          {"fit", {{"slope", num(slope)}, {"intercept", num(c_n > 0 ? c_sum / static_cast<double>(c_n) : kNaN)}}}};
}

json picture_json(const Observables& o, const fs::path& traj) {
  const double d = o.run.diameter;
  if (!(d > 0.0)) throw Error("the observables record no particle diameter");
  const TrajectoryReader rd(traj);
  const Samples s = read_samples(rd, o);
  std::vector<double> gaps;
  for (std::size_t f = 0; f < s.t.size(); ++f) gaps.push_back(s.top[f] - s.bottom[f]);
  const double gap = mean_of(gaps);
  if (!(gap > 0.0)) throw Error("the walls' surfaces leave no gap between them");
  const double u = o.run.top_velocity, t0 = o.window.stage_start;
  const std::function<double(double)> strain = [=](double t) {
    return u > 0.0 ? r3(u * (t - t0) / gap) : r3(t - t0);
  };
  json kind = json::array(), radius = json::array();
  for (std::size_t i = 0; i < rd.particles().size(); ++i) {
    kind.push_back(static_cast<int>(rd.particles().kind[i]));
    radius.push_back(r3(rd.particles().radius[i] / d));
  }
  json start = s.start, end = s.end;
  start["strain"] = strain(start["t"].get<double>());
  end["strain"] = strain(end["t"].get<double>());
  return {{"strain_unit", u > 0.0 ? "strain" : "t (s)"},
          {"lx", num(o.run.lx / d)},
          {"gap", num(gap / d)},
          {"kind", std::move(kind)},
          {"radius", std::move(radius)},
          {"start", std::move(start)},
          {"end", std::move(end)},
          {"heights", heights_json(o, s, gap, d, strain)},
          {"profile", profile_json(o, s, gap, d)}};
}

}  // namespace

std::vector<RunPicture> locate_trajectories(const std::vector<Observables>& runs,
                                            const std::vector<fs::path>& obs_files) {
  std::vector<RunPicture> out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunPicture pic;
    pic.run = i;
    pic.name = fmt::format("run-{}", i);
    const auto candidates = trajectory_candidates(runs[i], obs_files.at(i));
    for (const auto& c : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) {
        pic.trajectory = c;
        break;
      }
    }
    if (pic.trajectory.empty()) {
      std::string looked;
      for (const auto& c : candidates) looked += (looked.empty() ? "" : ", ") + c.string();
      pic.missing = "no trajectory found (looked for " + looked + ")";
    }
    out.push_back(std::move(pic));
  }
  return out;
}

void read_run_pictures(const std::vector<Observables>& runs, std::vector<RunPicture>& pictures) {
  for (auto& pic : pictures) {
    if (pic.trajectory.empty()) continue;
    const Observables& o = runs.at(pic.run);
    try {
      pic.data = picture_json(o, pic.trajectory);
      pic.data["name"] = pic.name;
      pic.data["title"] = o.run.engine + " · " + o.run.case_name;
    } catch (const std::exception& e) {  // the reader's SchemaError, or HDF5's own
      pic.missing = fmt::format("trajectory {} could not be read for pictures: {}",
                                pic.trajectory.string(), e.what());
    }
  }
}

}  // namespace dembench::validation::report_detail
