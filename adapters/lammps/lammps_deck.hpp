#pragma once
// The parts of a LAMMPS deck, one file per idea: atoms, types and the
// per-pair contact law (lammps_deck_head.cpp), groups and fixes
// (lammps_deck_fixes.cpp), dumps, the wall file and the stages
// (lammps_deck_output.cpp). lammps_input.cpp puts them together. Every
// number is the run plan's.
#include <string>
#include <vector>

#include "dembench/run_plan.hpp"
#include "lammps_input.hpp"

namespace dembench::lammps::deck {

// Every number in a deck or data file: round-trip precision.
std::string num(double v);

// Types in order of first appearance, and the type of every particle.
std::vector<int> assign_types(const ParticleTable& p, std::vector<AtomType>& types);
// " 1 3" for the types of one kind; empty when none.
std::string type_list(const std::vector<AtomType>& types, ParticleKind kind);

using lammps_family::BoxBounds;

// One `pair_coeff I J` line per type pair I <= J, every one explicit
// (this build mixes cross-type coefficients wrongly): design §4's law for the
// pair's materials through lammps_damping.hpp.
std::string pair_coeffs(const RunPlan& plan, const std::vector<AtomType>& types);

// Units, atom style, data file, neighbours, the contact law, time step.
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

// The runs of a shear deck: pre-shear, then the production (ended by fix
// halt once an intruder falls below the plan's stop height).
std::string shear_stages(const RunPlan& plan, const Deck& d, bool has_bed, bool has_intruders);

}  // namespace dembench::lammps::deck
