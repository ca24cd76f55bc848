#pragma once
// The shared initial state of a shear case (design §3), built by reference_dem:
// walls with fins, a loose random packing, piston compaction. Every engine
// starts shearing from this state.
#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {

// Returns a one-frame State: particle kinds bed/intruder/wall_bottom/wall_top,
// ids 0..N-1, material indices into material_names (the case's materials in
// name order), the box with the walls' y range. Deterministic in the case's
// seed (and thread count). Throws CaseError for a non-shear case, BlowUpError
// if the compaction blows up.
State prepare_shear_state(const Case& c, const ProgressCallback& progress, int threads = 1);

}  // namespace dembench
