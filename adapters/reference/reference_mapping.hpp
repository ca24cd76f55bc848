#pragma once
// Mapping between the suite's types (Case, State) and reference_dem's.
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"
#include "rdem/shear_cell.hpp"
#include "rdem/simulation.hpp"

namespace dembench::reference {

std::string engine_version();

// The case's materials in name order (the order of State::material_names),
// with E divided by the case's stiffness scale.
std::vector<rdem::Material> materials(const Case& c);
std::vector<std::string> material_names(const Case& c);
int material_index(const Case& c, const std::string& name);

// Config of a shear case: periodic x and z, derived dt and skin, the load
// P A on a top wall of mass P A / g.
rdem::Config shear_config(const Case& c, int threads);

// State rows -> rdem particles (input index = row).
std::vector<rdem::ParticleInit> particles_from_state(const State& s);

// The simulation's current frame and contacts in the common format.
Frame frame_of(const rdem::Simulation& sim);
ContactList contacts_of(const rdem::Simulation& sim);
// A wall sample of the shear protocol: forces averaged over the interval.
WallSample wall_sample_of(const rdem::Simulation& sim);

Progress progress_of(const rdem::ProgressInfo& p);

// Calls f, turning rdem's exceptions into the suite's.
template <class F>
auto translating_errors(F&& f) -> decltype(f());

}  // namespace dembench::reference

#include "reference_mapping_inl.hpp"
