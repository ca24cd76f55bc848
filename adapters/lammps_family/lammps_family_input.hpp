#pragma once
// What a LAMMPS deck and a LIGGGHTS deck have in common: LIGGGHTS is a
// LAMMPS offspring, so both adapters run a case the same way (file names,
// output intervals, atom id i + 1 for particle i, box set-up) and differ only
// in the commands they write. Each adapter passes its own emitters
// (DeckWriter) and re-exports these names in its own namespace. Internal to
// the two adapters.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/run_plan.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::lammps_family {

// File names inside the run folder, fixed so a user can find them (the log's
// name is each engine's own).
inline constexpr const char* kDeckFile = "in.dembench";
inline constexpr const char* kDataFile = "data.dembench";
inline constexpr const char* kParticleDump = "dump.particles";
inline constexpr const char* kContactDump = "dump.contacts";
inline constexpr const char* kWallFile = "walls.txt";

// One atom type per (kind, material) combination: the contact parameters are
// set per type, and walls need types of their own so wall-wall pairs can be
// excluded from the neighbour list.
struct AtomType {
  ParticleKind kind = ParticleKind::bed;
  std::int32_t material = 0;  // index into ParticleTable::material_names
};

struct Deck {
  std::string deck;  // text of kDeckFile
  std::string data;  // text of kDataFile
  // The particle table as run: the state's, except that the top wall's
  // density is set so that its mass is the plan's P A / g.
  ParticleTable particles;
  std::vector<AtomType> types;  // the engine's type t is types[t - 1]
  double dt = 0.0;
  long long max_steps = 0;      // steps if no stop condition fires
  long long output_offset = 0;  // steps run before the output's step 0
  long long frame_every = 0;    // steps between particle/contact frames (0: none)
  long long wall_every = 0;     // steps between wall samples (0: none)
  bool contacts = false;        // contact dump written
  bool walls = false;           // wall file written
  int ranks = 1;
};

struct BoxBounds {
  std::array<double, 2> x{}, y{}, z{};
};

// The engine's own deck parts (its *_deck.hpp documents each one).
struct DeckWriter {
  std::vector<int> (*assign_types)(const ParticleTable& p, std::vector<AtomType>& types);
  std::string (*type_list)(const std::vector<AtomType>& types, ParticleKind kind);
  std::string (*head)(const Case& c, const RunPlan& plan, const std::vector<AtomType>& types,
                      const std::string& boundary, int ranks);
  std::string (*data_file)(const Case& c, const ParticleTable& p, const std::vector<int>& type_of,
                           std::size_t ntypes, const BoxBounds& b, const Vec3List& x, const Vec3List& v,
                           const Vec3List& w);
  std::string (*collision_fixes)(const std::vector<AtomType>& types);
  std::string (*dumps)(const Deck& d);
  std::string (*thermo)(long long every);
  std::string (*shear_groups)(const std::vector<AtomType>& types);
  std::string (*shear_fixes)(const RunPlan& plan, long long top_particles);
  std::string (*shear_stages)(const RunPlan& plan, const Deck& d, bool has_bed, bool has_intruders);
};

// Builds the deck and data file for `c` started from `state` with the
// engine's parts `w` (design §3-§4 for shear cases, the two-body test of §9
// for collision cases). Particle index i of the state becomes atom id i + 1.
Deck make_deck(const Case& c, const State& state, const RunOptions& options, const DeckWriter& w);

}  // namespace dembench::lammps_family
