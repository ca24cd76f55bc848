#pragma once
// What a campaign job's log says: its live progress, the line that explains
// a failure, and how a process ended.
#include <filesystem>
#include <string>

#include "dembench/subprocess.hpp"

namespace dembench::cli {

// The last "stage t = X / Y s" progress line, for the live display.
std::string progress_of(const std::filesystem::path& log);

// The line that says why a job failed: dembench's own, with the engine's
// error line when that adds the cause.
std::string last_error_line(const std::filesystem::path& log);

// "timed out after N s", "killed by signal N" or "exit status N".
std::string describe_exit(const ProcessResult& r, int timeout_seconds);

// Appends `text` to the log (a note between attempts).
void append_to_log(const std::filesystem::path& log, const std::string& text);

}  // namespace dembench::cli
