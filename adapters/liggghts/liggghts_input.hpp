#pragma once
// The LIGGGHTS run of one case: the input deck, the read_data file, and the
// facts about them that the converter needs afterwards (file names, output
// intervals, which LIGGGHTS atom id is which particle). Every number comes
// from the suite's run plan (dembench/run_plan.hpp); this adapter only
// writes it in LIGGGHTS's words. Internal to the LIGGGHTS adapter; exposed
// as a header so the adapter's tests can reach it.
#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "lammps_family_input.hpp"

namespace dembench::liggghts {

// The run folder, the types and the deck facts are the family's
// (lammps_family_input.hpp); the log's name is this engine's own.
using lammps_family::AtomType;
using lammps_family::Deck;
using lammps_family::kContactDump;
using lammps_family::kDataFile;
using lammps_family::kDeckFile;
using lammps_family::kParticleDump;
using lammps_family::kWallFile;
inline constexpr const char* kLogFile = "log.liggghts";

// Builds the deck and data file for `c` started from `state` (design §3-§4 for
// shear cases, the two-body test of §9 for collision cases). Particle index i
// of the state becomes LIGGGHTS atom id i + 1. Throws EngineError for a
// case/state this adapter cannot realise.
Deck make_deck(const Case& c, const State& state, const RunOptions& options);

}  // namespace dembench::liggghts
