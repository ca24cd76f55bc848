// LAMMPS (29Sep2021, GRANULAR package) behind the Engine interface: write
// the run plan as a deck (lammps_input), run /usr/bin/lmp (under mpirun for
// ranks > 1) in its own folder, check its log, convert its dumps
// (lammps_output).
#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <regex>
#include <thread>

#include <fmt/format.h>

#include "dembench/adapter_support.hpp"
#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"
#include "lammps_input.hpp"
#include "lammps_output.hpp"

namespace dembench {
namespace {

// The name this engine is registered under (adapters/registry.cpp).
constexpr const char* kEngineName = "lammps";
constexpr const char* kPackage = "lammps";

// `lmp -h` prints the version and the installed packages and exits; the
// adapter needs pair_style granular, i.e. the GRANULAR package.
Availability probe_lammps() {
  Availability a;
  a.debian_package = kPackage;
  a.executable = find_executable("lmp");
  if (a.executable.empty()) {
    a.reason = fmt::format("lmp not found on PATH: install the Debian package {}.", kPackage);
    return a;
  }
  const auto out = capture_output({a.executable.string(), "-h"});
  if (!out) {
    a.reason = fmt::format("lmp was found at {} but could not be started.", a.executable.string());
    return a;
  }
  std::smatch m;
  if (!std::regex_search(*out, m, std::regex(R"(Massively Parallel Simulator - ([^\n]+))"))) {
    a.reason = fmt::format("lmp at {} started but printed no version the suite recognises.", a.executable.string());
    return a;
  }
  a.version = m[1].str();
  while (!a.version.empty() && (a.version.back() == ' ' || a.version.back() == '\r')) a.version.pop_back();
  a.found = true;
  a.runnable = std::regex_search(*out, std::regex(R"(\bGRANULAR\b)"));
  if (!a.runnable)
    a.reason = fmt::format("lmp at {} ({}) lacks the GRANULAR package that pair_style granular needs.",
                           a.executable.string(), a.version);
  return a;
}

std::filesystem::path make_run_dir(const RunOptions& o) {
  if (!o.work_dir.empty()) {
    std::filesystem::create_directories(o.work_dir);
    return std::filesystem::absolute(o.work_dir);  // LAMMPS runs inside it
  }
  std::string tmpl = (std::filesystem::temp_directory_path() / "dembench-lammps-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr)
    throw EngineError(fmt::format("Could not create a run folder from the template {}.", tmpl));
  return tmpl;
}

// The argument vector: lmp itself, under mpirun for more than one rank.
ProcessSpec process_spec(const Availability& a, const lammps::Deck& deck, const std::filesystem::path& dir,
                         const RunOptions& options) {
  ProcessSpec spec;
  spec.work_dir = dir;
  spec.log = dir / lammps::kScreenFile;
  spec.timeout = options.timeout;
  // The Debian build links OpenMP: one thread per rank, as the run plan assumes.
  spec.env.emplace("OMP_NUM_THREADS", "1");
  if (deck.ranks > 1) {
    const auto mpirun = find_executable("mpirun");
    if (mpirun.empty())
      throw EngineError(
          "mpirun not found on PATH: install the Debian package openmpi-bin to run LAMMPS with more than one rank.");
    spec.argv = {mpirun.string(), "--allow-run-as-root", "-np", std::to_string(deck.ranks)};
    if (static_cast<unsigned>(deck.ranks) > std::thread::hardware_concurrency()) spec.argv.push_back("--oversubscribe");
    // Waiting ranks yield their core instead of spinning (several-fold
    // slower runs on a shared machine otherwise); a value already set wins.
    if (std::getenv("OMPI_MCA_mpi_yield_when_idle") == nullptr)
      spec.env.emplace("OMPI_MCA_mpi_yield_when_idle", "1");
  }
  for (const auto& arg : {a.executable.string(), std::string("-in"), std::string(lammps::kDeckFile),
                          std::string("-log"), std::string(lammps::kLogFile), std::string("-screen"),
                          std::string("none"), std::string("-nocite")})
    spec.argv.push_back(arg);
  return spec;
}

std::string failure_tail(const std::filesystem::path& dir) {
  return log_tails({dir / lammps::kLogFile, dir / lammps::kScreenFile});
}

void check_process(const ProcessResult& pr, const RunOptions& options, const std::filesystem::path& dir) {
  const auto log = (dir / lammps::kLogFile).string();
  if (pr.timed_out)
    throw EngineError(fmt::format("LAMMPS ran past its timeout of {} s in {} and was stopped.",
                                  options.timeout.count(), dir.string()),
                      log, failure_tail(dir));
  if (pr.signalled || pr.exit_code != 0)
    throw EngineError(
        pr.signalled ? fmt::format("LAMMPS was killed by signal {} (run folder {}).", pr.signal, dir.string())
                     : fmt::format("LAMMPS exited with status {} (run folder {}).", pr.exit_code, dir.string()),
        log, failure_tail(dir));
}

// A run that exited cleanly can still have failed: LAMMPS's log says so.
void check_log(const lammps::LogSummary& summary, const std::filesystem::path& dir) {
  auto fail = [&](const std::string& why) {
    throw EngineError(fmt::format("The LAMMPS run in {} failed and was not converted: {}", dir.string(), why),
                      (dir / lammps::kLogFile).string(), failure_tail(dir));
  };
  if (!summary.errors.empty()) fail(fmt::format("its log reports '{}'.", summary.errors.front()));
  if (summary.lost_atoms) fail("atoms were lost.");
  if (summary.dangerous_builds > 0)
    fail(fmt::format("{} dangerous neighbour-list builds (particles moved more than half the skin "
                     "between builds, so contacts may have been missed).",
                     summary.dangerous_builds));
  if (summary.runs == 0) fail("its log holds no 'Loop time of' line, so no run completed.");
}

Capabilities lammps_capabilities() {
  Capabilities caps;
  caps.engine = kEngineName;
  caps.max_ranks = 1024;  // MPI through mpirun (openmpi-bin)
  caps.max_threads = 1;
  // Not design §4 exactly: the normal law is (lammps_damping.hpp), the
  // tangential one differs (adapters/lammps/README.md), so it is not compared
  // with reference_dem as the same law.
  caps.contact_laws = {"lammps"};
  caps.case_kinds = {CaseKind::shear, CaseKind::collision};
  caps.gravity_modes = {GravityMode::modified, GravityMode::intruder_weight, GravityMode::full};
  caps.boundaries = {Boundary::constant_pressure, Boundary::constant_volume};
  return caps;
}

// Relays the run's progress from its log: LAMMPS counts steps from 0 in the
// pre-shear and again in the production (its output_offset steps later).
std::function<void()> log_progress_relay(const lammps::Deck& deck, const std::filesystem::path& log,
                                         const RunOptions& o) {
  if (!o.progress) return {};
  const double end = static_cast<double>(deck.max_steps) * deck.dt;
  const char* first = deck.output_offset > 0 ? "pre-shear" : "run";
  o.progress({first, 0.0, end, 0.0});
  struct Seen {
    bool production = false;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  };
  auto seen = std::make_shared<Seen>();
  return [&deck, log, &o, end, first, seen] {
    const auto p = lammps::read_log_progress(log, seen->production);
    if (!p) return;
    seen->production = p->production;
    const long long steps = p->step + (p->production ? deck.output_offset : 0);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - seen->start).count();
    o.progress({p->production ? "production" : first, static_cast<double>(steps) * deck.dt, end,
                elapsed > 0.0 ? static_cast<double>(steps) / elapsed : 0.0});
  };
}

RunResult run_lammps(const Case& c, const State& state, const std::filesystem::path& out, const RunOptions& options) {
  check_supported(lammps_capabilities(), c, options);
  const Availability a = probe_lammps();
  if (!a.found || !a.runnable) throw EngineError(a.reason);
  const lammps::Deck deck = lammps::make_deck(c, state, options);
  const auto dir = make_run_dir(options);
  // Stale outputs from an earlier run in the same folder must never be
  // mistaken for this run's.
  for (const char* f : {lammps::kLogFile, lammps::kParticleDump, lammps::kContactDump, lammps::kWallFile,
                        lammps::kScreenFile}) {
    std::error_code ec;
    std::filesystem::remove(dir / f, ec);
  }
  write_text_file_atomically(dir / lammps::kDataFile, deck.data);
  write_text_file_atomically(dir / lammps::kDeckFile, deck.deck);
  const auto log = dir / lammps::kLogFile;
  const ProcessResult pr = run_process_polling(process_spec(a, deck, dir, options), log_progress_relay(deck, log, options));
  check_process(pr, options, dir);
  const auto summary = lammps::parse_log(log);
  check_log(summary, dir);

  RunResult result;
  result.log = log;
  result.timing.steps = summary.steps;
  result.timing.dt = deck.dt;
  result.timing.loop_seconds = summary.loop_seconds;
  result.timing.startup_seconds = std::max(0.0, pr.wall_seconds - summary.loop_seconds);
  result.timing.threads = 1;
  result.timing.ranks = deck.ranks;
  if (options.write_output) {
    const TrajectoryHeader h = trajectory_header(c, kEngineName, summary.version.empty() ? a.version : summary.version);
    lammps::convert_output(dir, deck, h, state.box, result.timing, summary.steps, out);
    result.trajectory = out;
    // The trajectory holds everything the dumps did; the deck, data file and logs stay.
    for (const char* f : {lammps::kParticleDump, lammps::kContactDump, lammps::kWallFile}) {
      std::error_code ec;
      std::filesystem::remove(dir / f, ec);
    }
  }
  if (options.progress)
    options.progress({"done", static_cast<double>(summary.steps) * deck.dt, static_cast<double>(deck.max_steps) * deck.dt,
                      summary.loop_seconds > 0.0 ? static_cast<double>(summary.steps) / summary.loop_seconds : 0.0});
  return result;
}

class LammpsEngine final : public Engine {
 public:
  [[nodiscard]] std::string name() const override { return kEngineName; }
  [[nodiscard]] Availability probe() const override { return probe_lammps(); }
  [[nodiscard]] Capabilities capabilities() const override { return lammps_capabilities(); }
  RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                const RunOptions& options) override {
    return run_lammps(c, state, out, options);
  }
};

}  // namespace

std::unique_ptr<Engine> make_lammps_engine() { return std::make_unique<LammpsEngine>(); }

}  // namespace dembench
