// LIGGGHTS 3.8 behind the Engine interface: write the run plan as a deck (liggghts_input),
// run /usr/bin/liggghts (under mpirun for ranks > 1) in its own folder, check
// its log, convert its dumps (liggghts_output).
#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "dembench/adapter_support.hpp"
#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"
#include "dembench/external_probe.hpp"
#include "dembench/subprocess.hpp"
#include "liggghts_input.hpp"
#include "liggghts_output.hpp"
#include "liggghts_progress.hpp"

namespace dembench {
namespace {

// The name this engine is registered under (adapters/registry.cpp).
constexpr const char* kEngineName = "liggghts";

Availability probe_liggghts() {
  // `liggghts -h` prints its banner with the version and exits; -log none
  // keeps it from leaving a log.liggghts in the caller's folder.
  auto a = probe_external("liggghts", {"liggghts", "-h", "-log", "none"},
                          R"(LIGGGHTS \(Version LIGGGHTS-PUBLIC ([0-9.]+))", "liggghts");
  a.runnable = a.found;
  return a;
}

std::filesystem::path make_run_dir(const RunOptions& o) {
  if (!o.work_dir.empty()) {
    std::filesystem::create_directories(o.work_dir);
    return std::filesystem::absolute(o.work_dir);  // LIGGGHTS runs inside it
  }
  std::string tmpl = (std::filesystem::temp_directory_path() / "dembench-liggghts-XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr)
    throw EngineError(fmt::format("Could not create a run folder from the template {}.", tmpl));
  return tmpl;
}

// Both logs, so an error shows LIGGGHTS's own message and anything mpirun or
// the C runtime printed on the terminal.
std::string failure_tail(const std::filesystem::path& log, const std::filesystem::path& out) {
  return log_tails({log, out});
}

// The argument vector: LIGGGHTS itself, under mpirun for more than one rank.
ProcessSpec process_spec(const Availability& a, const liggghts::Deck& deck, const std::filesystem::path& dir,
                         const std::filesystem::path& screen, const RunOptions& options) {
  ProcessSpec spec;
  spec.work_dir = dir;
  spec.log = screen;
  spec.timeout = options.timeout;
  if (deck.ranks > 1) {
    const auto mpirun = find_executable("mpirun");
    if (mpirun.empty())
      throw EngineError(
          "mpirun not found on PATH: install the Debian package openmpi-bin to run LIGGGHTS "
          "with more than one rank.");
    spec.argv = {mpirun.string(), "--allow-run-as-root", "-np", std::to_string(deck.ranks)};
    if (static_cast<unsigned>(deck.ranks) > std::thread::hardware_concurrency())
      spec.argv.push_back("--oversubscribe");
    // Waiting ranks yield their core instead of spinning: on a shared
    // machine spinning ranks starve each other (several-fold slower runs).
    // A value already in the environment wins.
    if (std::getenv("OMPI_MCA_mpi_yield_when_idle") == nullptr)
      spec.env.emplace("OMPI_MCA_mpi_yield_when_idle", "1");
  }
  for (const auto& arg : {a.executable.string(), std::string("-in"), std::string(liggghts::kDeckFile),
                          std::string("-log"), std::string(liggghts::kLogFile),
                          std::string("-screen"), std::string("none"), std::string("-nocite")})
    spec.argv.push_back(arg);
  return spec;
}

void check_process(const ProcessResult& pr, const RunOptions& options, const std::filesystem::path& dir,
                   const std::filesystem::path& log, const std::filesystem::path& screen) {
  if (pr.timed_out)
    throw EngineError(fmt::format("LIGGGHTS ran past its timeout of {} s in {} and was stopped.",
                                  options.timeout.count(), dir.string()),
                      log.string(), failure_tail(log, screen));
  if (pr.signalled || pr.exit_code != 0)
    throw EngineError(
        pr.signalled ? fmt::format("LIGGGHTS was killed by signal {} (run folder {}).", pr.signal, dir.string())
                     : fmt::format("LIGGGHTS exited with status {} (run folder {}).", pr.exit_code, dir.string()),
        log.string(), failure_tail(log, screen));
}

// A run that exited cleanly can still have failed: LIGGGHTS's log says so.
void check_log(const liggghts::LogSummary& summary, const std::filesystem::path& dir,
               const std::filesystem::path& log, const std::filesystem::path& screen) {
  auto fail = [&](const std::string& why) {
    throw EngineError(fmt::format("The LIGGGHTS run in {} failed and was not converted: {}", dir.string(), why),
                      log.string(), failure_tail(log, screen));
  };
  if (!summary.errors.empty()) fail(fmt::format("its log reports '{}'.", summary.errors.front()));
  if (summary.lost_atoms) fail("atoms were lost.");
  if (summary.dangerous_builds > 0)
    fail(fmt::format("{} dangerous neighbour-list builds (particles moved more than half the skin "
                     "between builds, so contacts may have been missed).",
                     summary.dangerous_builds));
  if (summary.runs == 0) fail("its log holds no 'Loop time of' line, so no run completed.");
}

Capabilities liggghts_capabilities() {
  Capabilities caps;
  caps.engine = kEngineName;
  caps.max_ranks = 1024;  // MPI through mpirun (openmpi-bin)
  caps.max_threads = 1;
  caps.contact_laws = {"liggghts"};  // design §4 exactly
  caps.case_kinds = {CaseKind::shear, CaseKind::collision};
  caps.gravity_modes = {GravityMode::modified, GravityMode::intruder_weight, GravityMode::full};
  caps.boundaries = {Boundary::constant_pressure, Boundary::constant_volume};
  return caps;
}

// Relays the run's progress from its log: LIGGGHTS counts steps from 0 in
// the pre-shear and again in the production (its output_offset steps later).
std::function<void()> log_progress_relay(const liggghts::Deck& deck, const std::filesystem::path& log,
                                         const RunOptions& o) {
  if (!o.progress) return {};
  const double end = static_cast<double>(deck.max_steps) * deck.dt;
  // Before the production marker: the pre-shear, or a run with no stages (a collision).
  const char* first = deck.output_offset > 0 ? "pre-shear" : "run";
  o.progress({first, 0.0, end, 0.0});
  struct Seen {
    bool production = false;
    long long steps = 0;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  };
  auto seen = std::make_shared<Seen>();
  return [&deck, log, &o, end, first, seen] {
    const auto p = liggghts::read_log_progress(log, seen->production);
    if (!p) return;
    seen->production = p->production;
    seen->steps = p->step + (p->production ? deck.output_offset : 0);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - seen->start).count();
    o.progress({p->production ? "production" : first, static_cast<double>(seen->steps) * deck.dt, end,
                elapsed > 0.0 ? static_cast<double>(seen->steps) / elapsed : 0.0});
  };
}

class LiggghtsEngine final : public Engine {
 public:
  [[nodiscard]] std::string name() const override { return kEngineName; }
  [[nodiscard]] Availability probe() const override { return probe_liggghts(); }
  [[nodiscard]] Capabilities capabilities() const override { return liggghts_capabilities(); }

  RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                const RunOptions& options) override {
    check_supported(capabilities(), c, options);
    const Availability a = probe_liggghts();
    if (!a.found) throw EngineError(a.reason);
    const liggghts::Deck deck = liggghts::make_deck(c, state, options);
    const auto dir = make_run_dir(options);
    const auto log = dir / liggghts::kLogFile;
    const auto screen = dir / "liggghts.out";
    // Stale outputs from an earlier run in the same folder must never be
    // mistaken for this run's.
    for (const char* f : {liggghts::kLogFile, liggghts::kParticleDump, liggghts::kContactDump,
                          liggghts::kWallFile, "liggghts.out"}) {
      std::error_code ec;
      std::filesystem::remove(dir / f, ec);
    }
    write_text_file_atomically(dir / liggghts::kDataFile, deck.data);
    write_text_file_atomically(dir / liggghts::kDeckFile, deck.deck);

    const ProcessSpec spec = process_spec(a, deck, dir, screen, options);

    const ProcessResult pr = run_process_polling(spec, log_progress_relay(deck, log, options));
    check_process(pr, options, dir, log, screen);
    const auto summary = liggghts::parse_log(log);
    check_log(summary, dir, log, screen);

    RunResult result;
    result.log = log;
    result.timing.steps = summary.steps;
    result.timing.dt = deck.dt;
    result.timing.loop_seconds = summary.loop_seconds;
    result.timing.startup_seconds = std::max(0.0, pr.wall_seconds - summary.loop_seconds);
    result.timing.threads = 1;
    result.timing.ranks = deck.ranks;

    if (options.write_output) {
      const TrajectoryHeader h =
          trajectory_header(c, kEngineName, summary.version.empty() ? a.version : summary.version);
      liggghts::convert_output(dir, deck, h, state.box, result.timing, summary.steps, out);
      result.trajectory = out;
      // The trajectory now holds everything the dumps did (they can reach
      // gigabytes on the paper case); the deck, data file and logs stay.
      for (const char* f : {liggghts::kParticleDump, liggghts::kContactDump, liggghts::kWallFile}) {
        std::error_code ec;
        std::filesystem::remove(dir / f, ec);
      }
    }
    if (options.progress)
      options.progress({"done", static_cast<double>(summary.steps) * deck.dt,
                        static_cast<double>(deck.max_steps) * deck.dt,
                        summary.loop_seconds > 0.0 ? static_cast<double>(summary.steps) / summary.loop_seconds : 0.0});
    return result;
  }
};

}  // namespace

std::unique_ptr<Engine> make_liggghts_engine() { return std::make_unique<LiggghtsEngine>(); }

}  // namespace dembench
