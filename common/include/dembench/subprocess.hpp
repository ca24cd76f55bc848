#pragma once
// Launching external engines: an argument vector (never a shell string), a
// working folder, stdout+stderr into a log file, and a timeout.
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dembench {

struct ProcessSpec {
  std::vector<std::string> argv;                 // argv[0] looked up on PATH if not absolute
  std::filesystem::path work_dir;                // created if missing
  std::filesystem::path log;                     // stdout and stderr appended here
  std::chrono::seconds timeout{0};               // 0: no limit
  std::map<std::string, std::string> env;        // added to / overriding the environment
};

struct ProcessResult {
  int exit_code = -1;        // valid when !timed_out && !signalled
  bool timed_out = false;
  bool signalled = false;
  int signal = 0;
  double wall_seconds = 0.0;
};

// Runs to completion (or timeout: the whole process group is killed).
// Throws EngineError only when the process cannot be started at all.
ProcessResult run_process(const ProcessSpec& spec);

// Runs and captures stdout+stderr as a string (for version probes).
// Returns nullopt when the executable cannot be started.
std::optional<std::string> capture_output(const std::vector<std::string>& argv,
                                          std::chrono::seconds timeout = std::chrono::seconds(20));

// PATH lookup; empty when not found.
std::filesystem::path find_executable(const std::string& name);

// Last n lines of a text file (for error messages).
std::string tail_lines(const std::filesystem::path& file, int n = 20);

}  // namespace dembench
