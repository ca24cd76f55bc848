// LIGGGHTS's output: the log here; the dumps and the wall file through the
// family's reader (lammps_family_output.cpp) with the `dump local` of compute
// pair/gran/local, 19 columns.
#include "liggghts_output.hpp"

#include <fstream>
#include <regex>

#include <fmt/format.h>

#include "dembench/error.hpp"
#include "lammps_family_output.hpp"

namespace dembench::liggghts {
namespace {

// Columns: pos i (0-2), pos j (3-5), id i, id j, periodic flag (6-8),
// force on i (9-11), its normal (12-14) and tangential (15-17) parts, overlap (18).
lammps_family::ContactRow contact_row(std::span<const double> x) {
  lammps_family::ContactRow r;
  r.id_i = static_cast<long long>(x[6]);
  r.id_j = static_cast<long long>(x[7]);
  r.overlap = x[18];
  r.force_normal = Vec3(x[12], x[13], x[14]);
  r.force_tangential = Vec3(x[15], x[16], x[17]);
  return r;
}

}  // namespace

LogSummary parse_log(const std::filesystem::path& log) {
  std::ifstream in(log);
  if (!in)
    throw EngineError(fmt::format("The LIGGGHTS log {} is missing: LIGGGHTS did not start.",
                                  log.string()),
                      log.string());
  static const std::regex version(R"(LIGGGHTS \(Version LIGGGHTS-PUBLIC ([0-9.]+))");
  static const std::regex loop(R"(^Loop time of ([0-9.eE+-]+) on [0-9]+ procs.* for ([0-9]+) steps)");
  static const std::regex danger(R"(^Dangerous builds = ([0-9]+))");
  LogSummary s;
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

void convert_output(const std::filesystem::path& run_dir, const Deck& plan,
                    const TrajectoryHeader& header, const Box& box, const Timing& timing,
                    long long steps_run, const std::filesystem::path& out) {
  static constexpr lammps_family::OutputDialect dialect{
      .engine = "LIGGGHTS", .contact_columns = 19, .contact_row = &contact_row, .wall_row_at_step_zero = false};
  lammps_family::convert_output(run_dir, plan, header, box, timing, steps_run, out, dialect);
}

}  // namespace dembench::liggghts
