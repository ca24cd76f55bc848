#pragma once
// The observables of one run (design §7), extracted from the common trajectory
// alone so every engine is measured by exactly the same code.
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dembench/trajectory.hpp"

namespace dembench {
struct Case;
}

namespace dembench::validation {

inline constexpr const char* kObservablesSchema = "dembench-observables";
inline constexpr int kObservablesSchemaMajor = 1;
inline constexpr int kObservablesSchemaMinor = 2;  // 1.1: health, gravity accelerations; 1.2: contact_law, conditions_sha256

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One value with its uncertainty and how that uncertainty was obtained.
struct Measurement {
  double value = kNaN;
  double uncertainty = kNaN;  // one standard error
  std::string unit;
  std::string method;         // "block average", "intruder spread", "propagated", "exact"
  double tau_int = kNaN;      // integrated correlation time, samples
  double tau_int_seconds = kNaN;
  long long block_size = 0;   // samples per block
  long long blocks = 0;
  long long samples = 0;
  double spread = kNaN;       // v_s: standard deviation over the intruders
  [[nodiscard]] bool valid() const { return std::isfinite(value); }
};

// The part of the run that was measured, and why it starts and ends there.
struct SteadyWindow {
  double stage_start = 0.0;   // production start from the case stages (end of pre-shear)
  double t_start = 0.0;       // after the stationarity test
  double t_end = 0.0;
  long long frames = 0;
  long long wall_samples = 0;
  long long dropped_blocks = 0;  // leading blocks removed by the stationarity test
  long long test_blocks = 0;
  std::string end_reason;     // "end of trajectory", "intruder near bottom wall", "requested"
};

// Everything about the run that the checks and the report need besides the
// measured values: taken from the case text and the trajectory header.
struct RunInfo {
  std::string engine;
  std::string engine_version;
  std::string case_name;
  std::string case_sha256;
  // The case's [contact] law (empty: the engine's own) and the hash of its
  // conditions without the law (Case::conditions_sha256): the law
  // decomposition pairs runs by it.
  std::string contact_law;
  std::string conditions_sha256;
  std::string source;          // trajectory path
  double diameter = kNaN;      // mean diameter d, m
  double rho_light = kNaN;
  double rho_heavy = kNaN;
  double g = 9.81;
  bool full_gravity = false;         // gravity_mode == "full"
  // "modified", "intruder_weight" or "full"; empty: from full_gravity (fill_gravity).
  std::string gravity_mode;
  double bed_gravity = kNaN;         // m/s^2 on bed particles in production (NaN: from the mode)
  double intruder_gravity = kNaN;    // m/s^2 on intruders in production
  bool constant_volume = false;
  double pressure_setpoint = kNaN;
  double top_velocity = kNaN;
  double stiffness_scale = kNaN;
  double rigidity_kappa = kNaN;
  double restitution = kNaN;
  double dt = kNaN;
  double lx = kNaN;
  double lz = kNaN;
  double preshear_time = 0.0;
  long long n_total = 0;
  long long n_bed = 0;
  long long n_intruder = 0;
  long long n_wall = 0;
  long long steps = 0;
  double loop_seconds = kNaN;
};

// Whether the run was steady and held its set boundary over the window
// (docs/design.md, "Run health"). Every claim excludes unhealthy runs; the
// report lists them with their reasons.
struct RunHealth {
  bool judged = false;          // false: no wall record or no set pressure to judge by
  bool healthy = false;         // judged and every criterion met
  // Still changing over the window (drift, stationarity or too short a
  // window to tell): a longer pre-shear may make it steady.
  bool settling = false;
  std::vector<std::string> reasons;  // one full sentence per criterion not met
  double top_expected = kNaN;       // Pa: the set P (constant pressure)
  double top_measured = kNaN;       // Pa, window mean
  double bottom_expected = kNaN;    // Pa: P + the intruders' (and bed's) gravitational load per area
  double bottom_measured = kNaN;
  double pressure_tolerance = kNaN; // relative
  double gap_drift = kNaN;          // relative change of the gap over the window (trend x duration / mean)
  double gap_drift_err = kNaN;
  double gap_drift_max = kNaN;
};

struct Observables {
  RunInfo run;
  SteadyWindow window;
  RunHealth health;
  std::map<std::string, Measurement> values;
  // Throws Error naming the observable when absent.
  [[nodiscard]] const Measurement& at(const std::string& name) const;
  [[nodiscard]] double value(const std::string& name) const;  // NaN when absent
};

struct ExtractOptions {
  double wall_exclusion_d = 2.0;       // central region: this many d from each wall surface
  double bin_width_d = 1.0;            // velocity-profile bins
  double local_half_width_d = 2.0;     // full gravity: profile fitted within this of the intruders
  double stop_intruder_distance_d = 2.0;  // window ends when an intruder gets this close to the bottom
  bool stationarity_test = true;
  long long stationarity_blocks = 10;
  double stationarity_sigma = 3.0;
  std::optional<double> t_start;       // overrides the case stages when set
  std::optional<double> t_end;
  // Run health (RunHealth): wall pressures within this relative tolerance of
  // their expected values, and the gap's drift over the window below this.
  double health_pressure_tolerance = 0.10;
  double health_gap_drift_max = 0.02;
};

// The most velocity-profile bins one frame may have. A bed is tens of
// diameters high, so more than this is a mistyped bin width (or a diameter
// that does not fit the box), not a resolution: refused, not allocated.
inline constexpr double kMaxProfileBins = 1e5;

// Throws Error naming the option (by its `dembench extract` flag where it
// has one) unless every width, distance and tolerance is finite and not
// negative, the bin width, the local half-width, the stationarity sigma and
// the health tolerances positive, and t_start, t_end finite with
// t_start < t_end. extract() calls it, so every caller is protected.
void validate_options(const ExtractOptions& options);

// Names of the values extract() fills (those that the run supports).
namespace obs {
inline constexpr const char* shear_rate = "shear_rate";
inline constexpr const char* shear_rate_local = "shear_rate_local";
inline constexpr const char* pressure = "pressure";
inline constexpr const char* pressure_top = "pressure_top";
inline constexpr const char* pressure_bottom = "pressure_bottom";
inline constexpr const char* shear_stress = "shear_stress";
inline constexpr const char* shear_stress_top = "shear_stress_top";
inline constexpr const char* shear_stress_bottom = "shear_stress_bottom";
inline constexpr const char* mu_eff = "mu_eff";
inline constexpr const char* packing_fraction = "packing_fraction";
inline constexpr const char* coordination_number = "coordination_number";
inline constexpr const char* inertia_number = "inertia_number";
inline constexpr const char* shear_rate_dimless = "shear_rate_dimless";
inline constexpr const char* segregation_velocity = "segregation_velocity";
inline constexpr const char* segregation_velocity_dimless = "segregation_velocity_dimless";
inline constexpr const char* density_ratio = "density_ratio";
inline constexpr const char* max_overlap = "max_overlap";  // largest contact overlap / d
}  // namespace obs

// RunInfo from the case (parsed from header.case_text) and the trajectory.
RunInfo run_info(const Trajectory& t);
RunInfo run_info(const Trajectory& t, const Case& c);

// Sets bed_gravity and intruder_gravity from gravity_mode, g and the
// densities where they are not known (synthetic runs, observables 1.0).
void fill_gravity(RunInfo& r);

// The full extractor: run_info(t) then extract(t, info, options).
Observables extract(const Trajectory& t, const ExtractOptions& options = {});
// Core, usable without a case text (synthetic trajectories in tests).
Observables extract(const Trajectory& t, const RunInfo& info, const ExtractOptions& options = {});

nlohmann::json to_json(const Observables& o);
Observables observables_from_json(const nlohmann::json& j, const std::string& label);
Observables read_observables(const std::filesystem::path& file);
// Atomic: written to a temporary file in the same folder, then renamed.
void write_observables(const std::filesystem::path& file, const Observables& o);

// A readable table of the values, for the terminal.
std::string format_table(const Observables& o);

}  // namespace dembench::validation
