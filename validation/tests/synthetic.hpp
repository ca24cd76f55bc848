#pragma once
// Synthetic shear-cell trajectories with answers known in advance: a bed
// between two square monolayer walls, a linear velocity profile with noise,
// intruders sinking at set speeds, and wall forces with set means.
#include <cstdint>
#include <string>
#include <vector>

#include "dembench/trajectory.hpp"
#include "dembench/validation/criteria.hpp"
#include "dembench/validation/observables.hpp"

namespace dembench::validation::testing {

struct SyntheticShear {
  double d = 0.009;
  double cells_x = 10, cells_z = 6;   // box in diameters
  double bed_height_d = 15.0;          // wall surface to wall surface
  long long bed_particles = 900;
  double shear_rate = 20.0;            // 1/s, the answer
  // When > 0, the profile's slope above mid-height (where the intruders sit)
  // is this instead, continuous at mid-height: a localised shear band.
  double upper_shear_rate = 0.0;
  double velocity_noise = 0.02;        // m/s, white, per particle
  // Transient: before t_transient the profile's slope is this many times larger.
  double transient_factor = 1.0;
  double t_transient = 0.0;
  std::size_t frames = 200;
  double frame_dt = 0.005;
  double t0 = 0.0;                     // time of the first frame
  int intruders = 8;
  double sink_speed = 0.01;            // m/s, mean over intruders
  double sink_spread = 0.1;            // relative sd of the per-intruder speeds
  double position_noise_d = 0.05;      // white noise on intruder heights
  double pressure = 78.0;              // Pa, mean of top and bottom
  // The bottom wall carries the intruders' net weight more than the top
  // (weight_per_area); the set pressure is then the top's mean. Scale the
  // top's recorded force by this to make a run whose top wall misses its set
  // value (unhealthy).
  double top_force_factor = 1.0;
  // Uniform swelling: every height above the bottom wall scales with the
  // gap, gap(t) = h (1 + swell (t - t_mid) / duration), so the mean gap is h.
  // Intruders sink at sink_speed relative to the bed (in the scaled frame).
  double swell = 0.0;
  double tau_top = 30.0, tau_bottom = 28.0;
  double force_noise = 0.05;           // relative, white
  bool contacts = false;               // ring contact set, see make_shear_trajectory
  double rho_light = 1300.0, rho_heavy = 2600.0;
  std::uint64_t seed = 1;
};

// Contacts, when requested: every bed particle i touches bed particle i+1
// (a ring) and intruder 0, with positive overlap, plus pairs (i, i+2) with
// negative overlap and (i, wall) with zero overlap that must not count: z = 3.
Trajectory make_shear_trajectory(const SyntheticShear& s);
RunInfo info_for(const SyntheticShear& s);
// The intruders' net weight (modified gravity) per wall area, Pa.
double weight_per_area(const SyntheticShear& s);
// The true per-intruder speeds of the last trajectory made with this seed.
std::vector<double> intruder_speeds(const SyntheticShear& s);

}  // namespace dembench::validation::testing
