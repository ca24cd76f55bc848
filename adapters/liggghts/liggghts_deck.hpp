#pragma once
// The parts of a LIGGGHTS deck, one file per idea: atoms, types and
// materials (liggghts_deck_head.cpp), groups and fixes
// (liggghts_deck_fixes.cpp), dumps and the wall file
// (liggghts_deck_output.cpp), the stage loop (liggghts_deck_stages.cpp).
// liggghts_input.cpp puts them together. Every number is the run plan's.
#include <string>
#include <vector>

#include "dembench/run_plan.hpp"
#include "liggghts_input.hpp"

namespace dembench::liggghts::deck {

// Every number in a deck or data file: round-trip precision.
std::string num(double v);

// Types in order of first appearance, and the type of every particle.
std::vector<int> assign_types(const ParticleTable& p, std::vector<AtomType>& types);
// " 1 3" for the types of one kind; empty when none.
std::string type_list(const std::vector<AtomType>& types, ParticleKind kind);

using lammps_family::BoxBounds;

// Units, atom style, data file, the contact law of design §4 with the plan's
// per-type materials and per-pair friction and restitution, neighbours.
std::string head(const Case& c, const RunPlan& plan, const std::vector<AtomType>& types,
                 const std::string& boundary, int ranks);
std::string data_file(const Case& c, const ParticleTable& p, const std::vector<int>& type_of,
                      std::size_t ntypes, const BoxBounds& b, const Vec3List& x, const Vec3List& v,
                      const Vec3List& w);

// Collision: the free bodies integrated, walls frozen.
std::string collision_fixes(const std::vector<AtomType>& types);
// Shear: groups bottom, top, walls, bed, intruders, mobile, and the fixes of
// the pre-shear (frozen bottom, rigid top wall under the load).
std::string shear_groups(const std::vector<AtomType>& types);
std::string shear_fixes(const RunPlan& plan, long long top_particles);
// The switch to the production: constant volume, gravity per group.
std::string production_fixes(const RunPlan& plan, bool has_bed, bool has_intruders);

// Particle and contact dumps every d.frame_every steps (none when 0).
std::string dumps(const Deck& d);
// Wall forces as interval means every d.wall_every steps, into kWallFile.
std::string wall_output(const Deck& d);
std::string thermo(long long every);

// The runs of a shear deck: pre-shear, then the production (with the
// intruder stop checked every `check_every` steps when the plan has one).
std::string shear_stages(const RunPlan& plan, const Deck& d, bool has_bed, bool has_intruders);

}  // namespace dembench::liggghts::deck
