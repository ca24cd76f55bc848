#include "job_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <regex>

namespace dembench::cli {

namespace fs = std::filesystem;

// The last "t = X / Y s" a job's progress line wrote, for the live display.
std::string progress_of(const fs::path& log) {
  std::error_code ec;
  const auto size = fs::file_size(log, ec);
  if (ec || size == 0) return "starting";
  std::ifstream in(log, std::ios::binary);
  const std::streamoff tail = std::min<std::streamoff>(static_cast<std::streamoff>(size), 400);
  in.seekg(-tail, std::ios::end);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.read(text.data(), tail);
  static const std::regex re(R"(([A-Za-z-]+) +t = ([0-9.eE+-]+) / ([0-9.eE+-]+) s)");
  std::string last;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    last = fmt::format("{} {}/{} s", (*it)[1].str(), (*it)[2].str(), (*it)[3].str());
  return last.empty() ? "running" : last;
}

std::string last_error_line(const fs::path& log) {
  const std::string tail = tail_lines(log, 40);
  // The last dembench line says that the job failed; the engine's own error
  // line (LIGGGHTS "ERROR: ...", a Python "...Error: ...") says why.
  std::string found, cause;
  for (std::size_t start = 0; start < tail.size();) {
    const auto end = std::min(tail.find('\n', start), tail.size());
    const std::string line = tail.substr(start, end - start);
    if (const auto at = line.find("dembench:"); at != std::string::npos)
      found = line.substr(at);
    else if (line.rfind("ERROR", 0) == 0 || line.find("Error:") != std::string::npos)
      cause = line;
    start = end + 1;
  }
  if (!found.empty()) {
    // EngineError's first line ends where its log tail begins.
    const std::string lead = "; its last lines:";
    if (found.size() >= lead.size() &&
        found.compare(found.size() - lead.size(), lead.size(), lead) == 0) {
      found.resize(found.size() - lead.size());
      found += '.';
    }
    return cause.empty() || found.find(cause) != std::string::npos ? found : found + " — " + cause;
  }
  if (!cause.empty()) return cause;
  const auto lines = tail_lines(log, 3);
  return lines.empty() ? "no output" : lines;
}

std::string describe_exit(const ProcessResult& r, int timeout) {
  if (r.timed_out) return fmt::format("timed out after {} s", timeout);
  if (r.signalled) return fmt::format("killed by signal {}", r.signal);
  return fmt::format("exit status {}", r.exit_code);
}

void append_to_log(const fs::path& log, const std::string& text) {
  std::ofstream out(log, std::ios::app | std::ios::binary);
  out << text;
}

}  // namespace dembench::cli
