#pragma once
// The plane shear cell of design §3: building the walls and the loose packing,
// piston compaction, and the shear protocol (pre-shear, production). The
// library knows nothing of files: output goes through the callbacks below.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rdem/simulation.hpp"

namespace rdem {

struct ShearCellSpec {
  double lx = 0.0;
  double lz = 0.0;
  double mean_radius = 0.0;
  double radius_spread = 0.1;  // uniform in [(1-s) r, (1+s) r]
  double bed_height = 0.0;     // nominal gap h between the wall layers after compaction
  double wall_radius = 0.0;
  double fin_spacing = 0.0;    // 0: no fins
  int bed_count = 0;           // light particles
  int intruder_count = 0;
  double intruder_top_clearance = 0.0;      // m, in the compacted bed
  double intruder_region_fraction = 1.0 / 3.0;
  int bed_material = 0, intruder_material = 0, wall_material = 0;
  double bed_density = 0.0, intruder_density = 0.0, wall_density = 0.0;
  double initial_packing_fraction = 0.3;    // of the loose packing
  std::uint64_t seed = 1;
};

// Walls, fins and a loose random packing, all at rest. Walls first (bottom,
// then top), then intruders, then bed particles. Deterministic in the seed.
std::vector<ParticleInit> build_loose_shear_cell(const ShearCellSpec& spec);

// Bed particle count that fills lx lz h at packing fraction phi.
int bed_count_for(double lx, double lz, double h, double mean_radius, double spread, double phi);

// The gap: y_b is the top of the bottom monolayer (lowest frozen centre + r),
// y_t the underside of the top monolayer; h = y_t - y_b.
struct Gap {
  double y_bottom = 0.0;
  double y_top = 0.0;
  [[nodiscard]] double h() const { return y_top - y_bottom; }
};
Gap measure_gap(const Simulation& sim);

struct ProgressInfo {
  std::string stage;
  double sim_time = 0.0;      // s, in the current stage's clock
  double sim_time_end = 0.0;  // s, the stage's end at the latest
  double steps_per_second = 0.0;
};

struct Hooks {
  std::function<void(const Simulation&)> frame;  // called with contacts recorded if asked
  // At each wall sample; sim.wall_force_mean() is then the mean over the
  // steps since the previous sample (or since production started).
  std::function<void(const Simulation&)> wall;
  std::function<void(const ProgressInfo&)> progress;
  double progress_interval_s = 2.0;  // wall clock between progress calls
  // Asked in production after each frame (and the wall sample of its step):
  // true ends the production there, end_reason stop_hook (the early stop).
  std::function<bool(const Simulation&)> stop;
};

struct CompactionSpec {
  double load = 0.0;       // P A, N
  double wall_mass = 0.0;  // P A / g
  double max_time = 2.0;   // s
  // Stop when the total kinetic energy (free particles and top wall) falls
  // below this, J (cases/SCHEMA.md: compaction_ke_ratio x P A d).
  double ke_threshold = 0.0;
  double min_time = 0.0;        // s: not before (the piston must reach the bed)
  double check_interval = 0.0;  // s between checks; 0: 200 steps
  // The bed's slowest mode (rad/s, bed_compression_frequency in
  // rdem/relaxation.hpp). 0: no damped relaxation, the piston rings down on
  // the contacts' damping alone (which takes seconds and more).
  double slow_mode_frequency = 0.0;
  // The time step while the piston falls and the bed relaxes, as a multiple
  // of the simulation's: its dt is set for impacts at the driving speed
  // between the stiffest materials, which a compaction barely sees.
  double fast_dt_factor = 1.0;
  // Slow periods the bed rings undamped after the piston's first rebound:
  // the bounces tap the bed denser, as the undamped ring-down did.
  double ring_periods = 0.0;
};

struct CompactionResult {
  long long steps = 0;
  double time = 0.0;
  double kinetic_energy = 0.0;  // J, at the end
  bool converged = false;
  double loop_seconds = 0.0;
  long long piston_steps = 0;  // before the piston's first rebound (damped runs)
  long long damped_steps = 0;  // with velocity damping on
};

// Piston compaction: top wall free in y under the load, no gravity, no shear.
// With a slow-mode frequency (design §3, "Compaction"): the piston falls
// undamped until it first rebounds and the bed rings for ring_periods; it
// then relaxes under velocity damping at twice that frequency (critical for
// the slow mode) until the kinetic energy is a tenth of the threshold, and
// the end is checked undamped at the simulation's own time step for a
// quarter period of the slow mode, relaxing again if the energy came back
// above the threshold: the state is one that stays at rest without
// damping. The simulation's time step is restored.
CompactionResult compact(Simulation& sim, const CompactionSpec& spec, const Hooks& hooks);

struct ShearRunSpec {
  double top_velocity = 1.0;
  bool constant_volume = false;  // gap frozen at the end of pre-shear
  Gravity production_gravity{0.0, 9.81};  // bed, intruders (m/s^2 along -y)
  double preshear_strain = 5.0;
  double max_strain = 50.0;              // total (pre-shear included), as in cases/SCHEMA.md
  double stop_intruder_distance = 0.0;   // intruder centre to y_b; 0: off
  double frame_interval = 0.0;           // s; 0: no frames
  double wall_interval = 0.0;            // s; 0: no wall samples (each the interval's mean)
  bool contacts = true;
  long long max_steps = 0;               // > 0: stop after this many steps in all
};

// Why a shear run ended.
enum class ShearEndReason {
  max_strain,               // the production reached its maximum strain
  max_steps,                // ShearRunSpec::max_steps (a benchmark)
  intruder_reached_bottom,  // the stop distance of the lowest intruder
  stop_hook,                // Hooks::stop asked for it (the early stop)
};

struct ShearRunResult {
  long long steps = 0;
  double loop_seconds = 0.0;  // wall clock of the stepping alone
  double production_start = 0.0;
  double end_time = 0.0;
  double gap = 0.0;  // h at the start of the run
  ShearEndReason end_reason = ShearEndReason::max_strain;
};

// Linear profile start, pre-shear without gravity, then production with the
// chosen gravity. The simulation must already hold the load and wall mass
// (constant pressure) and have its time at zero. Measures the gap, sets the
// start profile and turns the strains into steps, then runs run_shear_stages.
ShearRunResult run_shear(Simulation& sim, const ShearRunSpec& spec, const Hooks& hooks);

// The same protocol with every number already in steps, for a caller that
// plans the run itself (the suite plans it once for every engine). The
// start velocities are the particles' own: nothing is set here but the top
// wall's motion and the gravity of each stage.
struct ShearStages {
  double top_velocity = 1.0;
  bool constant_volume = false;          // gap frozen at the end of pre-shear
  Gravity production_gravity{};
  long long preshear_steps = 0;          // no gravity, no output
  long long production_steps = 0;
  long long frame_every = 0;             // steps between frames, from the production's start; 0: none
  long long wall_every = 0;              // steps between wall samples (each the interval's mean); 0: none
  bool contacts = true;
  bool write = true;                     // false: loop timing only, no hooks called but progress
  bool stop_enabled = false;
  double stop_height = 0.0;              // an intruder centre below this y ends the production
};
ShearRunResult run_shear_stages(Simulation& sim, const ShearStages& stages, const Hooks& hooks);

}  // namespace rdem
