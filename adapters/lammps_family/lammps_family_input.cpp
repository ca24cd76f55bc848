// The deck and read_data file of one LAMMPS or LIGGGHTS run (design §3-§4,
// §9), put together from the run plan; the parts are the engine's own
// (lammps_deck_*.cpp, liggghts_deck_*.cpp).
#include "lammps_family_input.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dembench/run_plan.hpp"

namespace dembench::lammps_family {
namespace {

Deck collision_deck(const Case& c, const State& s, const RunPlan& plan, const DeckWriter& w) {
  Deck out;
  out.particles = s.particles;
  out.ranks = 1;  // two bodies: nothing to distribute
  out.dt = plan.dt;
  out.max_steps = plan.total_steps();
  if (plan.write_output) {
    out.frame_every = plan.frame_every;
    out.contacts = plan.contacts;
  }
  const auto type_of = w.assign_types(out.particles, out.types);
  const auto& f = s.frames.front();
  const auto& p = out.particles;
  // Shrink-wrapped box: the bodies define it, whatever their sizes.
  BoxBounds b;
  for (int k = 0; k < 3; ++k) {
    double lo = f.position[0][k] - p.radius[0];
    double hi = f.position[0][k] + p.radius[0];
    for (std::size_t i = 1; i < p.size(); ++i) {
      lo = std::min(lo, f.position[i][k] - p.radius[i]);
      hi = std::max(hi, f.position[i][k] + p.radius[i]);
    }
    auto& r = k == 0 ? b.x : (k == 1 ? b.y : b.z);
    r = {lo, hi};
  }
  std::string d = w.head(c, plan, out.types, "m m m", out.ranks);
  d += w.collision_fixes(out.types);
  d += w.dumps(out);
  d += w.thermo(plan.progress_every);
  d += fmt::format("run {}\n", out.max_steps);
  out.deck = std::move(d);
  out.data = w.data_file(c, p, type_of, out.types.size(), b, f.position, plan.velocity, plan.angular_velocity);
  return out;
}

// The top wall's mass, the plan's P A / g, spread over its particles'
// volumes. Returns the number of top-wall particles.
long long set_top_wall_density(ParticleTable& p, double wall_mass) {
  double top_volume = 0.0;
  long long n_top = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::wall_top) {
      top_volume += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
      ++n_top;
    }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::wall_top) p.density[i] = wall_mass / top_volume;
  return n_top;
}

// Periodic x and z: keep the state's origin convention (0 or centred) and
// wrap every particle into the box. The top of the box is shrink-wrapped
// (`boundary p fm p`): under shear the bed can dilate far (steel intruders
// in the quick campaign lifted the wall by 8 d in every engine), and a fixed
// top lost the wall's atoms. The bottom stays fixed, so an atom that leaves
// through it fails the run.
BoxBounds wrap_into_box(const State& s, Vec3List& x) {
  const auto& p = s.particles;
  const auto& f = s.frames.front();
  const double lx = s.box.lx, lz = s.box.lz;
  double rmax = 0.0, xmin = 0.0, zmin = 0.0, ymin = f.position[0].y(), ymax = ymin;
  for (std::size_t i = 0; i < p.size(); ++i) {
    rmax = std::max(rmax, p.radius[i]);
    xmin = std::min(xmin, f.position[i].x());
    zmin = std::min(zmin, f.position[i].z());
    ymin = std::min(ymin, f.position[i].y() - p.radius[i]);
    ymax = std::max(ymax, f.position[i].y() + p.radius[i]);
  }
  BoxBounds b;
  const double x0 = xmin < -1e-9 * lx ? -0.5 * lx : 0.0;
  const double z0 = zmin < -1e-9 * lz ? -0.5 * lz : 0.0;
  b.x = {x0, x0 + lx};
  b.z = {z0, z0 + lz};
  b.y = {ymin - rmax, ymax + std::max(0.5 * (ymax - ymin), 4.0 * rmax)};
  x = f.position;
  for (auto& xi : x) {
    xi.x() = x0 + (xi.x() - x0) - lx * std::floor((xi.x() - x0) / lx);
    xi.z() = z0 + (xi.z() - z0) - lz * std::floor((xi.z() - z0) / lz);
    if (xi.x() >= x0 + lx) xi.x() = x0;
    if (xi.z() >= z0 + lz) xi.z() = z0;
  }
  return b;
}

Deck shear_deck(const Case& c, const State& s, const RunPlan& plan, const RunOptions& o,
                const DeckWriter& w) {
  Deck out;
  out.particles = s.particles;
  out.ranks = std::max(1, o.ranks);
  out.dt = plan.dt;
  out.max_steps = plan.total_steps();
  out.output_offset = plan.preshear_steps;
  if (plan.write_output && plan.production_steps > 0) {
    out.frame_every = plan.frame_every;
    out.wall_every = plan.wall_every;
    out.contacts = plan.contacts && plan.frame_every > 0;
    out.walls = plan.wall_every > 0;
  }
  const auto type_of = w.assign_types(out.particles, out.types);
  const long long n_top = set_top_wall_density(out.particles, plan.top_wall_mass);
  Vec3List x;
  const BoxBounds b = wrap_into_box(s, x);
  const std::string bed = w.type_list(out.types, ParticleKind::bed);
  const std::string intr = w.type_list(out.types, ParticleKind::intruder);

  std::string d = w.head(c, plan, out.types, "p fm p", out.ranks);
  d += w.shear_groups(out.types);
  d += w.shear_fixes(plan, n_top);
  d += w.thermo(plan.progress_every);
  d += w.shear_stages(plan, out, !bed.empty(), !intr.empty());
  out.deck = std::move(d);
  out.data = w.data_file(c, out.particles, type_of, out.types.size(), b, x, plan.velocity, plan.angular_velocity);
  return out;
}

}  // namespace

Deck make_deck(const Case& c, const State& state, const RunOptions& options, const DeckWriter& w) {
  const RunPlan plan = make_run_plan(c, state, options);
  return c.kind == CaseKind::collision ? collision_deck(c, state, plan, w)
                                       : shear_deck(c, state, plan, options, w);
}

}  // namespace dembench::lammps_family
