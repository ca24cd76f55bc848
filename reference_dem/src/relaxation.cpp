// Damped relaxation: the Simulation's velocity damping and time-step change,
// and the estimate of the bed's slowest mode that sets the damping rate.
#include "rdem/relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "rdem/contact_law.hpp"
#include "rdem/error.hpp"
#include "simulation_internal.hpp"

namespace rdem {

void Simulation::damp_motion(double factor) {
  if (!(factor >= 0.0 && factor <= 1.0))
    throw Error("rdem: a damping factor must lie in [0, 1].");
  // The pending half kick belongs to the velocities before damping.
  complete_kick();
  for (std::size_t i = 0; i < mot_.size(); ++i) {
    if (group_[i] != detail::kFree) continue;
    Motion& m = mot_[i];
    m.vx *= factor;
    m.vy *= factor;
    m.vz *= factor;
    m.wx *= factor;
    m.wy *= factor;
    m.wz *= factor;
  }
  if (cfg_.top_mode != TopWallMode::free_y) return;
  top_vy_ *= factor;
  for (const std::int32_t i : top_slots_) mot_[static_cast<std::size_t>(i)].vy = top_vy_;
}

void Simulation::set_time_step(double dt) {
  if (!(dt > 0.0)) throw Error("rdem: the time step must be positive.");
  // The pending half kick was taken with the old step.
  complete_kick();
  cfg_.dt = dt;
}

double bed_compression_frequency(const BedColumn& c) {
  if (!(c.radius > 0.0 && c.density > 0.0 && c.pressure > 0.0 && c.height > 0.0 &&
        c.material.youngs > 0.0))
    throw Error("rdem: the bed column needs a positive radius, density, pressure, height and modulus.");
  const double d = 2.0 * c.radius;
  const double y_eff = law::effective_youngs(c.material.youngs, c.material.poisson,
                                             c.material.youngs, c.material.poisson);
  const double r_eff = 0.5 * c.radius;
  const double force = c.pressure * d * d;
  // F = 4/3 Y* sqrt(R*) delta^1.5, so dF/d delta = 1.5 F / delta.
  const double overlap = std::pow(3.0 * force / (4.0 * y_eff * std::sqrt(r_eff)), 2.0 / 3.0);
  const double stiffness = 1.5 * force / overlap;
  const double mass = (4.0 / 3.0) * law::kPi * c.radius * c.radius * c.radius * c.density;
  const double layers = std::max(1.0, c.height / d);
  return 0.5 * law::kPi * std::sqrt(stiffness / mass) / layers;
}

}  // namespace rdem
