#include "synthetic.hpp"

#include <cmath>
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
  return r;
}

Trajectory make_shear_trajectory(const SyntheticShear& s) {
  Trajectory t;
  t.header.engine = "synthetic";
  t.box.lx = s.cells_x * s.d;
  t.box.lz = s.cells_z * s.d;
  const double h = s.bed_height_d * s.d;
  t.box.y_min = -s.d;
  t.box.y_max = h + s.d;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Vec3> base;
  const double r = 0.5 * s.d;
  for (long long i = 0; i < s.bed_particles; ++i) {
    t.particles.id.push_back(i);
    t.particles.kind.push_back(ParticleKind::bed);
    t.particles.radius.push_back(r * (0.9 + 0.2 * u01(rng)));
    t.particles.density.push_back(s.rho_light);
    t.particles.material.push_back(0);
    base.emplace_back(u01(rng) * t.box.lx, r + u01(rng) * (h - 2 * r), u01(rng) * t.box.lz);
  }
  const std::vector<double> speeds = intruder_speeds(s);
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
  const std::size_t first_wall = t.particles.id.size();
  add_wall(t, ParticleKind::wall_bottom, -r, s, base);
  add_wall(t, ParticleKind::wall_top, h + r, s, base);
  t.particles.material_names = {"light", "heavy"};
  const std::size_t n = t.particles.id.size();

  const double area = t.box.lx * t.box.lz;
  for (std::size_t f = 0; f < s.frames; ++f) {
    Frame fr;
    fr.time = s.t0 + static_cast<double>(f) * s.frame_dt;
    const double rate = fr.time < s.t_transient ? s.transient_factor * s.shear_rate : s.shear_rate;
    fr.position = base;
    fr.velocity.assign(n, Vec3::Zero());
    fr.angular_velocity.assign(n, Vec3::Zero());
    const double elapsed = fr.time - s.t0;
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
    if (s.contacts) {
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
        add(intr.front(), i, 2e-5);
        add(i, first_wall, 0.0);
      }
      t.contacts.push_back(cl);
    }
    t.frames.push_back(std::move(fr));
  }
  // Wall samples twice as often as frames.
  for (std::size_t k = 0; k < 2 * s.frames; ++k) {
    WallSample w;
    w.time = s.t0 + static_cast<double>(k) * 0.5 * s.frame_dt;
    const auto noisy = [&](double v) { return v * (1.0 + s.force_noise * n01(rng)); };
    w.top_position = Vec3(0.0, h + r, 0.0);
    w.top_force = Vec3(-noisy(s.tau_top * area), noisy(s.pressure * area), 0.0);
    w.bottom_force = Vec3(noisy(s.tau_bottom * area), -noisy(s.pressure * area), 0.0);
    t.walls.push_back(w);
  }
  t.timing.dt = 1e-5;
  return t;
}

namespace {
Measurement m(double v, double u) {
  Measurement x;
  x.value = v;
  x.uncertainty = u;
  return x;
}
}  // namespace

Criteria fast_criteria() {
  auto c = load_criteria(std::filesystem::path(DEMBENCH_SOURCE_DIR) / "validation" / "criteria.toml");
  c.items.at("transition_exponent_low").numbers["bootstrap"] = 200;
  c.items.at("i_collapse").numbers["bootstrap"] = 40;
  c.items.at("mu_saturation").numbers["bootstrap"] = 40;
  return c;
}

std::vector<Observables> paper_like_campaign(const std::string& engine, double beta_true, bool by_gbar,
                                      std::uint64_t seed, double noise) {
  PaperLaw law;
  law.beta = beta_true;
  return paper_like_campaign(engine, law, by_gbar, seed, noise);
}

std::vector<Observables> paper_like_campaign(const std::string& engine, const PaperLaw& law,
                                             bool by_gbar, std::uint64_t seed, double noise) {
  const double beta_true = law.beta, i_c = law.i_c;
  const std::string tag = std::isfinite(law.kappa) ? "k" + std::to_string(std::lround(law.kappa)) + "-" : "";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double d = 0.009, rho_l = 1300.0, g = 9.81;
  std::vector<Observables> out;
  int id = 0;
  for (double rho : {2.0, 3.0, 6.0})
    for (double p : {78.0, 117.0, 156.0})
      for (int k = 0; k < 8; ++k) {
        const double i = 0.07 * std::pow(1.7 / 0.07, k / 7.0) * (1.0 + 0.04 * (p - 117.0) / 39.0);
        const double gd = i * std::sqrt(p / rho_l) / d;
        const double gbar = gd * std::sqrt(d / g);
        const double z = 2.0 * std::pow(i / i_c, i < i_c ? -1.0 / 3.0 : -1.0);
        const double mu = i < i_c ? 0.35 + 0.08 * std::log(i / i_c) : 0.35;
        const double phi = 0.52 - 0.04 * std::log(i / i_c);
        const double eq9 = z * (rho - 1) * i / (6 * beta_true * std::sqrt(rho));
        // by_gbar: the same law but driven by the I that this shear rate
        // would give at the middle pressure, so vbar_s depends on gamma-bar only.
        const double i_g = gd * d * std::sqrt(rho_l / 117.0);
        const double z_g = 2.0 * std::pow(i_g / i_c, i_g < i_c ? -1.0 / 3.0 : -1.0);
        const double vs = by_gbar ? z_g * (rho - 1) * i_g / (6 * beta_true * std::sqrt(rho)) : eq9;
        Observables o;
        o.run.engine = engine;
        o.run.case_name = tag + "case" + std::to_string(id);
        o.run.case_sha256 = tag + "sha" + std::to_string(id++);
        o.run.rigidity_kappa = law.kappa;
        o.run.stiffness_scale = law.stiffness_scale;
        auto& V = o.values;
        const auto noisy = [&](double v) { return v * (1.0 + noise * n01(rng)); };
        V[obs::density_ratio] = m(rho, 0.0);
        V[obs::inertia_number] = m(i, 0.01 * i);
        V[obs::shear_rate] = m(gd, 0.01 * gd);
        V[obs::shear_rate_dimless] = m(gbar, 0.01 * gbar);
        V[obs::pressure] = m(p, 0.01 * p);
        V[obs::coordination_number] = m(noisy(z), 0.02 * z);
        V[obs::mu_eff] = m(noisy(mu), 0.02 * mu);
        V[obs::packing_fraction] = m(phi * (1 + 0.2 * noise * n01(rng)), 0.002);
        V[obs::segregation_velocity_dimless] = m(noisy(vs), 0.02 * vs);
        V[obs::segregation_velocity] = m(vs * std::sqrt(g * d), 0.02 * vs * std::sqrt(g * d));
        out.push_back(o);
      }
  return out;
}

}  // namespace dembench::validation::testing
