#pragma once
// The parts of make_run_plan, shared by run_plan.cpp and run_plan_shear.cpp.
#include "dembench/run_plan.hpp"

namespace dembench::plan_detail {

void check_state(const Case& c, const State& s);
void plan_contacts(const Case& c, const State& s, RunPlan& plan);
double collision_skin(const State& s);
void apply_limits(const RunOptions& o, RunPlan& plan);
RunPlan plan_collision(const Case& c, const State& s, const DerivedQuantities& q);
RunPlan plan_shear(const Case& c, const State& s, const DerivedQuantities& q);

}  // namespace dembench::plan_detail
