// The shear plan (design §3): the gap measured in the state, the linear
// start profile, the strains of the two stages as steps, the load, the wall
// mass and the stop height.
#include <fmt/format.h>

#include <algorithm>

#include "dembench/error.hpp"
#include "run_plan_detail.hpp"

namespace dembench::plan_detail {
namespace {

// Start from the linear profile v_x = U (y - y_b) / h with omega_z = -gamma/2
// (design §3): from rest the shear stays localised for seconds. The top wall
// moves at U, the bottom wall rests.
void start_profile(const State& s, RunPlan& plan) {
  const auto n = s.particles.size();
  const auto& x = s.frames.front().position;
  plan.velocity.assign(n, Vec3::Zero());
  plan.angular_velocity.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    switch (s.particles.kind[i]) {
      case ParticleKind::bed:
      case ParticleKind::intruder:
        plan.velocity[i] = Vec3(plan.shear_rate * (x[i].y() - plan.planes.y_bottom), 0.0, 0.0);
        plan.angular_velocity[i] = Vec3(0.0, 0.0, -0.5 * plan.shear_rate);
        break;
      case ParticleKind::wall_top: plan.velocity[i] = Vec3(plan.top_velocity, 0.0, 0.0); break;
      case ParticleKind::wall_bottom: break;
    }
  }
}

}  // namespace

RunPlan plan_shear(const Case& c, const State& s, const DerivedQuantities& q) {
  const ShearCase& sc = c.shear;
  RunPlan plan;
  plan.kind = CaseKind::shear;
  plan.dt = q.dt;
  if (!(plan.dt > 0.0)) throw EngineError(fmt::format("Case '{}' gives no positive time step.", c.name));
  if (!(s.box.lx > 0.0) || !(s.box.lz > 0.0))
    throw EngineError(fmt::format(
        "The shear state for case '{}' has box lengths Lx = {} m and Lz = {} m; both must be positive.", c.name,
        s.box.lx, s.box.lz));
  plan.planes = measure_wall_planes(s);
  plan.gap = plan.planes.gap();
  if (!(plan.gap > 0.0))
    throw EngineError(fmt::format("The state for case '{}' has its top wall below its bottom wall (gap {} m).",
                                  c.name, plan.gap));
  // Strains count in the state's own gap h, so every engine shears the same
  // state for the same time.
  plan.top_velocity = sc.driving.top_velocity;
  plan.shear_rate = plan.top_velocity / plan.gap;
  const double u = plan.top_velocity;
  const double t_pre = u != 0.0 ? sc.protocol.preshear_strain / plan.shear_rate : 0.0;
  const double t_prod =
      u != 0.0 ? std::max(0.0, sc.protocol.max_strain - sc.protocol.preshear_strain) / plan.shear_rate : 0.0;
  plan.preshear_steps = steps_for(t_pre, plan.dt);
  plan.production_steps = steps_for(t_prod, plan.dt);
  start_profile(s, plan);

  plan.wall_area = q.wall_area;
  plan.load = q.load;
  plan.top_wall_mass = q.top_wall_mass;
  plan.constant_volume = sc.driving.boundary == Boundary::constant_volume;
  plan.bed_gravity = q.bed_gravity;
  plan.intruder_gravity = q.intruder_gravity;
  if (sc.protocol.stop_intruder_distance > 0.0)
    plan.stop_height = plan.planes.y_bottom + sc.protocol.stop_intruder_distance;

  plan.frame_every = steps_for(sc.output.frame_interval, plan.dt);
  plan.wall_every = steps_for(sc.output.wall_interval, plan.dt);
  plan.contacts = sc.output.contacts;
  return plan;
}

}  // namespace dembench::plan_detail
