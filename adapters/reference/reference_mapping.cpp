#include "reference_mapping.hpp"

#include <fmt/format.h>

#include "dembench/error.hpp"

#ifndef DEMBENCH_VERSION
#define DEMBENCH_VERSION "unknown"
#endif

namespace dembench::reference {

std::string engine_version() { return DEMBENCH_VERSION; }

std::vector<std::string> material_names(const Case& c) {
  std::vector<std::string> names;
  for (const auto& [name, m] : c.materials) names.push_back(name);
  return names;
}

int material_index(const Case& c, const std::string& name) {
  int k = 0;
  for (const auto& [n, m] : c.materials) {
    if (n == name) return k;
    ++k;
  }
  throw CaseError({{c.source_path.string(), 0, "materials",
                    fmt::format("material '{}' is not defined.", name)}});
}

std::vector<rdem::Material> materials(const Case& c) {
  std::vector<rdem::Material> out;
  for (const auto& [name, m] : c.materials)
    out.push_back({m.youngs_modulus / c.contact.stiffness_scale, m.poisson_ratio, m.friction});
  return out;
}

rdem::Config shear_config(const Case& c, int threads) {
  const auto& sc = c.shear;
  const DerivedQuantities q = derive(c);
  rdem::Config cfg;
  cfg.lx = sc.geometry.box_x;
  cfg.lz = sc.geometry.box_z;
  cfg.periodic_x = true;
  cfg.periodic_z = true;
  cfg.dt = q.dt;
  cfg.skin = q.skin > 0.0 ? q.skin : 0.1 * sc.geometry.diameter;
  cfg.restitution = c.contact.restitution;
  cfg.materials = materials(c);
  // No gravity: the shear protocol sets the production's (run_shear).
  // Free under the load in both boundaries: a constant-volume gap is frozen
  // only at the end of the pre-shear (design §3).
  cfg.top_mode = rdem::TopWallMode::free_y;
  cfg.top_load = q.load;
  cfg.top_mass = q.top_wall_mass;
  cfg.threads = threads;
  return cfg;
}

std::vector<rdem::ParticleInit> particles_from_state(const State& s) {
  if (s.frames.size() != 1)
    throw SchemaError(fmt::format("The initial state must hold exactly one frame, not {}.", s.frames.size()));
  const auto& t = s.particles;
  const auto& f = s.frames[0];
  if (f.position.size() != t.size() || f.velocity.size() != t.size() ||
      f.angular_velocity.size() != t.size())
    throw SchemaError("The initial state's frame does not match its particle table in size.");
  std::vector<rdem::ParticleInit> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto& p = out[i];
    p.x = {f.position[i].x(), f.position[i].y(), f.position[i].z()};
    p.v = {f.velocity[i].x(), f.velocity[i].y(), f.velocity[i].z()};
    p.w = {f.angular_velocity[i].x(), f.angular_velocity[i].y(), f.angular_velocity[i].z()};
    p.radius = t.radius[i];
    p.density = t.density[i];
    p.material = t.material[i];
    switch (t.kind[i]) {
      case ParticleKind::bed: p.group = rdem::Group::free; break;
      case ParticleKind::intruder:
        p.group = rdem::Group::free;
        p.intruder = true;
        break;
      case ParticleKind::wall_bottom: p.group = rdem::Group::frozen; break;
      case ParticleKind::wall_top: p.group = rdem::Group::top_wall; break;
    }
  }
  return out;
}

namespace {
Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

Frame frame_of(const rdem::Simulation& sim) {
  Frame f;
  f.time = sim.time();
  for (const auto& p : sim.positions()) f.position.push_back(vec(p));
  for (const auto& v : sim.velocities()) f.velocity.push_back(vec(v));
  for (const auto& w : sim.angular_velocities()) f.angular_velocity.push_back(vec(w));
  return f;
}

ContactList contacts_of(const rdem::Simulation& sim) {
  ContactList c;
  for (const auto& r : sim.contacts()) {
    c.pair.push_back({r.i, r.j});
    c.overlap.push_back(r.overlap);
    c.force_normal.push_back(vec(r.fn));
    c.force_tangential.push_back(vec(r.ft));
  }
  return c;
}

WallSample wall_sample_of(const rdem::Simulation& sim) {
  WallSample w;
  // The mean since the previous sample (rdem::Hooks::wall).
  const rdem::WallForces f = sim.wall_force_mean();
  w.time = sim.time();
  w.top_position = vec(sim.top_wall_position());
  w.top_force = vec(f.top);
  w.bottom_force = vec(f.bottom);
  return w;
}

Progress progress_of(const rdem::ProgressInfo& p) {
  Progress out;
  out.stage = p.stage;
  out.sim_time = p.sim_time;
  out.sim_time_end = p.sim_time_end;
  out.steps_per_second = p.steps_per_second;
  return out;
}

}  // namespace dembench::reference
