#pragma once
// The run plan: every number of a run's protocol (design §3, §9), computed
// once from a case and its state so that every engine runs the same steps.
// An adapter only translates the plan (into an rdem config, a LIGGGHTS deck,
// the YADE driver's JSON); it never derives a protocol number itself.
// Built on derive() (case_derived.cpp): the plan adds what needs the state
// (the measured gap, start velocities) and turns times into steps.
#include <optional>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {

// Skin when the case sets none: this fraction of the mean diameter of a
// shear case, of the smaller sphere's radius of a collision.
inline constexpr double kDefaultSkinFraction = 0.1;
// Simulated time between progress reports, s.
inline constexpr double kProgressInterval = 0.01;

// The wall surfaces that bound the gap of a shear state (design §3): the top
// of the lowest bottom-wall sphere and the underside of the highest top-wall
// sphere (fins excluded), as reference_dem's measure_gap.
struct WallPlanes {
  double y_bottom = 0.0;
  double y_top = 0.0;
  [[nodiscard]] double gap() const { return y_top - y_bottom; }
};
// Throws EngineError if the state lacks either wall.
WallPlanes measure_wall_planes(const State& state);

// The one rounding rule from a duration to steps: the nearest whole number
// of steps, at least one for a positive duration, none for zero.
long long steps_for(double duration, double dt);

// A material of the state as every engine gets it: E already divided by the
// case's stiffness scale.
struct PlanMaterial {
  std::string name;
  double youngs = 0.0;    // Pa, scaled
  double poisson = 0.0;
  double density = 0.0;   // kg/m^3 (the state's per-particle densities win)
  double friction = 0.0;  // the material's own mu
};

// The contact of a pair of materials (design §4 mixing rules), scaled.
struct PairContact {
  double youngs = 0.0;       // Y*, Pa
  double shear = 0.0;        // G*, Pa
  double friction = 0.0;     // mu of the pair: the smaller of the two
  double restitution = 0.0;  // e
};

struct RunPlan {
  CaseKind kind = CaseKind::shear;
  double dt = 0.0;
  double skin = 0.0;         // Verlet skin, m
  double restitution = 0.0;  // e, one value for every pair
  std::string law;           // the case's [contact] law; empty: the engine's own
  std::vector<PlanMaterial> materials;         // in State::material_names order
  std::vector<std::vector<PairContact>> pairs;  // pairs[a][b], a and b material indices

  // Stages, run in this order. A collision is one production stage from
  // the state, without gravity.
  long long preshear_steps = 0;    // no gravity, no output
  long long production_steps = 0;  // gravity on (shear), output on
  [[nodiscard]] long long total_steps() const { return preshear_steps + production_steps; }
  bool capped = false;             // a step cap cut the stages (a benchmark)

  // Output, in steps counted from the production's start.
  bool write_output = false;  // false: loop timing only (no frames, no wall samples)
  long long frame_every = 0;  // 0: no frames
  long long wall_every = 0;   // 0: no wall samples
  long long progress_every = 1;
  bool contacts = false;       // contact lists with each frame
  bool initial_frame = false;  // a frame of the start (collisions)

  // Start velocities of every state row: the linear profile of design §3
  // for shear (top wall at U, bottom wall at rest), the state's for collisions.
  Vec3List velocity;
  Vec3List angular_velocity;

  // Shear only.
  WallPlanes planes;
  double gap = 0.0;            // h = planes.gap(), m
  double top_velocity = 0.0;   // U, m/s along +x
  double shear_rate = 0.0;     // U / h
  double wall_area = 0.0;      // Lx Lz, m^2
  double load = 0.0;           // P A, N
  double top_wall_mass = 0.0;  // P A / g, kg
  bool constant_volume = false;  // top wall frozen in y at the production's start
  double bed_gravity = 0.0;      // production accelerations along -y, m/s^2
  double intruder_gravity = 0.0;
  // An intruder centre below this y ends the production; none: no stop.
  std::optional<double> stop_height;
};

// The case's materials named in `names`, in that order, as the plan holds
// them (E scaled). Throws EngineError for a name the case does not define.
std::vector<PlanMaterial> plan_materials(const Case& c, const std::vector<std::string>& names);
// The skin of a shear case: its own, else kDefaultSkinFraction of its
// mean diameter (the state preparation uses it too).
double shear_skin(const Case& c);

// Plans `c` from `state`. A positive options.max_steps caps the stages in
// order (pre-shear first) and turns output off; options.write_output false
// turns output off too. Throws EngineError for a state the case cannot run
// from (no walls, no box, a gap that is not positive, an unknown material).
RunPlan make_run_plan(const Case& c, const State& state, const RunOptions& options = {});

}  // namespace dembench
