// Every derived number of a case, in one place (cases/SCHEMA.md, "Derived").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "dembench/case.hpp"
#include "dembench/run_plan.hpp"

namespace dembench {

const char* to_string(GravityMode m) {
  switch (m) {
    case GravityMode::modified: return "modified";
    case GravityMode::intruder_weight: return "intruder_weight";
    case GravityMode::full: return "full";
  }
  return "?";
}

const std::vector<std::string>& known_contact_laws() {
  static const std::vector<std::string> laws{"liggghts", "yade", "lammps"};
  return laws;
}

double bed_gravity(GravityMode m, double g) { return m == GravityMode::full ? g : 0.0; }

double intruder_gravity(GravityMode m, double g, double rho_light, double rho_heavy) {
  return m == GravityMode::modified ? g * (1.0 - rho_light / rho_heavy) : g;
}

namespace {

double sphere_mass(double density, double radius) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// Shortest Hertz contact time among all pairs of the given materials, for
// particles of radius r colliding at speed v (walls are particles too).
double shortest_contact_time(const Case& c, const std::vector<std::string>& names, double r, double v) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& a : names)
    for (const auto& b : names) {
      const auto& ma = c.materials.at(a);
      const auto& mb = c.materials.at(b);
      const double m1 = sphere_mass(ma.density, r), m2 = sphere_mass(mb.density, r);
      const double m_eff = m1 * m2 / (m1 + m2);
      const double y = effective_youngs(ma, mb, c.contact.stiffness_scale);
      t = std::min(t, hertz_contact_time(m_eff, r / 2.0, y, v));
    }
  return t;
}

DerivedQuantities derive_shear(const Case& c) {
  const auto& sc = c.shear;
  DerivedQuantities q;
  const double d = sc.geometry.diameter;
  const double r = d / 2.0;
  q.mean_radius = r;
  const auto& bed = c.materials.at(sc.particles.bed_material);
  q.particle_mass_bed = sphere_mass(bed.density, r);
  q.effective_modulus_bed = effective_youngs(bed, bed, c.contact.stiffness_scale);
  q.impact_speed = sc.time.impact_speed > 0 ? sc.time.impact_speed : sc.driving.top_velocity;
  const std::set<std::string> used{sc.particles.bed_material, sc.particles.intruder_material,
                                   sc.particles.wall_material};
  const std::vector<std::string> names(used.begin(), used.end());
  q.hertz_contact_time = shortest_contact_time(c, names, r, q.impact_speed);
  const double r_min = r * (1.0 - sc.geometry.radius_spread);
  q.rayleigh_time = std::numeric_limits<double>::infinity();
  for (const auto& n : names)
    q.rayleigh_time = std::min(q.rayleigh_time, rayleigh_time(r_min, c.materials.at(n), c.contact.stiffness_scale));
  q.dt_stability_bound = 0.2 * q.rayleigh_time;
  q.dt = sc.time.dt > 0 ? sc.time.dt
                        : std::min(sc.time.dt_fraction * q.hertz_contact_time, q.dt_stability_bound);
  q.wall_area = sc.geometry.box_x * sc.geometry.box_z;
  q.load = sc.driving.pressure * q.wall_area;
  q.top_wall_mass = q.load / sc.gravity.g;
  q.rigidity_kappa = std::pow(q.effective_modulus_bed / sc.driving.pressure, 2.0 / 3.0);
  q.gap = sc.geometry.bed_height;
  q.nominal_shear_rate = sc.driving.top_velocity / q.gap;
  q.preshear_time = sc.protocol.preshear_strain / q.nominal_shear_rate;
  q.production_time_max = (sc.protocol.max_strain - sc.protocol.preshear_strain) / q.nominal_shear_rate;
  // Mean of r^3 for a radius uniform in [(1-s) r, (1+s) r] is r^3 (1 + s^2).
  const double s = sc.geometry.radius_spread;
  const double mean_volume = 4.0 / 3.0 * std::numbers::pi * r * r * r * (1.0 + s * s);
  q.estimated_bed_particles = std::llround(0.6 * q.wall_area * q.gap / mean_volume);
  const double dw = sc.geometry.wall_sphere_diameter;
  const auto per_row_x = static_cast<long long>(std::floor(sc.geometry.box_x / dw + 1e-9));
  const auto per_row_z = static_cast<long long>(std::floor(sc.geometry.box_z / dw + 1e-9));
  const long long fins = sc.geometry.fin_spacing > 0
      ? static_cast<long long>(std::floor(sc.geometry.box_x / sc.geometry.fin_spacing + 1e-9)) : 0;
  q.wall_particles = 2 * (per_row_x * per_row_z + fins * per_row_z);
  q.skin = sc.time.skin;
  q.bed_gravity = bed_gravity(sc.gravity.mode, sc.gravity.g);
  q.intruder_gravity = intruder_gravity(sc.gravity.mode, sc.gravity.g, bed.density,
                                        c.materials.at(sc.particles.intruder_material).density);
  return q;
}

DerivedQuantities derive_collision(const Case& c) {
  const auto& col = c.collision;
  DerivedQuantities q;
  const auto& ma = c.materials.at(col.a.material);
  const auto& mb = c.materials.at(col.b.material);
  const double ra = col.a.radius;
  const double m1 = sphere_mass(ma.density, ra);
  double r_eff = 0.0, m_eff = 0.0;
  if (col.b_is_wall) {
    // A wall sphere of radius R_w >> R: R* -> R (to 1 part in R_w/R) and the
    // wall keeps its own (huge) mass, so m* -> m.
    const double rb = col.wall_radius;
    const double m2 = sphere_mass(mb.density, rb);
    r_eff = ra * rb / (ra + rb);
    m_eff = m1 * m2 / (m1 + m2);
  } else {
    const double rb = col.b.radius;
    const double m2 = sphere_mass(mb.density, rb);
    r_eff = ra * rb / (ra + rb);
    m_eff = m1 * m2 / (m1 + m2);
  }
  const Eigen::Vector3d rel = col.a.velocity - (col.b_is_wall ? Eigen::Vector3d::Zero() : col.b.velocity);
  q.relative_speed = std::max(rel.x(), 1e-12);
  q.impact_speed = q.relative_speed;
  q.mean_radius = ra;
  q.particle_mass_bed = m1;
  q.effective_modulus_bed = effective_youngs(ma, mb, c.contact.stiffness_scale);
  q.hertz_contact_time = hertz_contact_time(m_eff, r_eff, q.effective_modulus_bed, q.relative_speed);
  const double r_min = col.b_is_wall ? ra : std::min(ra, col.b.radius);
  q.rayleigh_time = std::min(rayleigh_time(r_min, ma, c.contact.stiffness_scale),
                             rayleigh_time(r_min, mb, c.contact.stiffness_scale));
  q.dt_stability_bound = 0.2 * q.rayleigh_time;
  q.dt = col.dt > 0 ? col.dt : std::min(col.dt_fraction * q.hertz_contact_time, q.dt_stability_bound);
  q.collision_duration = col.duration > 0 ? col.duration
                                          : col.gap / q.relative_speed + 3.0 * q.hertz_contact_time;
  return q;
}

}  // namespace

DerivedQuantities derive(const Case& c) {
  return c.kind == CaseKind::shear ? derive_shear(c) : derive_collision(c);
}

std::string describe(const Case& c, const DerivedQuantities& q) {
  std::string out = fmt::format("case '{}' ({})\n", c.name, c.kind == CaseKind::shear ? "shear cell" : "collision");
  auto row = [&](const char* name, double v, const char* unit) {
    out += fmt::format("  {:<34} {:>14.6g} {}\n", name, v, unit);
  };
  row("stiffness scale", c.contact.stiffness_scale, "");
  row("restitution e", c.contact.restitution, "");
  row("Hertz contact time t_c", q.hertz_contact_time, "s");
  row("impact speed for t_c", q.impact_speed, "m/s");
  row("Rayleigh time (smallest)", q.rayleigh_time, "s");
  row("time step dt", q.dt, "s");
  row("dt stability bound (0.2 T_R)", q.dt_stability_bound, "s");
  if (c.kind == CaseKind::shear) {
    row("mean diameter d", 2.0 * q.mean_radius, "m");
    row("effective modulus Y* (bed)", q.effective_modulus_bed, "Pa");
    row("rigidity kappa = (Y*/P)^(2/3)", q.rigidity_kappa, "");
    row("wall area A = Lx Lz", q.wall_area, "m^2");
    row("load P A", q.load, "N");
    row("top wall mass P A / g", q.top_wall_mass, "kg");
    row("gap h (nominal)", q.gap, "m");
    row("nominal shear rate U / h", q.nominal_shear_rate, "1/s");
    row("pre-shear time", q.preshear_time, "s");
    row("production time (at most)", q.production_time_max, "s");
    row("steps (pre-shear + production)", static_cast<double>(steps_for(q.preshear_time, q.dt) +
                                                                steps_for(q.production_time_max, q.dt)), "");
    row("bed particles (estimate, phi 0.6)", static_cast<double>(q.estimated_bed_particles), "");
    row("wall particles", static_cast<double>(q.wall_particles), "");
    row("neighbour skin", q.skin, "m");
    row("production gravity, intruders", q.intruder_gravity, "m/s^2");
    row("production gravity, bed", q.bed_gravity, "m/s^2");
  } else {
    row("relative normal speed", q.relative_speed, "m/s");
    row("duration", q.collision_duration, "s");
    row("steps", std::ceil(q.collision_duration / q.dt), "");
  }
  return out;
}

}  // namespace dembench
