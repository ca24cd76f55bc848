#pragma once
// Small builders shared by the tests: two-body collisions and material sets.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rdem/contact_law.hpp"
#include "rdem/shear_cell.hpp"
#include "rdem/simulation.hpp"

namespace rdem::test {

// Chung & Ooi (2011) test materials.
inline Material glass() { return Material{48e9, 0.20, 0.0}; }
inline Material limestone() { return Material{20e9, 0.25, 0.0}; }
inline constexpr double kGlassDensity = 2800.0;
inline constexpr double kLimestoneDensity = 2500.0;

inline double sphere_mass(double r, double rho) { return 4.0 / 3.0 * law::kPi * r * r * r * rho; }

// Hertz theory for a head-on impact at relative speed v (design §9).
struct Hertz {
  double t_c, delta_max, f_max;
};
inline Hertz hertz_theory(double m_eff, double r_eff, double y_eff, double v) {
  Hertz h{};
  h.delta_max = std::pow(15.0 * m_eff * v * v / (16.0 * y_eff * std::sqrt(r_eff)), 0.4);
  h.f_max = 4.0 / 3.0 * y_eff * std::sqrt(r_eff) * std::pow(h.delta_max, 1.5);
  h.t_c = 2.87 * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
  return h;
}

struct Body {
  double radius;
  double density;
  int material;
  std::array<double, 3> x;
  std::array<double, 3> v;
  std::array<double, 3> w{0.0, 0.0, 0.0};
  Group group = Group::free;
};

inline Simulation make_sim(const std::vector<Body>& bodies, std::vector<Material> materials,
                           double restitution, double dt, double skin) {
  Config c;
  c.periodic_x = false;
  c.periodic_z = false;
  c.dt = dt;
  c.skin = skin;
  c.restitution = restitution;
  c.materials = std::move(materials);
  std::vector<ParticleInit> p;
  for (const auto& b : bodies) {
    ParticleInit q;
    q.x = b.x;
    q.v = b.v;
    q.w = b.w;
    q.radius = b.radius;
    q.density = b.density;
    q.material = b.material;
    q.group = b.group;
    p.push_back(q);
  }
  return Simulation(c, p);
}

// Outcome of one two-body impact, particle 0 against particle 1.
struct ImpactRecord {
  double contact_time = 0.0;  // duration of positive overlap
  double max_overlap = 0.0;
  double max_force = 0.0;     // normal force magnitude
  std::array<double, 3> v0_after{}, v1_after{}, w0_after{};
};

inline ImpactRecord run_impact(Simulation& sim, long long max_steps) {
  ImpactRecord r;
  bool touched = false;
  long long touching_steps = 0;
  sim.setup();
  for (long long k = 0; k < max_steps; ++k) {
    sim.step(true);
    const auto& c = sim.contacts();
    if (!c.empty()) {
      touched = true;
      ++touching_steps;
      r.max_overlap = std::max(r.max_overlap, c[0].overlap);
      const auto& f = c[0].fn;
      r.max_force = std::max(r.max_force, std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
    } else if (touched) {
      break;
    }
  }
  r.contact_time = static_cast<double>(touching_steps) * sim.config().dt;
  const auto v = sim.velocities();
  const auto w = sim.angular_velocities();
  r.v0_after = v[0];
  r.v1_after = v[1];
  r.w0_after = w[0];
  return r;
}

// A 6 d x 4 d x 5 d acetate bed with three steel intruders (material 1),
// loose, as the shear-cell builder leaves it: the small cell the build and
// relaxation tests share.
inline ShearCellSpec small_shear_cell(std::uint64_t seed) {
  ShearCellSpec s;
  const double d = 0.009;
  s.lx = 6 * d;
  s.lz = 4 * d;
  s.mean_radius = d / 2;
  s.radius_spread = 0.1;
  s.bed_height = 5 * d;
  s.wall_radius = d / 2;
  s.fin_spacing = 3 * d;
  s.bed_count = bed_count_for(s.lx, s.lz, s.bed_height, s.mean_radius, 0.1, 0.6);
  s.intruder_count = 3;
  s.intruder_top_clearance = 1 * d;
  s.bed_material = 0;
  s.intruder_material = 1;
  s.wall_material = 0;
  s.bed_density = 1300;
  s.intruder_density = 7900;
  s.wall_density = 1300;
  s.seed = seed;
  return s;
}

// The small cell's simulation: acetate and steel at E/100, dt 1e-5 s, skin
// 0.1 d, and a top wall loaded to 78 Pa with the mass that the load weighs.
inline Config small_shear_cell_config(const ShearCellSpec& s) {
  Config c;
  c.lx = s.lx;
  c.lz = s.lz;
  c.materials = {Material{2.9e7, 0.43, 0.3}, Material{1.93e9, 0.29, 0.3}};
  c.restitution = 0.9;
  c.dt = 1e-5;
  c.skin = 0.1 * 0.009;
  c.top_load = 78.0 * s.lx * s.lz;
  c.top_mass = c.top_load / 9.81;
  return c;
}

}  // namespace rdem::test
