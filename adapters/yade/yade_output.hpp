#pragma once
// The YADE driver's raw output (yade_output.h5) and its conversion into the
// common trajectory. The raw file keeps YADE's own conventions so that the
// sign and axis mapping lives here, in one tested place:
//   /frames/time (F), position, velocity, angular_velocity (F x N x 3), rows =
//       the state's particle rows, x and z wrapped into [0, L)
//   /contacts/offset (F+1), id_pair (C x 2, particle rows of YADE's id1, id2),
//       penetration_depth (C), normal_force, shear_force (C x 3, YADE's
//       i.phys.normalForce and i.phys.shearForce: the force on id2 from id1)
//   /walls/time (T), top_position, top_force, bottom_force (T x 3; forces by
//       the particles on each wall, summed over its spheres)
//   root attributes: yade_version, threads, steps, dt, loop_seconds,
//       startup_seconds
#include <filesystem>

#include "dembench/trajectory.hpp"

namespace dembench::yade {

struct RawSummary {
  std::string yade_version;
  Timing timing;
};

// Reads the root attributes only.
RawSummary read_raw_summary(const std::filesystem::path& raw);

// Converts `raw` into the common trajectory `out` (via TrajectoryWriter, so a
// failure leaves only out.partial). Throws EngineError naming the dataset on
// any inconsistency. Returns the run's timing as recorded by the driver.
Timing convert_output(const std::filesystem::path& raw, const TrajectoryHeader& header, const Box& box,
                      const ParticleTable& particles, const std::filesystem::path& out);

}  // namespace dembench::yade
