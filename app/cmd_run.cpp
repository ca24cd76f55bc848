// dembench run CASE --engine NAME [--state STATE.h5] -o TRAJ.h5: one run on
// one engine, written in the common trajectory format.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/state_match.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/validation/early_stop.hpp"
#include "engine_log.hpp"
#include "progress_line.hpp"

namespace dembench::cli {

namespace {
struct RunArgs {
  std::string case_file;
  std::string engine;
  std::string state;
  std::string output;
  std::string work_dir;
  int threads = 1;
  int ranks = 1;
  int timeout = 0;
  bool verbose = false;
};

// The early stop of a case with protocol.target_uncertainty, when the
// engine declares it can stop early; otherwise the run goes to max_strain
// and says why (the engine is asked, never named).
std::shared_ptr<validation::EarlyStopMonitor> early_stop_for(const Case& c, const Engine& engine) {
  if (c.kind != CaseKind::shear || c.shear.protocol.target_uncertainty.empty()) return nullptr;
  if (!engine.capabilities().stops_early) {
    fmt::print("protocol.target_uncertainty is not applied: engine '{}' cannot stop a run early, so it runs "
               "to max_strain ({}).\n", engine.name(), c.shear.protocol.max_strain);
    return nullptr;
  }
  return std::make_shared<validation::EarlyStopMonitor>(c);
}

void run_command(const RunArgs& a) {
  check_output_path(a.output, {a.case_file, a.state}, "run -o");
  const Case c = load_case(a.case_file);
  auto engine = make_engine(a.engine);
  const Availability av = engine->probe();
  if (!av.found) throw EngineError(fmt::format("Engine '{}' is not available: {}", a.engine, av.reason));
  ProgressLine line;
  State state;
  if (c.kind == CaseKind::collision) {
    state = make_collision_state(c);
  } else if (!a.state.empty()) {
    state = read_state(a.state);
    check_state_matches_case(state, a.state, c);
  } else {
    fmt::print(stderr, "No --state given: preparing the shared initial state with reference_dem.\n");
    state = prepare_shear_state(c, [&line](const Progress& p) { line(p); }, a.threads);
    line.finish();
  }
  RunOptions o;
  o.threads = a.threads;
  o.ranks = a.ranks;
  o.timeout = std::chrono::seconds(a.timeout);
  o.work_dir = a.work_dir.empty() ? std::filesystem::path(a.output).replace_extension(".work")
                                  : std::filesystem::path(a.work_dir);
  o.progress = [&line](const Progress& p) { line(p); };
  const auto monitor = early_stop_for(c, *engine);
  o.stop_check = monitor;
  RunResult r;
  try {
    r = engine->run(c, state, a.output, o);
  } catch (const EngineError& e) {
    line.finish();
    if (a.verbose) print_engine_log(e.log_path());
    throw;
  }
  line.finish();
  if (a.verbose) print_engine_log(r.log);
  const double rate = r.timing.loop_seconds > 0
                          ? static_cast<double>(r.timing.steps) *
                                static_cast<double>(state.particles.size()) / r.timing.loop_seconds
                          : 0.0;
  fmt::print("{}: {} steps of {:.4g} s on {} ({} thread(s), {} rank(s)); loop {:.2f} s, "
             "{:.3g} particle-steps/s\n",
             a.output, r.timing.steps, r.timing.dt, engine->name(), r.timing.threads,
             r.timing.ranks, r.timing.loop_seconds, rate);
  if (!r.timing.end_reason.empty())
    fmt::print("{}: production ended early: {}.\n", a.output, r.timing.end_reason);
  else if (monitor)
    fmt::print("{}: protocol.target_uncertainty was not met before max_strain; last check: {}\n", a.output,
               monitor->reason());
}
}  // namespace

void register_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run one case on one engine and write the common trajectory.");
  cmd->add_option("case", args->case_file, "Case file (TOML)")->required()->check(existing_file());
  cmd->add_option("--engine", args->engine, "Engine name (see 'dembench engines')")->required();
  cmd->add_option("--state", args->state, "Shared initial state (from 'dembench prepare')")
      ->check(existing_file());
  cmd->add_option("-o,--output", args->output, "Trajectory file to write (HDF5)")->required();
  cmd->add_option("--threads", args->threads, "Threads")->check(positive());
  cmd->add_option("--ranks", args->ranks, "MPI ranks (engines that use MPI)")->check(positive());
  cmd->add_option("--timeout", args->timeout, "Give up after this many seconds (0: never)")
      ->check(non_negative());
  cmd->add_option("--work-dir", args->work_dir, "Engine work folder (decks, logs); default OUTPUT.work");
  cmd->add_flag("-v,--verbose", args->verbose, "Also print the engine's own output (kept in its log otherwise)");
  cmd->callback([args] { run_command(*args); });
}

}  // namespace dembench::cli
