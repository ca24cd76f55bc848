#pragma once
// Reading what LAMMPS wrote (log, particle and contact dumps, wall file)
// and converting it into the common trajectory, so nothing downstream ever
// sees LAMMPS's formats. Internal to the adapter; a header for its tests.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dembench/trajectory.hpp"
#include "lammps_input.hpp"

namespace dembench::lammps {

struct LogSummary {
  std::string version;             // from the banner, e.g. "29 Sep 2021 - Update 2"
  double loop_seconds = 0.0;       // sum over every "Loop time of" line
  long long steps = 0;             // sum of their step counts
  int runs = 0;                    // number of "Loop time of" lines
  long long dangerous_builds = 0;  // sum of "Dangerous builds = N"
  bool lost_atoms = false;
  std::vector<std::string> errors;  // lines starting with "ERROR"
};

// Throws EngineError if the log cannot be read.
LogSummary parse_log(const std::filesystem::path& log);
// The same on text, for the unit tests.
LogSummary parse_log_text(const std::string& text);

// Progress from a log's text: the step of the last thermo row of the current
// stage, and whether the deck's "# production" marker has been echoed
// (LAMMPS echoes the input into its log, and the step restarts at 0 there).
struct LogProgress {
  bool production = false;
  long long step = 0;
};
std::optional<LogProgress> parse_log_progress(const std::string& text, bool production_seen);
// The same on the last `tail_bytes` of the log file.
std::optional<LogProgress> read_log_progress(const std::filesystem::path& log, bool production_seen,
                                             std::size_t tail_bytes = 16384);

// Converts the dumps in `run_dir` described by `plan` into the trajectory
// `out` (written to out.partial, renamed when complete). `steps_run` is the
// number of steps LAMMPS reports in all; output step s is run step
// plan.output_offset + s. Every frame and wall sample up to the last step must
// be present and complete, otherwise EngineError and no file is left behind.
void convert_output(const std::filesystem::path& run_dir, const Deck& plan, const TrajectoryHeader& header,
                    const Box& box, const Timing& timing, long long steps_run, const std::filesystem::path& out);

}  // namespace dembench::lammps
