#pragma once
// Binary-collision cases built in code (design §9 materials) and the two
// measurements every collision test needs, taken from the common trajectory.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::yade_test {

inline Material glass() { return {"glass", 2800.0, 48e9, 0.20, 0.3}; }
inline Material limestone() { return {"limestone", 2500.0, 20e9, 0.25, 0.3}; }

struct CollisionSpec {
  Material a = glass();
  Material b = glass();
  double ra = 0.010;
  double rb = 0.010;
  bool wall = false;
  Vec3 va = Vec3(5.0, 0.0, 0.0);
  Vec3 vb = Vec3(-5.0, 0.0, 0.0);
  double restitution = 0.9;
};

inline Case collision_case(const CollisionSpec& s) {
  Case c;
  c.kind = CaseKind::collision;
  c.name = fmt::format("yade_collision_{}_{}_{}", s.a.name, s.wall ? "wall" : s.b.name, s.restitution);
  c.source_text = fmt::format("# built in code by the YADE adapter tests: {} ra={} rb={} va=({},{},{}) e={}\n",
                              c.name, s.ra, s.rb, s.va.x(), s.va.y(), s.va.z(), s.restitution);
  c.materials[s.a.name] = s.a;
  c.materials[s.b.name] = s.b;
  c.contact.restitution = s.restitution;
  c.contact.stiffness_scale = 1.0;
  c.collision.a = {s.a.name, s.ra, s.va, Vec3::Zero()};
  c.collision.b = {s.b.name, s.wall ? 0.0 : s.rb, s.wall ? Vec3::Zero() : s.vb, Vec3::Zero()};
  c.collision.b_is_wall = s.wall;
  c.collision.wall_radius = s.wall ? 1000.0 * s.ra : 0.0;
  c.collision.gap = 0.01 * s.ra;
  c.collision.dt_fraction = 0.002;
  return c;
}

struct CollisionMeasure {
  double restitution = 0.0;        // -(normal relative velocity after)/(before)
  double force_contact_time = 0.0; // time with a non-zero normal force
  double overlap_contact_time = 0.0;
  Vec3 final_velocity_a = Vec3::Zero();
  Vec3 final_angular_velocity_a = Vec3::Zero();
};

// Frames are written every step, so a frame count times dt is a duration.
inline CollisionMeasure measure_collision(const Trajectory& t) {
  CollisionMeasure m;
  const auto& first = t.frames.front();
  const auto& last = t.frames.back();
  const double before = (first.velocity[1] - first.velocity[0]).x();
  const double after = (last.velocity[1] - last.velocity[0]).x();
  m.restitution = -after / before;
  const double dt = t.frames.size() > 1 ? t.frames[1].time - t.frames[0].time : 0.0;
  long long with_force = 0, with_overlap = 0;
  for (const auto& cl : t.contacts) {
    if (cl.size() == 0) continue;
    if (cl.overlap[0] > 0) ++with_overlap;
    if (cl.force_normal[0].norm() > 0) ++with_force;
  }
  m.force_contact_time = static_cast<double>(with_force) * dt;
  m.overlap_contact_time = static_cast<double>(with_overlap) * dt;
  m.final_velocity_a = last.velocity[0];
  m.final_angular_velocity_a = last.angular_velocity[0];
  return m;
}

// Hertz contact time for the normal approach speed of a case (design §9).
inline double hertz_time(const Case& c) {
  const auto& col = c.collision;
  const Material& ma = c.materials.at(col.a.material);
  const Material& mb = c.materials.at(col.b.material);
  const double rb = col.b_is_wall ? col.wall_radius : col.b.radius;
  const double vol = 4.0 / 3.0 * 3.14159265358979323846;
  const double m1 = ma.density * vol * std::pow(col.a.radius, 3);
  const double m2 = mb.density * vol * std::pow(rb, 3);
  const double m_eff = m1 * m2 / (m1 + m2);
  const double r_eff = col.a.radius * rb / (col.a.radius + rb);
  const double v = (col.a.velocity - col.b.velocity).x();
  return hertz_contact_time(m_eff, r_eff, effective_youngs(ma, mb, c.contact.stiffness_scale), v);
}

}  // namespace dembench::yade_test
