// The LAMMPS log: its summary once the run has ended (banner version, loop
// times, errors, lost atoms, dangerous builds), and its progress while it runs.
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "lammps_output.hpp"

namespace dembench::lammps {

LogSummary parse_log_text(const std::string& text) {
  static const std::regex version(R"(^LAMMPS \(([^)]+)\))");
  static const std::regex loop(R"(^Loop time of ([0-9.eE+-]+) on [0-9]+ procs.* for ([0-9]+) steps)");
  static const std::regex danger(R"(^Dangerous builds = ([0-9]+))");
  LogSummary s;
  std::istringstream in(text);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (s.version.empty() && std::regex_search(line, m, version)) s.version = m[1].str();
    if (std::regex_search(line, m, loop)) {
      s.loop_seconds += std::stod(m[1].str());
      s.steps += std::stoll(m[2].str());
      ++s.runs;
    } else if (std::regex_search(line, m, danger)) {
      s.dangerous_builds += std::stoll(m[1].str());
    }
    if (line.rfind("ERROR", 0) == 0) s.errors.push_back(line);
    if (line.find("Lost atoms") != std::string::npos) s.lost_atoms = true;
  }
  return s;
}

LogSummary parse_log(const std::filesystem::path& log) {
  std::ifstream in(log);
  if (!in)
    throw EngineError(fmt::format("The LAMMPS log {} is missing: LAMMPS did not start.", log.string()),
                      log.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_log_text(text.str());
}

std::optional<LogProgress> parse_log_progress(const std::string& text, bool production_seen) {
  // A thermo row of `thermo_style custom step atoms ke`: two integers, a number.
  static const std::regex row(R"(^\s*([0-9]+)\s+[0-9]+\s+[-+0-9.eE]+\s*$)");
  LogProgress p;
  p.production = production_seen;
  bool found = false;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# production", 0) == 0) {
      p.production = true;
      p.step = 0;
      continue;
    }
    std::smatch m;
    if (std::regex_match(line, m, row)) {
      p.step = std::stoll(m[1].str());
      found = true;
    }
  }
  if (!found && p.production == production_seen) return std::nullopt;
  return p;
}

std::optional<LogProgress> read_log_progress(const std::filesystem::path& log, bool production_seen,
                                             std::size_t tail_bytes) {
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const auto size = static_cast<std::size_t>(in.tellg());
  const std::size_t start = size > tail_bytes ? size - tail_bytes : 0;
  in.seekg(static_cast<std::streamoff>(start));
  std::string text(size - start, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  // A partial first line of the tail is not a whole row: drop it.
  if (start > 0) text.erase(0, text.find('\n') == std::string::npos ? text.size() : text.find('\n') + 1);
  return parse_log_progress(text, production_seen);
}

}  // namespace dembench::lammps
