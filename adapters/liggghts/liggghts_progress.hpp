#pragma once
// Progress of a running LIGGGHTS, read from the tail of its log: the last
// thermo row's step, and whether the production (the deck's "# production"
// section, where the step count restarts at 0) has begun.
#include <filesystem>
#include <optional>
#include <string>

namespace dembench::liggghts {

struct LogProgress {
  bool production = false;  // the "# production" marker has been echoed
  long long step = 0;       // of the current stage (LIGGGHTS counts from 0 in each)
};

// Reads the last `tail_bytes` of `log`; nullopt when it has no thermo row yet.
// `production_seen` carries the marker over from earlier polls, since it may
// have left the tail.
std::optional<LogProgress> read_log_progress(const std::filesystem::path& log, bool production_seen,
                                             std::size_t tail_bytes = 16384);

// The same on text, for the unit test.
std::optional<LogProgress> parse_log_progress(const std::string& text, bool production_seen);

}  // namespace dembench::liggghts
