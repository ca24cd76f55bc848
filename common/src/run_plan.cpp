// The run plan (run_plan.hpp): the one place a run's protocol numbers are
// computed. Shear stages and start velocities: run_plan_shear.cpp.
#include "dembench/run_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dembench/error.hpp"
#include "run_plan_detail.hpp"

namespace dembench {

WallPlanes measure_wall_planes(const State& state) {
  const auto& p = state.particles;
  const auto& x = state.frames.at(0).position;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, r_lo = 0.0, r_hi = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = x[i].y();
    if (p.kind[i] == ParticleKind::wall_bottom && y < lo) {
      lo = y;
      r_lo = p.radius[i];
    } else if (p.kind[i] == ParticleKind::wall_top && y > hi) {
      hi = y;
      r_hi = p.radius[i];
    }
  }
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw EngineError(
        "The shear state needs both a bottom wall and a top wall (particle kinds wall_bottom and "
        "wall_top), but one of them has no particle.");
  return {lo + r_lo, hi - r_hi};
}

long long steps_for(double duration, double dt) {
  return duration > 0.0 ? std::max(1LL, std::llround(duration / dt)) : 0LL;
}

std::vector<PlanMaterial> plan_materials(const Case& c, const std::vector<std::string>& names) {
  if (!(c.contact.stiffness_scale > 0.0))
    throw EngineError(fmt::format("Case '{}' has a non-positive stiffness scale ({}).", c.name,
                                  c.contact.stiffness_scale));
  std::vector<PlanMaterial> out;
  for (const auto& name : names) {
    const auto it = c.materials.find(name);
    if (it == c.materials.end())
      throw EngineError(fmt::format("The initial state uses material '{}', which case '{}' does not define.",
                                    name, c.name));
    const Material& m = it->second;
    out.push_back({name, m.youngs_modulus / c.contact.stiffness_scale, m.poisson_ratio, m.density, m.friction});
  }
  return out;
}

double shear_skin(const Case& c) {
  const double skin = c.shear.time.skin;
  return skin > 0.0 ? skin : kDefaultSkinFraction * c.shear.geometry.diameter;
}

namespace plan_detail {

void check_state(const Case& c, const State& s) {
  if (s.frames.size() != 1)
    throw EngineError(fmt::format("The initial state for case '{}' must hold exactly one frame, but it holds {}.",
                                  c.name, s.frames.size()));
  const auto n = s.particles.size();
  const auto& f = s.frames.front();
  const auto& p = s.particles;
  if (n == 0) throw EngineError(fmt::format("The initial state for case '{}' holds no particles.", c.name));
  if (p.kind.size() != n || p.radius.size() != n || p.density.size() != n || p.material.size() != n ||
      f.position.size() != n || f.velocity.size() != n || f.angular_velocity.size() != n)
    throw EngineError(fmt::format(
        "The initial state is inconsistent: its particle table has {} rows, but some per-particle "
        "array has a different length.",
        n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.radius[i] > 0.0) || !(p.density[i] > 0.0))
      throw EngineError(fmt::format(
          "Particle {} of the initial state has radius {} m and density {} kg/m^3; both must be positive.", i,
          p.radius[i], p.density[i]));
    if (p.material[i] < 0 || static_cast<std::size_t>(p.material[i]) >= p.material_names.size())
      throw EngineError(fmt::format(
          "Particle {} of the initial state has material index {}, but the state names only {} materials.", i,
          p.material[i], p.material_names.size()));
  }
}

// The state's materials, scaled, and the contact of every pair of them.
void plan_contacts(const Case& c, const State& s, RunPlan& plan) {
  plan.materials = plan_materials(c, s.particles.material_names);
  plan.restitution = c.contact.restitution;
  plan.law = c.contact.law;
  const auto n = plan.materials.size();
  plan.pairs.assign(n, std::vector<PairContact>(n));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) {
      const Material& ma = c.materials.at(plan.materials[a].name);
      const Material& mb = c.materials.at(plan.materials[b].name);
      plan.pairs[a][b] = {effective_youngs(ma, mb, c.contact.stiffness_scale),
                          effective_shear(ma, mb, c.contact.stiffness_scale), pair_friction(ma, mb),
                          c.contact.restitution};
    }
}

// The skin of a collision: kDefaultSkinFraction of the smaller sphere's
// radius (the skin the particle-level tests were written for).
double collision_skin(const State& s) {
  const auto& r = s.particles.radius;
  return kDefaultSkinFraction * *std::min_element(r.begin(), r.end());
}

void apply_limits(const RunOptions& o, RunPlan& plan) {
  plan.write_output = o.write_output;
  if (o.max_steps <= 0) return;
  // A step cap means a benchmark: the stages cut in order, loop timing only.
  plan.preshear_steps = std::min(plan.preshear_steps, o.max_steps);
  plan.production_steps = std::min(plan.production_steps, o.max_steps - plan.preshear_steps);
  plan.capped = true;
  plan.write_output = false;
}

RunPlan plan_collision(const Case& c, const State& s, const DerivedQuantities& q) {
  RunPlan plan;
  plan.kind = CaseKind::collision;
  plan.dt = q.dt;
  if (!(plan.dt > 0.0))
    throw EngineError(fmt::format("Case '{}' gives no positive time step for the collision.", c.name));
  // derive(): the approach plus three contact times unless the case says otherwise.
  if (!(q.collision_duration > 0.0))
    throw EngineError(fmt::format("Collision case '{}' has no positive duration.", c.name));
  plan.production_steps = steps_for(q.collision_duration, plan.dt);
  const double interval = c.collision.output_interval;
  plan.frame_every = interval > 0.0 ? steps_for(interval, plan.dt) : 1;
  plan.contacts = true;
  plan.initial_frame = true;
  plan.velocity = s.frames.front().velocity;
  plan.angular_velocity = s.frames.front().angular_velocity;
  return plan;
}

}  // namespace plan_detail

RunPlan make_run_plan(const Case& c, const State& state, const RunOptions& options) {
  using namespace plan_detail;
  check_state(c, state);
  const DerivedQuantities q = derive(c);
  RunPlan plan = c.kind == CaseKind::shear ? plan_shear(c, state, q) : plan_collision(c, state, q);
  plan_contacts(c, state, plan);
  plan.skin = c.kind == CaseKind::shear ? shear_skin(c) : collision_skin(state);
  plan.progress_every = std::max(1LL, steps_for(kProgressInterval, plan.dt));
  apply_limits(options, plan);
  return plan;
}

}  // namespace dembench
