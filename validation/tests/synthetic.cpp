#include "synthetic.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace dembench::validation::testing {
namespace {

void add_wall(Trajectory& t, ParticleKind kind, double y, const SyntheticShear& s,
              std::vector<Vec3>& pos) {
  const auto nx = static_cast<int>(s.cells_x), nz = static_cast<int>(s.cells_z);
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      t.particles.id.push_back(static_cast<std::int64_t>(t.particles.id.size()));
      t.particles.kind.push_back(kind);
      t.particles.radius.push_back(0.5 * s.d);
      t.particles.density.push_back(s.rho_light);
      t.particles.material.push_back(0);
      pos.emplace_back((i + 0.5) * s.d, y, (k + 0.5) * s.d);
    }
  // One fin per wall, one sphere high, on the inside: must not move the surface.
  const double fin_y = kind == ParticleKind::wall_bottom ? y + s.d : y - s.d;
  for (int k = 0; k < nz; ++k) {
    t.particles.id.push_back(static_cast<std::int64_t>(t.particles.id.size()));
    t.particles.kind.push_back(kind);
    t.particles.radius.push_back(0.5 * s.d);
    t.particles.density.push_back(s.rho_light);
    t.particles.material.push_back(0);
    pos.emplace_back(0.5 * s.d, fin_y, (k + 0.5) * s.d);
  }
}

}  // namespace

std::vector<double> intruder_speeds(const SyntheticShear& s) {
  std::mt19937_64 rng(s.seed * 7919 + 1);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<double> v;
  for (int i = 0; i < s.intruders; ++i) v.push_back(s.sink_speed * (1.0 + s.sink_spread * n01(rng)));
  return v;
}

double weight_per_area(const SyntheticShear& s) {
  const double r = 0.5 * s.d;
  const double m = s.rho_heavy * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double g_net = 9.81 * (1.0 - s.rho_light / s.rho_heavy);
  return s.intruders * m * g_net / (s.cells_x * s.d * s.cells_z * s.d);
}

RunInfo info_for(const SyntheticShear& s) {
  RunInfo r;
  r.engine = "synthetic";
  r.engine_version = "synthetic-1.0";
  r.case_name = "synthetic";
  r.case_sha256.assign(4, '0');
  r.diameter = s.d;
  r.rho_light = s.rho_light;
  r.rho_heavy = s.rho_heavy;
  r.g = 9.81;
  r.lx = s.cells_x * s.d;
  r.lz = s.cells_z * s.d;
  r.preshear_time = s.t0;
  r.pressure_setpoint = s.pressure - 0.5 * weight_per_area(s);
  return r;
}

namespace {

// Where every row rests, which rows are the intruders and where the walls begin.
struct Layout {
  std::vector<Vec3> base;
  std::vector<std::size_t> intruders;
  std::size_t first_wall = 0;
};

void add_bed(Trajectory& t, const SyntheticShear& s, double h, std::mt19937_64& rng,
             std::uniform_real_distribution<double>& u01, std::vector<Vec3>& base) {
  const double r = 0.5 * s.d;
  for (long long i = 0; i < s.bed_particles; ++i) {
    t.particles.id.push_back(i);
    t.particles.kind.push_back(ParticleKind::bed);
    t.particles.radius.push_back(r * (0.9 + 0.2 * u01(rng)));
    t.particles.density.push_back(s.rho_light);
    t.particles.material.push_back(0);
    base.emplace_back(u01(rng) * t.box.lx, r + u01(rng) * (h - 2 * r), u01(rng) * t.box.lz);
  }
}

// Returns the intruders' rows.
std::vector<std::size_t> add_intruders(Trajectory& t, const SyntheticShear& s, double h,
                                       std::mt19937_64& rng,
                                       std::uniform_real_distribution<double>& u01,
                                       std::vector<Vec3>& base) {
  const double r = 0.5 * s.d;
  std::vector<std::size_t> intr;
  for (int i = 0; i < s.intruders; ++i) {
    intr.push_back(t.particles.id.size());
    t.particles.id.push_back(static_cast<std::int64_t>(t.particles.id.size()));
    t.particles.kind.push_back(ParticleKind::intruder);
    t.particles.radius.push_back(r);
    t.particles.density.push_back(s.rho_heavy);
    t.particles.material.push_back(1);
    base.emplace_back(u01(rng) * t.box.lx, h - 3 * s.d - u01(rng) * 2 * s.d, u01(rng) * t.box.lz);
  }
  return intr;
}

Frame synthetic_frame(const Trajectory& t, const SyntheticShear& s, const Layout& layout,
                      const std::vector<double>& speeds, std::size_t f, double h,
                      std::mt19937_64& rng, std::normal_distribution<double>& n01) {
  const auto& base = layout.base;
  const auto& intr = layout.intruders;
  const std::size_t n = t.particles.id.size();
  Frame fr;
  fr.time = s.t0 + static_cast<double>(f) * s.frame_dt;
  const double rate = fr.time < s.t_transient ? s.transient_factor * s.shear_rate : s.shear_rate;
  fr.position = base;
  fr.velocity.assign(n, Vec3::Zero());
  fr.angular_velocity.assign(n, Vec3::Zero());
  const double elapsed = fr.time - s.t0;
  const double duration = static_cast<double>(s.frames - 1) * s.frame_dt;
  const double stretch = 1.0 + s.swell * (elapsed / duration - 0.5);
  for (std::size_t i = 0; i < n; ++i) {
    if (t.particles.kind[i] == ParticleKind::bed) {
      // Particles wander in x only, so the y-structure (and phi) is fixed.
      fr.position[i].x() = std::fmod(base[i].x() + rate * base[i].y() * elapsed, t.box.lx);
      const double y = base[i].y(), mid = 0.5 * h;
      const double profile = s.upper_shear_rate > 0.0 && y > mid
                                 ? rate * mid + s.upper_shear_rate * (y - mid)
                                 : rate * y;
      fr.velocity[i].x() = profile + s.velocity_noise * n01(rng);
    } else if (t.particles.kind[i] == ParticleKind::wall_top) {
      fr.velocity[i].x() = rate * h;
    }
  }
  for (int k = 0; k < s.intruders; ++k) {
    const std::size_t i = intr[static_cast<std::size_t>(k)];
    fr.position[i].y() = base[i].y() - speeds[static_cast<std::size_t>(k)] * elapsed +
                         s.position_noise_d * s.d * n01(rng);
    fr.velocity[i].y() = -speeds[static_cast<std::size_t>(k)];
  }
  // Swelling about the bottom wall's surface (y = 0): walls, bed and
  // intruders all move with the gap.
  if (s.swell != 0.0)
    for (std::size_t i = 0; i < n; ++i) {
      const ParticleKind kind = t.particles.kind[i];
      if (kind == ParticleKind::wall_top) fr.position[i].y() += h * (stretch - 1.0);
      else if (kind != ParticleKind::wall_bottom) fr.position[i].y() *= stretch;
    }
  return fr;
}

// The ring contact set described at make_shear_trajectory (synthetic.hpp).
ContactList ring_contacts(const SyntheticShear& s, const Layout& layout) {
  ContactList cl;
  const auto add = [&](std::size_t a, std::size_t b, double ov) {
    cl.pair.push_back({static_cast<std::int64_t>(a), static_cast<std::int64_t>(b)});
    cl.overlap.push_back(ov);
    cl.force_normal.emplace_back(0.0, 1.0, 0.0);
    cl.force_tangential.push_back(Vec3::Zero());
  };
  const auto nb = static_cast<std::size_t>(s.bed_particles);
  for (std::size_t i = 0; i < nb; ++i) {
    add(i, (i + 1) % nb, 1e-5);
    add((i + 2) % nb, i, -1e-6);
    add(layout.intruders.front(), i, 2e-5);
    add(i, layout.first_wall, 0.0);
  }
  return cl;
}

// Wall samples twice as often as frames.
void add_wall_samples(Trajectory& t, const SyntheticShear& s, double h, std::mt19937_64& rng,
                      std::normal_distribution<double>& n01) {
  const double r = 0.5 * s.d;
  const double area = t.box.lx * t.box.lz;
  for (std::size_t k = 0; k < 2 * s.frames; ++k) {
    WallSample w;
    w.time = s.t0 + static_cast<double>(k) * 0.5 * s.frame_dt;
    const auto noisy = [&](double v) { return v * (1.0 + s.force_noise * n01(rng)); };
    const double half_weight = 0.5 * weight_per_area(s);
    w.top_position = Vec3(0.0, h + r, 0.0);
    w.top_force = Vec3(-noisy(s.tau_top * area),
                       s.top_force_factor * noisy((s.pressure - half_weight) * area), 0.0);
    w.bottom_force = Vec3(noisy(s.tau_bottom * area), -noisy((s.pressure + half_weight) * area), 0.0);
    t.walls.push_back(w);
  }
}

}  // namespace

Trajectory make_shear_trajectory(const SyntheticShear& s) {
  Trajectory t;
  t.header.engine = "synthetic";
  t.box.lx = s.cells_x * s.d;
  t.box.lz = s.cells_z * s.d;
  const double h = s.bed_height_d * s.d;
  t.box.y_min = -s.d;
  t.box.y_max = h + s.d;
  // One generator for the whole trajectory, drawn in a fixed order: placement, frames, walls.
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double r = 0.5 * s.d;
  Layout layout;
  add_bed(t, s, h, rng, u01, layout.base);
  const std::vector<double> speeds = intruder_speeds(s);
  layout.intruders = add_intruders(t, s, h, rng, u01, layout.base);
  layout.first_wall = t.particles.id.size();
  add_wall(t, ParticleKind::wall_bottom, -r, s, layout.base);
  add_wall(t, ParticleKind::wall_top, h + r, s, layout.base);
  t.particles.material_names = {"light", "heavy"};

  for (std::size_t f = 0; f < s.frames; ++f) {
    if (s.contacts) t.contacts.push_back(ring_contacts(s, layout));
    t.frames.push_back(synthetic_frame(t, s, layout, speeds, f, h, rng, n01));
  }
  add_wall_samples(t, s, h, rng, n01);
  t.timing.dt = 1e-5;
  return t;
}

}  // namespace dembench::validation::testing
