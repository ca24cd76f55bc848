// The shared initial state (design §3): loose packing between finned walls,
// then piston compaction by the loaded top wall, without gravity or shear.
#include "dembench/reference_prepare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dembench/error.hpp"
#include "rdem/relaxation.hpp"
#include "reference_mapping.hpp"

namespace dembench {

namespace {

// The compaction's time step over the case's: the case's dt resolves
// impacts at the driving speed between the stiffest materials in use (the
// rare steel-steel pair) in 50 steps; the piston's impacts are no faster.
constexpr double kCompactionDtFactor = 5.0;
// Slow periods of undamped ringing after the piston's first rebound: with
// 10 the quick cell's packing fraction matched the undamped 2 s ring-down
// over six seeds, and 30 changed it by less than 0.0002.
constexpr double kCompactionRingPeriods = 10.0;

rdem::ShearCellSpec shear_cell_spec(const Case& c) {
  using namespace reference;
  const auto& sc = c.shear;
  rdem::ShearCellSpec spec;
  spec.lx = sc.geometry.box_x;
  spec.lz = sc.geometry.box_z;
  spec.mean_radius = 0.5 * sc.geometry.diameter;
  spec.radius_spread = sc.geometry.radius_spread;
  spec.bed_height = sc.geometry.bed_height;
  spec.wall_radius = 0.5 * (sc.geometry.wall_sphere_diameter > 0 ? sc.geometry.wall_sphere_diameter
                                                                  : sc.geometry.diameter);
  spec.fin_spacing = sc.geometry.fin_spacing;
  spec.intruder_count = sc.particles.intruder_count;
  const int total = rdem::bed_count_for(spec.lx, spec.lz, spec.bed_height, spec.mean_radius,
                                        spec.radius_spread, 0.6);
  spec.bed_count = std::max(0, total - spec.intruder_count);
  spec.intruder_top_clearance = sc.particles.intruder_top_clearance;
  spec.intruder_region_fraction = sc.particles.intruder_region_fraction;
  spec.bed_material = material_index(c, sc.particles.bed_material);
  spec.intruder_material = material_index(c, sc.particles.intruder_material);
  spec.wall_material = material_index(c, sc.particles.wall_material);
  spec.bed_density = c.materials.at(sc.particles.bed_material).density;
  spec.intruder_density = c.materials.at(sc.particles.intruder_material).density;
  spec.wall_density = c.materials.at(sc.particles.wall_material).density;
  spec.initial_packing_fraction = sc.protocol.initial_packing_fraction;
  spec.seed = sc.protocol.seed;
  return spec;
}

// The bed's slowest mode, which the damped relaxation is tuned to.
double slow_mode_frequency(const Case& c, const rdem::ShearCellSpec& spec, double load) {
  rdem::BedColumn column;
  column.material = reference::materials(c).at(static_cast<std::size_t>(spec.bed_material));
  column.radius = spec.mean_radius;
  column.density = spec.bed_density;
  column.pressure = load / (spec.lx * spec.lz);
  column.height = spec.bed_height;
  return rdem::bed_compression_frequency(column);
}

rdem::CompactionSpec compaction_spec(const Case& c, const rdem::ShearCellSpec& spec,
                                     const DerivedQuantities& q, double h_loose) {
  const ShearCase& sc = c.shear;
  const double bed_height = spec.bed_height;
  rdem::CompactionSpec cs;
  cs.slow_mode_frequency = slow_mode_frequency(c, spec, q.load);
  cs.fast_dt_factor = kCompactionDtFactor;
  cs.ring_periods = kCompactionRingPeriods;
  cs.load = q.load;
  cs.wall_mass = q.top_wall_mass;
  cs.max_time = sc.protocol.compaction_max_time;
  cs.ke_threshold = sc.protocol.compaction_ke_ratio * q.load * sc.geometry.diameter;
  // The piston falls at g (load / mass) onto the loose bed first.
  cs.min_time = std::sqrt(2.0 * std::max(0.0, h_loose - bed_height) / sc.gravity.g);
  return cs;
}

void write_state_header(const Case& c, TrajectoryHeader& h) {
  h.engine = "reference";
  h.engine_version = reference::engine_version();
  h.case_name = c.name;
  h.case_sha256 = c.sha256();
  h.case_text = c.source_text;
}

ParticleKind kind_of(const rdem::ParticleInit& p) {
  ParticleKind kind = ParticleKind::bed;
  if (p.group == rdem::Group::frozen) kind = ParticleKind::wall_bottom;
  else if (p.group == rdem::Group::top_wall) kind = ParticleKind::wall_top;
  else if (p.intruder) kind = ParticleKind::intruder;
  return kind;
}

// The particle table, the one frame and the walls' extents in y of the compacted cell.
void record_compacted_particles(const std::vector<rdem::ParticleInit>& loose,
                                const rdem::Simulation& sim, State& s) {
  auto& t = s.particles;
  Frame f;
  f.time = 0.0;
  const auto pos = sim.positions();
  const auto vel = sim.velocities();
  const auto ang = sim.angular_velocities();
  double y_min = 1e300, y_max = -1e300;
  for (std::size_t i = 0; i < loose.size(); ++i) {
    const auto& p = loose[i];
    t.id.push_back(static_cast<std::int64_t>(i));
    const ParticleKind kind = kind_of(p);
    t.kind.push_back(kind);
    t.radius.push_back(p.radius);
    t.density.push_back(p.density);
    t.material.push_back(p.material);
    f.position.emplace_back(pos[i][0], pos[i][1], pos[i][2]);
    // Walls rest in the state; the engines set their driving themselves.
    const bool wall = kind == ParticleKind::wall_bottom || kind == ParticleKind::wall_top;
    f.velocity.push_back(wall ? Vec3::Zero() : Vec3(vel[i][0], vel[i][1], vel[i][2]));
    f.angular_velocity.push_back(wall ? Vec3::Zero() : Vec3(ang[i][0], ang[i][1], ang[i][2]));
    if (kind == ParticleKind::wall_bottom) y_min = std::min(y_min, pos[i][1] - p.radius);
    if (kind == ParticleKind::wall_top) y_max = std::max(y_max, pos[i][1] + p.radius);
  }
  s.frames.push_back(std::move(f));
  s.box.y_min = y_min;
  s.box.y_max = y_max;
}

}  // namespace

State prepare_shear_state(const Case& c, const ProgressCallback& progress, int threads) {
  if (c.kind != CaseKind::shear)
    throw CaseError({{c.source_path.string(), 0, "case.kind",
                      "only a shear case has a shared initial state to prepare."}});
  using namespace reference;
  const DerivedQuantities q = derive(c);
  const rdem::ShearCellSpec spec = shear_cell_spec(c);

  return translating_errors([&] {
    const auto loose = rdem::build_loose_shear_cell(spec);
    rdem::Simulation sim(shear_config(c, threads), loose);
    const double h_loose = rdem::measure_gap(sim).h();
    const rdem::CompactionSpec cs = compaction_spec(c, spec, q, h_loose);
    rdem::Hooks hooks;
    if (progress) hooks.progress = [&](const rdem::ProgressInfo& p) { progress(progress_of(p)); };
    const rdem::CompactionResult res = rdem::compact(sim, cs, hooks);
    sim.step(true);  // one more step to record the state's contacts

    State s;
    write_state_header(c, s.header);
    s.particles.material_names = material_names(c);
    record_compacted_particles(loose, sim, s);
    s.contacts.push_back(contacts_of(sim));
    s.box.lx = spec.lx;
    s.box.lz = spec.lz;
    s.box.periodic_x = true;
    s.box.periodic_z = true;
    s.timing.steps = res.steps + 1;
    s.timing.dt = sim.config().dt;
    s.timing.loop_seconds = res.loop_seconds;
    s.timing.threads = threads;
    if (!res.converged && progress) {
      Progress p;
      p.stage = fmt::format("compaction stopped at the time limit ({} s) with kinetic energy {:.3g} J",
                            cs.max_time, res.kinetic_energy);
      progress(p);
    }
    return s;
  });
}

}  // namespace dembench
