#pragma once
// A nearly empty shear cell for claims that must hold in every engine
// (adapters/tests/test_engine_*.cpp): two wall monolayers of spheres of
// diameter d, 10 d apart, and a few free spheres the test places itself,
// so that what each one feels is known exactly. The run goes through the
// registry as any user's does, and comes back as the common trajectory.
#include <filesystem>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"

namespace dembench::enginetest {

// A free sphere of diameter d: a bed particle or an intruder, at `position`.
struct FreeSphere {
  ParticleKind kind = ParticleKind::bed;
  Vec3 position = Vec3::Zero();
};

// adapters/tests/data/empty_cell.toml with the given gravity mode.
Case empty_cell_case(GravityMode mode);

// Walls of the case's geometry (square monolayers, no fins): the bottom
// wall's surface y_b = d, the top wall's underside y_t = y_b + h.
struct CellPlanes {
  double y_bottom = 0.0;
  double y_top = 0.0;
};
CellPlanes cell_planes(const Case& c);

// The shared state: walls first (bottom, then top), then `free` in order.
State empty_cell_state(const Case& c, const std::vector<FreeSphere>& free);

// Step counts turned into the case's strains and output intervals, in the
// state's own gap as every engine counts them. Frames and wall samples are
// taken every `sample_every` steps of the production.
void set_steps(Case& c, long long preshear_steps, long long production_steps, long long sample_every);

// Why `engine` cannot run here, or empty when it can.
std::string unavailable(const std::string& engine);

// Runs `engine` on (c, s) in a scratch folder named after `tag`; returns
// the trajectory it wrote.
Trajectory run(const std::string& engine, const Case& c, const State& s, const std::string& tag);

// The engines every claim is checked on: every registered one
// (adapters/registry.cpp), or those set_engines_under_test() named.
std::vector<std::string> engine_names();
void set_engines_under_test(std::vector<std::string> names);

// Where the suite's data is (cases/, adapters/tests/data/): this source tree,
// or what set_data_root() gave (an installed tree's share/dembench, for an
// outside project: dembench/conformance_suite.hpp).
std::filesystem::path data_root();
void set_data_root(std::filesystem::path root);

}  // namespace dembench::enginetest
