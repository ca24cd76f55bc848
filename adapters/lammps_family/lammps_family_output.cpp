// The output formats LAMMPS and LIGGGHTS share: `dump custom` (one ITEM:
// block per frame), the rows of a `dump local` (their columns are the
// dialect's), the wall file written by `fix print`. Atom id k is particle
// index k - 1 (make_deck). The decks keep the suite's axes, so vectors pass
// through unchanged.
#include "lammps_family_output.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dembench/error.hpp"

namespace dembench::lammps_family {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<double> to_double(std::string_view s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<long long> to_int(std::string_view s) {
  long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    // dump local writes ids through a %g format: accept integral doubles.
    const auto d = to_double(s);
    if (!d || *d != static_cast<double>(static_cast<long long>(*d))) return std::nullopt;
    return static_cast<long long>(*d);
  }
  return v;
}

// One ITEM: block of a dump file: its step, header of the row section, rows.
struct DumpBlock {
  long long step = 0;
  std::vector<std::string> columns;  // names after "ITEM: ATOMS" / "ITEM: ENTRIES"
  std::vector<std::string> rows;
};

// Reads the blocks of a LAMMPS-style dump file one at a time.
class DumpReader {
 public:
  DumpReader(std::string_view engine, std::filesystem::path path, std::string count_item,
             std::string rows_item)
      : engine_(engine), path_(std::move(path)), count_item_(std::move(count_item)),
        rows_item_(std::move(rows_item)) {
    in_.open(path_);
    if (!in_)
      throw EngineError(fmt::format("The {0} dump {1} is missing: {0} did not write it.", engine_,
                                    path_.string()));
  }

  // False at a clean end of file; throws on a truncated or malformed block.
  bool next(DumpBlock& b) {
    std::string line;
    if (!std::getline(in_, line)) return false;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) fail("expected 'ITEM: TIMESTEP'");
    const auto step = to_int(trimmed(read_line()));
    if (!step) fail("unreadable time step");
    b.step = *step;
    if (read_line().rfind("ITEM: " + count_item_, 0) != 0) fail("expected 'ITEM: " + count_item_ + "'");
    const auto count = to_int(trimmed(read_line()));
    if (!count || *count < 0) fail("unreadable row count");
    if (read_line().rfind("ITEM: BOX BOUNDS", 0) != 0) fail("expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) read_line();
    const std::string header = read_line();
    const std::string tag = "ITEM: " + rows_item_;
    if (header.rfind(tag, 0) != 0) fail("expected '" + tag + "'");
    b.columns.clear();
    for (auto c : split(std::string_view(header).substr(tag.size()))) b.columns.emplace_back(c);
    b.rows.resize(static_cast<std::size_t>(*count));
    for (auto& r : b.rows) r = read_line();
    return true;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw EngineError(fmt::format("The {} dump {} is truncated or malformed near line {}: {}.", engine_,
                                  path_.string(), line_no_, what));
  }

 private:
  static std::string trimmed(const std::string& s) {
    const auto parts = split(s);
    return parts.size() == 1 ? std::string(parts[0]) : std::string();
  }
  std::string read_line() {
    std::string line;
    if (!std::getline(in_, line)) fail("unexpected end of file");
    ++line_no_;
    return line;
  }

  std::string_view engine_;
  std::filesystem::path path_;
  std::string count_item_;
  std::string rows_item_;
  std::ifstream in_;
  long long line_no_ = 1;
};

// Next block whose step differs from the previous one: a `run ... pre no`
// may write the boundary step of two runs twice.
bool next_distinct(DumpReader& r, DumpBlock& b, std::optional<long long>& last) {
  while (r.next(b)) {
    if (last && b.step == *last) continue;
    if (last && b.step < *last) r.fail("time steps go backwards");
    last = b.step;
    return true;
  }
  return false;
}

std::size_t particle_index(long long id, std::size_t n, const DumpReader& r) {
  if (id < 1 || static_cast<std::size_t>(id) > n)
    r.fail(fmt::format("atom id {} is not one of the {} particles of the state", id, n));
  return static_cast<std::size_t>(id - 1);
}

Frame particle_frame(const DumpBlock& b, std::size_t n, double dt, long long offset,
                     const DumpReader& r) {
  static const std::vector<std::string> wanted{"id", "x", "y", "z", "vx", "vy",
                                               "vz", "omegax", "omegay", "omegaz"};
  std::vector<std::size_t> col(wanted.size());
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const auto it = std::find(b.columns.begin(), b.columns.end(), wanted[k]);
    if (it == b.columns.end()) r.fail("the particle dump has no column '" + wanted[k] + "'");
    col[k] = static_cast<std::size_t>(it - b.columns.begin());
  }
  if (b.rows.size() != n)
    r.fail(fmt::format("step {} lists {} atoms, the state has {} (lost atoms?)", b.step,
                       b.rows.size(), n));
  Frame f;
  f.time = static_cast<double>(offset + b.step) * dt;
  f.position.assign(n, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
  f.velocity = f.position;
  f.angular_velocity = f.position;
  std::vector<char> seen(n, 0);
  for (const auto& row : b.rows) {
    const auto v = split(row);
    if (v.size() != b.columns.size()) r.fail(fmt::format("a row of step {} is incomplete", b.step));
    const auto id = to_int(v[col[0]]);
    if (!id) r.fail("unreadable atom id");
    const auto i = particle_index(*id, n, r);
    if (seen[i]) r.fail(fmt::format("atom id {} appears twice at step {}", *id, b.step));
    seen[i] = 1;
    double x[9];
    for (int k = 0; k < 9; ++k) {
      const auto d = to_double(v[col[static_cast<std::size_t>(k) + 1]]);
      if (!d) r.fail(fmt::format("unreadable number at step {}", b.step));
      x[k] = *d;
    }
    f.position[i] = Vec3(x[0], x[1], x[2]);
    f.velocity[i] = Vec3(x[3], x[4], x[5]);
    f.angular_velocity[i] = Vec3(x[6], x[7], x[8]);
  }
  return f;
}

ContactList contact_list(const DumpBlock& b, const ParticleTable& p, const OutputDialect& dialect,
                         const DumpReader& r) {
  const std::size_t n = p.size();
  const auto columns = static_cast<std::size_t>(dialect.contact_columns);
  if (!b.rows.empty() && b.columns.size() != columns)
    r.fail(fmt::format("the contact dump has {} columns, expected {}", b.columns.size(), columns));
  ContactList c;
  c.pair.reserve(b.rows.size());
  std::vector<double> x(columns);
  for (const auto& row : b.rows) {
    const auto v = split(row);
    if (v.size() != columns) r.fail(fmt::format("a row of step {} is incomplete", b.step));
    for (std::size_t k = 0; k < columns; ++k) {
      const auto d = to_double(v[k]);
      if (!d) r.fail(fmt::format("unreadable number at step {}", b.step));
      x[k] = *d;
    }
    const ContactRow cr = dialect.contact_row(x);
    const auto i = particle_index(cr.id_i, n, r);
    const auto j = particle_index(cr.id_j, n, r);
    double overlap = 0.0;
    if (cr.overlap) {
      overlap = *cr.overlap;
    } else {
      overlap = p.radius[i] + p.radius[j] - cr.distance;
      if (!(overlap > 0.0)) continue;
    }
    c.pair.push_back({static_cast<std::int64_t>(i), static_cast<std::int64_t>(j)});
    c.overlap.push_back(overlap);
    c.force_normal.push_back(cr.force_normal);
    c.force_tangential.push_back(cr.force_tangential);
  }
  return c;
}

std::vector<WallSample> read_walls(const std::filesystem::path& path, const Deck& plan, long long steps_run,
                                   const OutputDialect& dialect) {
  const double dt = plan.dt;
  const long long offset = plan.output_offset, every = plan.wall_every;
  std::ifstream in(path);
  if (!in)
    throw EngineError(fmt::format("The {0} wall file {1} is missing: {0} did not write it.", dialect.engine,
                                  path.string()));
  std::vector<WallSample> out;
  std::string line;
  long long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const auto v = split(line);
    std::vector<double> x;
    for (auto s : v)
      if (const auto d = to_double(s)) x.push_back(*d);
    if (v.size() != 10 || x.size() != 10)
      throw EngineError(fmt::format(
          "The {} wall file {} is truncated or malformed at line {}: expected 10 numbers.", dialect.engine,
          path.string(), line_no));
    if (dialect.wall_row_at_step_zero && x[0] == 0.0) continue;
    WallSample w;
    w.time = (static_cast<double>(offset) + x[0]) * dt;
    w.top_position = Vec3(x[1], x[2], x[3]);
    w.top_force = Vec3(x[4], x[5], x[6]);
    w.bottom_force = Vec3(x[7], x[8], x[9]);
    out.push_back(w);
  }
  const auto expected = static_cast<std::size_t>(std::max(0LL, steps_run - offset) / every);
  if (out.size() != expected)
    throw EngineError(fmt::format(
        "The {} wall file {} holds {} samples, but {} steps at one sample every {} steps "
        "should give {}: it is truncated.",
        dialect.engine, path.string(), out.size(), steps_run - offset, every, expected));
  return out;
}

}  // namespace

void convert_output(const std::filesystem::path& run_dir, const Deck& plan,
                    const TrajectoryHeader& header, const Box& box, const Timing& timing,
                    long long steps_run, const std::filesystem::path& out, const OutputDialect& dialect) {
  const auto n = plan.particles.size();
  std::vector<WallSample> walls;
  if (plan.walls) walls = read_walls(run_dir / kWallFile, plan, steps_run, dialect);

  const auto partial = std::filesystem::path(out.string() + ".partial");
  try {
    TrajectoryHeader h = header;
    // The deck averages the wall forces over each interval (wall_block).
    if (plan.walls) h.wall_force_sampling = WallForceSampling::interval_mean;
    TrajectoryWriter writer(out, h, box, plan.particles);
    if (plan.frame_every > 0) {
      DumpReader particles(dialect.engine, run_dir / kParticleDump, "NUMBER OF ATOMS", "ATOMS");
      std::optional<DumpReader> contacts;
      if (plan.contacts) contacts.emplace(dialect.engine, run_dir / kContactDump, "NUMBER OF ENTRIES", "ENTRIES");
      DumpBlock pb, cb;
      std::optional<long long> last_p, last_c;
      long long expected_step = 0;
      while (next_distinct(particles, pb, last_p)) {
        if (pb.step != expected_step)
          particles.fail(fmt::format("found step {} where step {} was due", pb.step, expected_step));
        const Frame f = particle_frame(pb, n, plan.dt, plan.output_offset, particles);
        if (contacts) {
          if (!next_distinct(*contacts, cb, last_c) || cb.step != pb.step)
            contacts->fail(fmt::format("no contact list for step {}", pb.step));
          const ContactList cl = contact_list(cb, plan.particles, dialect, *contacts);
          writer.append_frame(f, &cl);
        } else {
          writer.append_frame(f);
        }
        expected_step += plan.frame_every;
      }
      const long long output_steps = steps_run - plan.output_offset;
      if (expected_step <= output_steps)
        particles.fail(fmt::format("the last frame is step {}, but {} ran {} steps after it",
                                   expected_step - plan.frame_every, dialect.engine, output_steps));
    }
    for (const auto& w : walls) writer.append_walls(w);
    writer.set_timing(timing);
    writer.close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
    throw;
  }
}

}  // namespace dembench::lammps_family
