// Pieces shared by every adapter (adapter_support.hpp).
#include "dembench/adapter_support.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <future>
#include <system_error>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"

namespace dembench {

TrajectoryHeader trajectory_header(const Case& c, const std::string& engine, const std::string& engine_version,
                                   WallForceSampling sampling) {
  TrajectoryHeader h;
  h.engine = engine;
  h.engine_version = engine_version;
  h.case_name = c.name;
  h.case_sha256 = c.sha256();
  h.case_text = c.source_text;
  h.wall_force_sampling = sampling;
  return h;
}

std::string log_tails(const std::vector<std::filesystem::path>& logs, int lines) {
  std::string out;
  bool first = true;
  for (const auto& log : logs) {
    std::error_code ec;
    if (!std::filesystem::exists(log, ec)) continue;
    if (first) {
      out = tail_lines(log, lines);
      first = false;
    } else if (std::filesystem::file_size(log, ec) > 0 && !ec) {
      out += fmt::format("\n--- {} ---\n{}", log.filename().string(), tail_lines(log, lines));
    }
  }
  return out;
}

ProcessResult run_process_polling(const ProcessSpec& spec, const std::function<void()>& poll) {
  if (!poll) return run_process(spec);
  auto job = std::async(std::launch::async, [&spec] { return run_process(spec); });
  while (job.wait_for(std::chrono::seconds(1)) != std::future_status::ready) poll();
  return job.get();
}

}  // namespace dembench
