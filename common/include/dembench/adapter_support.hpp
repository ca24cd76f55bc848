#pragma once
// Small pieces every adapter needs, written once: the trajectory header of a
// run, the tail of an engine's logs for an error, and a
// process run that reports progress while it lasts.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/output_file.hpp"  // write_text_file_atomically, for the adapters
#include "dembench/subprocess.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {

// Lines of an engine's log carried by an EngineError.
inline constexpr int kLogTailLines = 25;

// The header of a trajectory that `engine` (its registered name) at
// `engine_version` wrote for case `c`.
TrajectoryHeader trajectory_header(const Case& c, const std::string& engine, const std::string& engine_version,
                                   WallForceSampling sampling = WallForceSampling::instantaneous);

// The last `lines` lines of the first log that exists, followed by those of
// every other existing, non-empty log under a "--- NAME ---" line; empty when
// none exists.
std::string log_tails(const std::vector<std::filesystem::path>& logs, int lines = kLogTailLines);

// run_process(spec), calling `poll` about once a second while the process
// runs (an engine's progress read from the files it writes); `poll` must not
// throw. With an empty `poll` this is run_process.
ProcessResult run_process_polling(const ProcessSpec& spec, const std::function<void()>& poll);

}  // namespace dembench
