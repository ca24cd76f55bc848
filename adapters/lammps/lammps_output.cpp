// LAMMPS's dumps and wall file, read by the family's reader
// (lammps_family_output.cpp) with LAMMPS's `dump local` of compute
// property/local + pair/local (9 columns); the log is lammps_log.cpp.
#include "lammps_output.hpp"

#include "lammps_family_output.hpp"

namespace dembench::lammps {
namespace {

// Columns: id i, id j, centre distance, normal force on i (3), tangential
// force on i (3). pair/local lists every pair within the neighbour cutoff:
// the overlap comes from the radii, and only overlapping pairs are contacts.
lammps_family::ContactRow contact_row(std::span<const double> x) {
  lammps_family::ContactRow r;
  r.id_i = static_cast<long long>(x[0]);
  r.id_j = static_cast<long long>(x[1]);
  r.distance = x[2];
  r.force_normal = Vec3(x[3], x[4], x[5]);
  r.force_tangential = Vec3(x[6], x[7], x[8]);
  return r;
}

}  // namespace

void convert_output(const std::filesystem::path& run_dir, const Deck& plan, const TrajectoryHeader& header,
                    const Box& box, const Timing& timing, long long steps_run, const std::filesystem::path& out) {
  // LAMMPS's fix print also prints at the run's set-up (step 0), a mean over
  // no interval: the samples are those at k >= 1 (docs/trajectory_schema.md).
  static constexpr lammps_family::OutputDialect dialect{
      .engine = "LAMMPS", .contact_columns = 9, .contact_row = &contact_row, .wall_row_at_step_zero = true};
  lammps_family::convert_output(run_dir, plan, header, box, timing, steps_run, out, dialect);
}

}  // namespace dembench::lammps
