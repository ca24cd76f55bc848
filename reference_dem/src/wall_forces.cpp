// The walls' contact forces: one step's, and their mean over a sampling
// interval. A wall sample taken every N steps should stand for the whole
// interval (the impulse divided by its duration), not for the one step it
// falls on: under a dense bed the per-step force fluctuates by tens of
// percent. The sum runs over the wall slots only, and only while asked for.
#include "rdem/simulation.hpp"
#include "simulation_internal.hpp"

namespace rdem {
namespace {

void add(std::array<double, 3>& to, const Load& l) {
  to[0] += l.fx;
  to[1] += l.fy;
  to[2] += l.fz;
}

}  // namespace

WallForces Simulation::wall_forces() const {
  WallForces w;
  for (const std::int32_t i : top_slots_) add(w.top, load_[static_cast<std::size_t>(i)]);
  for (const std::int32_t i : bottom_slots_) add(w.bottom, load_[static_cast<std::size_t>(i)]);
  return w;
}

void Simulation::set_wall_averaging(bool on) {
  wall_averaging_ = on;
  restart_wall_mean();
}

void Simulation::restart_wall_mean() {
  wall_sum_ = WallForces{};
  wall_sum_steps_ = 0;
}

void Simulation::accumulate_wall_forces() {
  // The loads hold the contact forces of this step's evaluation until the
  // next step's integration zeroes them or its force pass writes them.
  for (const std::int32_t i : top_slots_) add(wall_sum_.top, load_[static_cast<std::size_t>(i)]);
  for (const std::int32_t i : bottom_slots_) add(wall_sum_.bottom, load_[static_cast<std::size_t>(i)]);
  ++wall_sum_steps_;
}

WallForces Simulation::wall_force_mean() const {
  WallForces w;
  if (wall_sum_steps_ == 0) return w;
  const double inv = 1.0 / static_cast<double>(wall_sum_steps_);
  for (int k = 0; k < 3; ++k) {
    w.top[static_cast<std::size_t>(k)] = wall_sum_.top[static_cast<std::size_t>(k)] * inv;
    w.bottom[static_cast<std::size_t>(k)] = wall_sum_.bottom[static_cast<std::size_t>(k)] * inv;
  }
  return w;
}

}  // namespace rdem
