#include "reference_mapping.hpp"

#include <fmt/format.h>

#include <utility>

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

namespace {

std::vector<rdem::Material> to_rdem(const std::vector<PlanMaterial>& ms) {
  std::vector<rdem::Material> out;
  for (const auto& m : ms) out.push_back({m.youngs, m.poisson, m.friction});
  return out;
}

}  // namespace

std::vector<rdem::Material> materials(const Case& c) { return to_rdem(plan_materials(c, material_names(c))); }
std::vector<rdem::Material> materials(const RunPlan& plan) { return to_rdem(plan.materials); }

namespace {

// The periodic shear cell with its top wall free under the load in both
// boundaries: a constant-volume gap is frozen only at the end of the
// pre-shear (design §3, run_shear_stages). No gravity: the stages set it.
rdem::Config periodic_shear(const Box& box, double dt, double skin, double restitution,
                            std::vector<rdem::Material> mats, double load, double mass, int threads) {
  rdem::Config cfg;
  cfg.lx = box.lx;
  cfg.lz = box.lz;
  cfg.periodic_x = true;
  cfg.periodic_z = true;
  cfg.dt = dt;
  cfg.skin = skin;
  cfg.restitution = restitution;
  cfg.materials = std::move(mats);
  cfg.top_mode = rdem::TopWallMode::free_y;
  cfg.top_load = load;
  cfg.top_mass = mass;
  cfg.threads = threads;
  return cfg;
}

}  // namespace

rdem::Config shear_config(const Case& c, int threads) {
  const DerivedQuantities q = derive(c);
  Box box;
  box.lx = c.shear.geometry.box_x;
  box.lz = c.shear.geometry.box_z;
  return periodic_shear(box, q.dt, shear_skin(c), c.contact.restitution, materials(c), q.load,
                        q.top_wall_mass, threads);
}

// The plan's law: reference_dem's own (the common law) unless the case names YADE's.
rdem::ContactLaw contact_law(const RunPlan& plan) {
  return plan.law == "yade" ? rdem::ContactLaw::yade : rdem::ContactLaw::liggghts;
}

rdem::Config shear_config(const RunPlan& plan, const Box& box, int threads) {
  rdem::Config cfg = periodic_shear(box, plan.dt, plan.skin, plan.restitution, materials(plan),
                                    plan.load, plan.top_wall_mass, threads);
  cfg.law = contact_law(plan);
  return cfg;
}

rdem::Config collision_config(const RunPlan& plan) {
  rdem::Config cfg;
  cfg.periodic_x = false;
  cfg.periodic_z = false;
  cfg.dt = plan.dt;
  cfg.skin = plan.skin;
  cfg.restitution = plan.restitution;
  cfg.law = contact_law(plan);
  cfg.materials = materials(plan);
  cfg.threads = 1;
  return cfg;
}

rdem::ShearStages shear_stages(const RunPlan& plan) {
  rdem::ShearStages st;
  st.top_velocity = plan.top_velocity;
  st.constant_volume = plan.constant_volume;
  st.production_gravity = {plan.bed_gravity, plan.intruder_gravity};
  st.preshear_steps = plan.preshear_steps;
  st.production_steps = plan.production_steps;
  st.frame_every = plan.frame_every;
  st.wall_every = plan.wall_every;
  st.contacts = plan.contacts;
  st.write = plan.write_output;
  st.stop_enabled = plan.stop_height.has_value();
  st.stop_height = plan.stop_height.value_or(0.0);
  return st;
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
