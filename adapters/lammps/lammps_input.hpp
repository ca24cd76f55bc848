#pragma once
// The LAMMPS run of one case: the input deck, the read_data file, and the
// facts about them that the converter needs afterwards (file names, output
// intervals, which LAMMPS atom id is which particle). Every number comes
// from the suite's run plan (dembench/run_plan.hpp); this adapter only
// writes it in LAMMPS's words. Internal to the LAMMPS adapter; exposed as a
// header so the adapter's tests can reach it.
#include <cstdint>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::lammps {

// File names inside the run folder, fixed so a user can find them.
inline constexpr const char* kDeckFile = "in.dembench";
inline constexpr const char* kDataFile = "data.dembench";
inline constexpr const char* kLogFile = "log.lammps";
inline constexpr const char* kScreenFile = "lammps.out";
inline constexpr const char* kParticleDump = "dump.particles";
inline constexpr const char* kContactDump = "dump.contacts";
inline constexpr const char* kWallFile = "walls.txt";

// One LAMMPS atom type per (kind, material) combination: the contact law is
// set per type pair, and walls need types of their own so wall-wall pairs
// can be excluded from the neighbour list.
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
  std::vector<AtomType> types;  // LAMMPS type t is types[t - 1]
  double dt = 0.0;
  long long max_steps = 0;      // steps if no stop condition fires
  long long output_offset = 0;  // steps run before the output's step 0
  long long frame_every = 0;    // steps between particle/contact frames (0: none)
  long long wall_every = 0;     // steps between wall samples (0: none)
  bool contacts = false;        // contact dump written
  bool walls = false;           // wall file written
  int ranks = 1;
};

// Builds the deck and data file for `c` started from `state` (design §3-§4
// for shear cases, the two-body test of §9 for collision cases). Particle
// index i of the state becomes LAMMPS atom id i + 1. Throws EngineError for
// a case/state this adapter cannot realise (e.g. a restitution LAMMPS's
// damping cannot express, lammps_damping.hpp).
Deck make_deck(const Case& c, const State& state, const RunOptions& options);

}  // namespace dembench::lammps
