// Groups and fixes: the free bodies, the frozen bottom wall, the rigid top
// wall under the load, and the production's switches (constant volume,
// gravity per group).
#include <fmt/format.h>

#include "dembench/error.hpp"
#include "lammps_deck.hpp"

namespace dembench::lammps::deck {

std::string collision_fixes(const std::vector<AtomType>& types) {
  // Walls (a "wall" body is a huge sphere) are frozen: with fix freeze,
  // pair granular takes the free body's own mass as m*, as reference_dem does.
  const std::string walls = type_list(types, ParticleKind::wall_bottom) + type_list(types, ParticleKind::wall_top);
  const std::string free_types = type_list(types, ParticleKind::bed) + type_list(types, ParticleKind::intruder);
  if (free_types.empty()) throw EngineError("The collision state has no free body.");
  std::string d = fmt::format("group free type{}\nfix integrate free nve/sphere\n", free_types);
  if (!walls.empty()) d += fmt::format("group walls type{}\nfix frz walls freeze\n", walls);
  return d;
}

std::string shear_groups(const std::vector<AtomType>& types) {
  const std::string bed = type_list(types, ParticleKind::bed);
  const std::string intr = type_list(types, ParticleKind::intruder);
  std::string d;
  d += fmt::format("group bottom type{}\n", type_list(types, ParticleKind::wall_bottom));
  d += fmt::format("group top type{}\n", type_list(types, ParticleKind::wall_top));
  d += "group walls union bottom top\n";
  if (!bed.empty()) d += fmt::format("group bed type{}\n", bed);
  if (!intr.empty()) d += fmt::format("group intruders type{}\n", intr);
  d += fmt::format("group mobile type{}{}\n", bed, intr);
  return d;
}

std::string shear_fixes(const RunPlan& plan, long long top_particles) {
  std::string d;
  // Fix order matters: store/force records the contact forces on the walls
  // before freeze/setforce/aveforce overwrite them.
  d += "fix wallf walls store/force\n";
  // Frozen bottom: pair granular then takes m* as the free partner's mass
  // (its freeze_group_bit), as reference_dem does.
  d += "fix frz bottom freeze\n";
  d += "fix integrate mobile nve/sphere\n";
  // Top wall: rigid translation only; x and z prescribed (v_x = U), y free
  // under the load P A shared equally by its particles.
  d += "fix top_move top nve\n";
  d += "fix top_xz top setforce 0.0 NULL 0.0\n";
  d += fmt::format("fix top_load top aveforce NULL {} NULL\n",
                   num(-plan.load / static_cast<double>(top_particles)));
  return d;
}

std::string production_fixes(const RunPlan& plan, bool has_bed, bool has_intruders) {
  std::string d;
  // Freeze the gap reached at the end of the pre-shear (design §3).
  if (plan.constant_volume)
    d += "unfix top_load\nfix top_y top setforce NULL 0.0 NULL\nvelocity top set NULL 0.0 NULL\n";
  // Production gravity: fix gravity adds m a to each atom of its group; a
  // case has one bed and one intruder material, so one fix per group is exact.
  if (has_intruders && plan.intruder_gravity > 0.0)
    d += fmt::format("fix gravity_intruders intruders gravity {} vector 0.0 -1.0 0.0\n",
                     num(plan.intruder_gravity));
  if (has_bed && plan.bed_gravity > 0.0)
    d += fmt::format("fix gravity_bed bed gravity {} vector 0.0 -1.0 0.0\n", num(plan.bed_gravity));
  return d;
}

}  // namespace dembench::lammps::deck
