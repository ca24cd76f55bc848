#pragma once
// A shared initial state belongs to the case that shaped it (docs/design.md,
// "Shared initial state"). Running a case from a state prepared for another
// box, bed, material set or seed gives a run that is neither case, so the
// mismatch is an error, not a note.
#include <filesystem>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {

// Throws Error listing every mismatch between shear case `c` and `state`
// (read from `state_file`): the box; the number of intruders; each kind's
// material, density and radius range; and, from the case text stored in the
// state, every key that shapes the state (materials, contact, geometry, bed,
// compaction, seed). Keys read only after compaction (the driving speed and
// boundary, gravity mode, strains, output) may differ: a campaign shares one
// state between cases that differ in them.
void check_state_matches_case(const State& state, const std::filesystem::path& state_file, const Case& c);

}  // namespace dembench
