// The two-body state of a particle-level test (design §9): body a at the origin,
// body b on the +x axis at a surface gap, so every engine starts from the same
// numbers. A wall is a fixed sphere of very large radius (cases/SCHEMA.md).
#include <fmt/format.h>

#include "dembench/engine.hpp"
#include "dembench/error.hpp"

namespace dembench {

State make_collision_state(const Case& c) {
  if (c.kind != CaseKind::collision)
    throw CaseError({{c.source_path.string(), 0, "case.kind",
                      "a collision state can only be made from a collision case."}});
  const auto& col = c.collision;
  State s;
  s.header.case_name = c.name;
  s.header.case_sha256 = c.sha256();
  s.header.case_text = c.source_text;
  s.header.engine = "state";
  s.header.engine_version = "";
  std::vector<std::string> names;
  for (const auto& [name, m] : c.materials) names.push_back(name);
  auto index_of = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<std::int32_t>(i);
    throw CaseError({{c.source_path.string(), 0, "collision.*.material",
                      fmt::format("material '{}' is not defined.", name)}});
  };
  const double ra = col.a.radius;
  const double rb = col.b_is_wall ? col.wall_radius : col.b.radius;
  auto& p = s.particles;
  p.material_names = names;
  p.id = {0, 1};
  p.kind = {ParticleKind::bed, col.b_is_wall ? ParticleKind::wall_bottom : ParticleKind::bed};
  p.radius = {ra, rb};
  p.density = {c.materials.at(col.a.material).density, c.materials.at(col.b.material).density};
  p.material = {index_of(col.a.material), index_of(col.b.material)};
  Frame f;
  f.time = 0.0;
  f.position = {Vec3::Zero(), Vec3(ra + rb + col.gap, 0.0, 0.0)};
  f.velocity = {col.a.velocity, col.b_is_wall ? Vec3::Zero() : col.b.velocity};
  f.angular_velocity = {col.a.angular_velocity,
                        col.b_is_wall ? Vec3::Zero() : col.b.angular_velocity};
  s.frames.push_back(std::move(f));
  s.contacts.emplace_back();
  s.box.periodic_x = false;
  s.box.periodic_z = false;
  const double extent = 4.0 * std::max(ra, col.b_is_wall ? ra : rb);
  s.box.lx = 0.0;
  s.box.lz = 0.0;
  s.box.y_min = -extent;
  s.box.y_max = extent;
  return s;
}

}  // namespace dembench
