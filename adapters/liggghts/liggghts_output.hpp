#pragma once
// Reading what LIGGGHTS wrote (log, particle and contact dumps, wall file)
// and converting it into the common trajectory, so nothing downstream ever
// sees LIGGGHTS's formats. Internal to the adapter; a header for its tests.
#include <filesystem>
#include <string>
#include <vector>

#include "dembench/trajectory.hpp"
#include "liggghts_input.hpp"

namespace dembench::liggghts {

struct LogSummary {
  std::string version;            // from the banner, e.g. "3.8.0"
  double loop_seconds = 0.0;      // sum over every "Loop time of" line
  long long steps = 0;            // sum of their step counts
  int runs = 0;                   // number of "Loop time of" lines
  long long dangerous_builds = 0; // sum of "Dangerous builds = N"
  bool lost_atoms = false;
  std::vector<std::string> errors;  // lines starting with "ERROR"
};

// Throws EngineError if the log cannot be read.
LogSummary parse_log(const std::filesystem::path& log);

// Converts the dumps in `run_dir` described by `plan` into the trajectory
// `out` (written to out.partial, renamed when complete). `steps_run` is the
// number of steps LIGGGHTS reports in all; output step s is run step
// plan.output_offset + s. Every frame and wall sample up to the last step must
// be present and complete, otherwise EngineError and no file is left behind.
void convert_output(const std::filesystem::path& run_dir, const Deck& plan,
                    const TrajectoryHeader& header, const Box& box, const Timing& timing,
                    long long steps_run, const std::filesystem::path& out);

}  // namespace dembench::liggghts
