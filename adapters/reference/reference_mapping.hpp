#pragma once
// Mapping between the suite's types (Case, State) and reference_dem's.
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/run_plan.hpp"
#include "dembench/trajectory.hpp"
#include "rdem/shear_cell.hpp"
#include "rdem/simulation.hpp"

namespace dembench::reference {

std::string engine_version();

// The case's materials in name order (the order of State::material_names of
// a prepared state), with E divided by the case's stiffness scale.
std::vector<rdem::Material> materials(const Case& c);
// The plan's materials (State::material_names order, already scaled).
std::vector<rdem::Material> materials(const RunPlan& plan);
std::vector<std::string> material_names(const Case& c);
int material_index(const Case& c, const std::string& name);

// Config of a shear case: periodic x and z, derived dt and skin, the load
// P A on a top wall of mass P A / g (used by the state preparation).
rdem::Config shear_config(const Case& c, int threads);
// The same from a run plan: the box of the state, the plan's dt, skin,
// materials, load and wall mass.
rdem::Config shear_config(const RunPlan& plan, const Box& box, int threads);
// The two-body config of a collision: no periodicity, the plan's dt and skin.
rdem::Config collision_config(const RunPlan& plan);
// The protocol of a shear plan in steps, for rdem::run_shear_stages.
rdem::ShearStages shear_stages(const RunPlan& plan);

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
