// The quick shear case end to end through LIGGGHTS, at one and two MPI ranks,
// with its strains shortened so the test stays short: the trajectory must
// validate, the core's velocity profile be linear, the top wall carry the set
// load, and the intruders sink once gravity acts on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {
namespace {

namespace fs = std::filesystem;

std::int32_t material_index(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::int32_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

// A small uncompacted state: square wall monolayers with fins, and bed
// particles on a face-centred lattice between them (the pre-shear compacts
// it under the loaded top wall). Stands in for `dembench prepare`, which
// belongs to the reference engine's issue.
State lattice_state(const Case& c) {
  const auto& g = c.shear.geometry;
  const double d = g.diameter;
  const double dw = g.wall_sphere_diameter > 0.0 ? g.wall_sphere_diameter : d;
  const double lx = g.box_x, lz = g.box_z;
  State s;
  s.box.lx = lx;
  s.box.lz = lz;
  auto& p = s.particles;
  for (const auto& [name, m] : c.materials) p.material_names.push_back(name);
  const auto wall_mat = material_index(p.material_names, c.shear.particles.wall_material);
  const auto bed_mat = material_index(p.material_names, c.shear.particles.bed_material);
  const auto intr_mat = material_index(p.material_names, c.shear.particles.intruder_material);
  Frame f;
  auto add = [&](ParticleKind k, std::int32_t mat, double r, Vec3 x) {
    p.id.push_back(static_cast<std::int64_t>(p.id.size()));
    p.kind.push_back(k);
    p.radius.push_back(r);
    p.material.push_back(mat);
    p.density.push_back(c.materials.at(p.material_names[static_cast<std::size_t>(mat)]).density);
    f.position.push_back(x);
    f.velocity.push_back(Vec3::Zero());
    f.angular_velocity.push_back(Vec3::Zero());
  };
  const int nwx = static_cast<int>(std::lround(lx / dw)), nwz = static_cast<int>(std::lround(lz / dw));
  const double ax = lx / nwx, az = lz / nwz;
  const int fin_every = g.fin_spacing > 0.0 ? static_cast<int>(std::lround(g.fin_spacing / ax)) : 0;
  // Bed: a face-centred lattice as dense as the periodic box allows without
  // any two spheres of radius up to (1 + spread) r touching (phi ~ 0.52, so
  // the pre-shear compacts it only a little).
  const double rmax = 0.5 * d * (1.0 + g.radius_spread);
  const double sep = 2.0 * rmax * 1.005;
  const double a0 = std::sqrt(2.0) * sep;
  double bx = 0.0, by = 0.0, bz = 0.0;
  int nbx = 0, nbz = 0;
  for (int nx : {static_cast<int>(std::floor(lx / a0)), static_cast<int>(std::ceil(lx / a0))})
    for (int nz : {static_cast<int>(std::floor(lz / a0)), static_cast<int>(std::ceil(lz / a0))}) {
      const double cx = lx / nx, cz = lz / nz;
      const double hx = 0.25 * cx * cx, hz = 0.25 * cz * cz, s2 = sep * sep;
      if (nx < 1 || nz < 1 || cx < sep || cz < sep || hx + hz < s2) continue;
      const double cy = std::max(sep, 2.0 * std::sqrt(std::max(0.0, std::max(s2 - hx, s2 - hz))));
      if (nbx == 0 || cx * cy * cz < bx * by * bz) {
        bx = cx, by = cy, bz = cz, nbx = nx, nbz = nz;
      }
    }
  const double bed_bottom = 2.0 * dw + rmax;
  const auto n_target = derive(c).estimated_bed_particles;
  const int nby = static_cast<int>(std::ceil(static_cast<double>(n_target) / (4.0 * nbx * nbz)));
  const double y_top = bed_bottom + (nby - 0.5) * by + rmax + 1.5 * dw;
  for (int i = 0; i < nwx; ++i)
    for (int k = 0; k < nwz; ++k) {
      const double x = (i + 0.5) * ax, z = (k + 0.5) * az;
      add(ParticleKind::wall_bottom, wall_mat, 0.5 * dw, Vec3(x, 0.5 * dw, z));
      add(ParticleKind::wall_top, wall_mat, 0.5 * dw, Vec3(x, y_top, z));
      if (fin_every > 0 && i % fin_every == 0) {
        add(ParticleKind::wall_bottom, wall_mat, 0.5 * dw, Vec3(x, 1.5 * dw, z));
        add(ParticleKind::wall_top, wall_mat, 0.5 * dw, Vec3(x, y_top - dw, z));
      }
    }
  std::mt19937_64 rng(c.shear.protocol.seed);
  std::uniform_real_distribution<double> spread(1.0 - g.radius_spread, 1.0 + g.radius_spread);
  std::vector<std::size_t> upper;  // candidates for intruders
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  for (int j = 0; j < nby; ++j)
    for (const auto& o : basis)
      for (int i = 0; i < nbx; ++i)
        for (int k = 0; k < nbz; ++k) {
          const Vec3 x((i + 0.25 + o[0]) * bx, bed_bottom + (j + o[1]) * by, (k + 0.25 + o[2]) * bz);
          if (x.y() > bed_bottom + (2.0 / 3.0) * (y_top - bed_bottom) && x.y() < y_top - 3.0 * d)
            upper.push_back(p.size());
          add(ParticleKind::bed, bed_mat, 0.5 * d * spread(rng), x);
        }
  std::shuffle(upper.begin(), upper.end(), rng);
  for (int m = 0; m < c.shear.particles.intruder_count && m < static_cast<int>(upper.size()); ++m) {
    const auto i = upper[static_cast<std::size_t>(m)];
    p.kind[i] = ParticleKind::intruder;
    p.material[i] = intr_mat;
    p.density[i] = c.materials.at(c.shear.particles.intruder_material).density;
  }
  s.box.y_min = 0.0;
  s.box.y_max = y_top + 0.5 * dw;
  s.frames.push_back(std::move(f));
  s.contacts.emplace_back();
  return s;
}

fs::path scratch(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("dembench_liggghts_shear_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Case quick_case() {
  return load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
}

// The shared initial state: the lattice compacted by LIGGGHTS itself under
// the loaded top wall while shearing (strain 2), its last frame taken as the
// state, as `dembench prepare` would hand it over. Only the production stage
// writes output, so the compaction runs as a production whose intruders are
// relabelled as bed particles: nothing feels gravity.
const State& compacted_state() {
  static const State state = [] {
    Case c = quick_case();
    c.shear.protocol.preshear_strain = 0.0;
    c.shear.protocol.max_strain = 2.0;
    c.shear.protocol.stop_intruder_distance = 0.0;
    c.shear.output.contacts = false;
    c.shear.output.frame_interval = 0.5 * c.shear.geometry.bed_height / c.shear.driving.top_velocity;
    const auto dir = scratch("compaction");
    RunOptions o;
    o.work_dir = dir / "run";
    o.timeout = std::chrono::seconds(300);
    const State lattice = lattice_state(c);
    State weightless = lattice;
    for (auto& k : weightless.particles.kind)
      if (k == ParticleKind::intruder) k = ParticleKind::bed;
    make_engine("liggghts")->run(c, weightless, dir / "compaction.h5", o);
    Trajectory t = read_trajectory(dir / "compaction.h5");
    if (t.frames.empty()) throw Error("The compaction run wrote no frame.");
    State s;
    s.header = lattice.header;
    s.box = lattice.box;
    s.particles = lattice.particles;
    s.frames.push_back(t.frames.back());
    s.frames.back().time = 0.0;
    for (auto& v : s.frames.back().velocity) v.setZero();
    for (auto& w : s.frames.back().angular_velocity) w.setZero();
    s.contacts.emplace_back();
    double top = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      top = std::max(top, s.frames.back().position[i].y() + s.particles.radius[i]);
    s.box.y_max = top;
    fs::remove_all(dir);
    return s;
  }();
  return state;
}

struct ShearRun {
  fs::path trajectory;
  Case c;
};

ShearRun run_quick(int ranks, double preshear_strain, double max_strain) {
  Case c = quick_case();
  const double h = c.shear.geometry.bed_height, u = c.shear.driving.top_velocity;
  c.shear.protocol.preshear_strain = preshear_strain;
  c.shear.protocol.max_strain = max_strain;
  c.shear.output.frame_interval = 0.1 * h / u;
  c.shear.output.wall_interval = 0.01 * h / u;
  const State& s = compacted_state();
  const auto dir = scratch(std::to_string(ranks));
  RunOptions o;
  o.ranks = ranks;
  o.work_dir = dir / "run";
  o.timeout = std::chrono::seconds(240);
  const auto out = dir / "quick.h5";
  make_engine("liggghts")->run(c, s, out, o);
  return {out, c};
}

void check_shear(const ShearRun& run) {
  const Case& c = run.c;
  const auto q = derive(c);
  TrajectoryReader r(run.trajectory);  // validates schema and shapes
  const auto& p = r.particles();
  const auto times = r.frame_times();
  ASSERT_GE(times.size(), 5u);
  const auto walls = r.walls();
  ASSERT_FALSE(walls.empty());
  const double d = c.shear.geometry.diameter, u = c.shear.driving.top_velocity;
  // The trajectory covers the production only (gravity on).
  EXPECT_GT(times.front(), 0.0);

  // Linear core profile: bin <v_x> by height over the production frames.
  const int nbins = 8;
  std::vector<double> sum(nbins, 0.0), cnt(nbins, 0.0);
  double y_b = 0.0, y_t = 0.0;
  std::vector<double> intruder_y;  // mean intruder height per production frame
  for (std::size_t fi = 0; fi < r.frame_count(); ++fi) {
    const Frame f = r.frame(fi);
    std::vector<double> yb, yt;
    double iy = 0.0;
    int ni = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == ParticleKind::wall_bottom) yb.push_back(f.position[i].y());
      if (p.kind[i] == ParticleKind::wall_top) yt.push_back(f.position[i].y());
      if (p.kind[i] == ParticleKind::intruder) {
        iy += f.position[i].y();
        ++ni;
      }
    }
    std::sort(yb.begin(), yb.end());
    std::sort(yt.begin(), yt.end());
    y_b = yb[yb.size() / 2];
    y_t = yt[yt.size() / 2];
    if (ni > 0) intruder_y.push_back(iy / ni);
    const double lo = y_b + 2.0 * d, hi = y_t - 2.0 * d;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::bed) continue;
      const double y = f.position[i].y();
      if (y < lo || y >= hi) continue;
      const int b = std::min(nbins - 1, static_cast<int>((y - lo) / (hi - lo) * nbins));
      sum[static_cast<std::size_t>(b)] += f.velocity[i].x();
      cnt[static_cast<std::size_t>(b)] += 1.0;
    }
  }
  std::vector<double> ys, vs;
  const double lo = y_b + 2.0 * d, hi = y_t - 2.0 * d;
  for (int b = 0; b < nbins; ++b)
    if (cnt[static_cast<std::size_t>(b)] > 0) {
      ys.push_back(lo + (b + 0.5) * (hi - lo) / nbins);
      vs.push_back(sum[static_cast<std::size_t>(b)] / cnt[static_cast<std::size_t>(b)]);
    }
  ASSERT_GE(ys.size(), 6u);
  const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / static_cast<double>(ys.size());
  const double mv = std::accumulate(vs.begin(), vs.end(), 0.0) / static_cast<double>(vs.size());
  double sxy = 0.0, sxx = 0.0, svv = 0.0;
  for (std::size_t k = 0; k < ys.size(); ++k) {
    sxy += (ys[k] - my) * (vs[k] - mv);
    sxx += (ys[k] - my) * (ys[k] - my);
    svv += (vs[k] - mv) * (vs[k] - mv);
  }
  const double slope = sxy / sxx;
  const double r2 = sxy * sxy / (sxx * svv);
  EXPECT_GT(r2, 0.95) << "core velocity profile is not linear";
  EXPECT_GT(slope, 0.3 * u / (y_t - y_b)) << "the shear did not reach the core";
  EXPECT_LT(slope, 2.0 * u / (y_t - y_b));

  // The top wall carries P A. Over a window [t1, t2] Newton gives
  // M_w (v(t2) - v(t1)) = integral of F_y dt - P A (t2 - t1); a bed still
  // settling changes the wall's momentum, so that part is taken out.
  std::size_t k1 = 1;
  const double t0 = walls.front().time;
  while (k1 + 1 < walls.size() && walls[k1].time < t0 + 0.25 * (walls.back().time - t0)) ++k1;
  ASSERT_GE(walls.size(), 3u);
  const std::size_t k2 = walls.size() - 2;
  ASSERT_GT(k2, k1 + 10);
  auto vy = [&](std::size_t k) {
    return (walls[k + 1].top_position.y() - walls[k - 1].top_position.y()) /
           (walls[k + 1].time - walls[k - 1].time);
  };
  double impulse = 0.0;
  for (std::size_t k = k1; k < k2; ++k)
    impulse += 0.5 * (walls[k].top_force.y() + walls[k + 1].top_force.y()) *
               (walls[k + 1].time - walls[k].time);
  const double window = walls[k2].time - walls[k1].time;
  const double mean_force = impulse / window;
  const double carried = mean_force - q.top_wall_mass * (vy(k2) - vy(k1)) / window;
  EXPECT_NEAR(carried, q.load, 0.05 * q.load);

  // Intruders sink once gravity acts on them.
  ASSERT_GE(intruder_y.size(), 3u);
  const Timing timing = r.timing();
  std::printf("ranks %d: profile R^2 %.4f, slope %.3f 1/s (U/h %.3f), top wall force %.4f N "
              "(%.4f N without its momentum change) for a load of %.4f N, intruders %.2f d lower, "
              "%lld steps, loop %.3f s = %.3g s/step, %.3g particle-steps/s\n",
              timing.ranks, r2, slope, u / (y_t - y_b), mean_force, carried, q.load,
              (intruder_y.front() - intruder_y.back()) / d, static_cast<long long>(timing.steps),
              timing.loop_seconds, timing.loop_seconds / static_cast<double>(timing.steps),
              static_cast<double>(timing.steps) * static_cast<double>(p.size()) / timing.loop_seconds);
  EXPECT_LT(intruder_y.back(), intruder_y.front() - 0.2 * d);
}

TEST(LiggghtsShear, QuickCaseEndToEnd) {
  ASSERT_TRUE(make_engine("liggghts")->probe().runnable);
  // Shortened: a strain of 0.25 without and 1.25 with gravity.
  check_shear(run_quick(1, 0.25, 1.5));
}

TEST(LiggghtsShear, QuickCaseOnTwoRanks) {
  ASSERT_TRUE(make_engine("liggghts")->probe().runnable);
  // Two ranks on a 2-core machine whose second core is contended run
  // several times slower than one: a shorter window keeps the test short.
  check_shear(run_quick(2, 0.1, 0.75));
}

}  // namespace
}  // namespace dembench
