// LIGGGHTS 3.8 behind the Engine interface: plan the deck (liggghts_input),
// run /usr/bin/liggghts (under mpirun for ranks > 1) in its own folder, check
// its log, convert its dumps (liggghts_output).
#include <cstdlib>
#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"
#include "dembench/external_probe.hpp"
#include "dembench/subprocess.hpp"
#include "liggghts_input.hpp"
#include "liggghts_output.hpp"

namespace dembench {
namespace {

constexpr int kLogTailLines = 25;

Availability probe_liggghts() {
  // `liggghts -h` prints its banner with the version and exits; -log none
  // keeps it from leaving a log.liggghts in the caller's folder.
  auto a = probe_external("liggghts", {"liggghts", "-h", "-log", "none"},
                          R"(LIGGGHTS \(Version LIGGGHTS-PUBLIC ([0-9.]+))", "liggghts");
  a.runnable = a.found;
  return a;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = std::filesystem::path(path.string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out)
      throw EngineError(fmt::format("Could not write the LIGGGHTS input file {}.", tmp.string()));
  }
  std::filesystem::rename(tmp, path);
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
  std::string tail = std::filesystem::exists(log) ? tail_lines(log, kLogTailLines) : std::string();
  if (std::filesystem::exists(out) && std::filesystem::file_size(out) > 0)
    tail += fmt::format("\n--- {} ---\n{}", out.filename().string(), tail_lines(out, kLogTailLines));
  return tail;
}

class LiggghtsEngine final : public Engine {
 public:
  [[nodiscard]] std::string name() const override { return "liggghts"; }
  [[nodiscard]] Availability probe() const override { return probe_liggghts(); }

  RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                const RunOptions& options) override {
    const Availability a = probe_liggghts();
    if (!a.found) throw EngineError(a.reason);
    const liggghts::RunPlan plan = liggghts::plan_run(c, state, options);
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
    write_file(dir / liggghts::kDataFile, plan.data);
    write_file(dir / liggghts::kDeckFile, plan.deck);

    ProcessSpec spec;
    spec.work_dir = dir;
    spec.log = screen;
    spec.timeout = options.timeout;
    if (plan.ranks > 1) {
      const auto mpirun = find_executable("mpirun");
      if (mpirun.empty())
        throw EngineError(
            "mpirun not found on PATH: install the Debian package openmpi-bin to run LIGGGHTS "
            "with more than one rank.");
      spec.argv = {mpirun.string(), "--allow-run-as-root", "-np", std::to_string(plan.ranks)};
      if (static_cast<unsigned>(plan.ranks) > std::thread::hardware_concurrency())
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

    if (options.progress) options.progress({"liggghts", 0.0, static_cast<double>(plan.max_steps) * plan.dt, 0.0});
    const ProcessResult pr = run_process(spec);
    if (pr.timed_out)
      throw EngineError(fmt::format("LIGGGHTS ran past its timeout of {} s in {} and was stopped.",
                                    options.timeout.count(), dir.string()),
                        log.string(), failure_tail(log, screen));
    if (pr.signalled || pr.exit_code != 0)
      throw EngineError(
          pr.signalled ? fmt::format("LIGGGHTS was killed by signal {} (run folder {}).", pr.signal, dir.string())
                       : fmt::format("LIGGGHTS exited with status {} (run folder {}).", pr.exit_code, dir.string()),
          log.string(), failure_tail(log, screen));

    const auto summary = liggghts::parse_log(log);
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

    RunResult result;
    result.log = log;
    result.timing.steps = summary.steps;
    result.timing.dt = plan.dt;
    result.timing.loop_seconds = summary.loop_seconds;
    result.timing.startup_seconds = std::max(0.0, pr.wall_seconds - summary.loop_seconds);
    result.timing.threads = 1;
    result.timing.ranks = plan.ranks;

    if (options.write_output) {
      TrajectoryHeader h;
      h.engine = "liggghts";
      h.engine_version = summary.version.empty() ? a.version : summary.version;
      h.case_name = c.name;
      h.case_sha256 = c.sha256();
      h.case_text = c.source_text;
      liggghts::convert_output(dir, plan, h, state.box, result.timing, summary.steps, out);
      result.trajectory = out;
      // The trajectory now holds everything the dumps did (they can reach
      // gigabytes on the paper case); the deck, data file and logs stay.
      for (const char* f : {liggghts::kParticleDump, liggghts::kContactDump, liggghts::kWallFile}) {
        std::error_code ec;
        std::filesystem::remove(dir / f, ec);
      }
    }
    if (options.progress)
      options.progress({"done", static_cast<double>(summary.steps) * plan.dt,
                        static_cast<double>(plan.max_steps) * plan.dt,
                        summary.loop_seconds > 0.0 ? static_cast<double>(summary.steps) / summary.loop_seconds : 0.0});
    return result;
  }
};

}  // namespace

std::unique_ptr<Engine> make_liggghts_engine() { return std::make_unique<LiggghtsEngine>(); }

}  // namespace dembench
