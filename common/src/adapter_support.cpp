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

void write_text_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  std::filesystem::create_directories(dir);
  const auto tmp = dir / fmt::format(".{}.{}.tmp", file.filename().string(), ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(fmt::format("Cannot write {}.", tmp.string()));
    out << text;
    out.flush();
    if (!out) throw Error(fmt::format("Writing {} failed (disk full?).", tmp.string()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(fmt::format("Cannot rename {} to {}: {}.", tmp.string(), file.string(), ec.message()));
  }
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
