#pragma once
// Reading the dumps and the wall file a LAMMPS-family engine wrote and
// converting them into the common trajectory. The particle dump (`dump
// custom`) and the wall file (`fix print`) are the same in LAMMPS and
// LIGGGHTS; the contact dump's columns and the wall file's first row differ,
// so each adapter describes them in an OutputDialect. Internal to the two
// adapters.
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

#include "dembench/trajectory.hpp"
#include "lammps_family_input.hpp"

namespace dembench::lammps_family {

// One row of the contact dump, in the suite's terms.
struct ContactRow {
  long long id_i = 0, id_j = 0;
  // Given by the engine; otherwise computed from the radii and `distance`,
  // and a pair whose spheres do not overlap is no contact (neighbour lists
  // also list pairs within the cutoff that do not touch).
  std::optional<double> overlap;
  double distance = 0.0;  // centre distance
  Vec3 force_normal = Vec3::Zero();
  Vec3 force_tangential = Vec3::Zero();
};

struct OutputDialect {
  std::string_view engine;  // the name every message gives, e.g. "LAMMPS"
  int contact_columns = 0;  // numbers in each row of the contact dump
  // Reads one row; `x` holds its contact_columns numbers.
  ContactRow (*contact_row)(std::span<const double> x) = nullptr;
  // The wall file has a row at step 0 (fix print at the run's set-up), a
  // mean over no interval, which is not a sample.
  bool wall_row_at_step_zero = false;
};

// Converts the dumps in `run_dir` described by `plan` into the trajectory
// `out` (written to out.partial, renamed when complete). `steps_run` is the
// number of steps the engine reports in all; output step s is run step
// plan.output_offset + s. Every frame and wall sample up to the last step must
// be present and complete, otherwise EngineError and no file is left behind.
void convert_output(const std::filesystem::path& run_dir, const Deck& plan, const TrajectoryHeader& header,
                    const Box& box, const Timing& timing, long long steps_run, const std::filesystem::path& out,
                    const OutputDialect& dialect);

}  // namespace dembench::lammps_family
