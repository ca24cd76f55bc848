#pragma once
// Factories of the engines known to this build; adapters/registry.cpp lists
// them, and nothing else constructs an engine directly.
#include <memory>

#include "dembench/engine.hpp"

namespace dembench {

std::unique_ptr<Engine> make_reference_engine();
std::unique_ptr<Engine> make_liggghts_engine();
std::unique_ptr<Engine> make_yade_engine();
std::unique_ptr<Engine> make_lammps_engine();

}  // namespace dembench
