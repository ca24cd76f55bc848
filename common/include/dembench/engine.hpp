#pragma once
// The one interface every engine implements (OpenMM-style: reference_dem and
// every external engine behind the same calls, one test suite against each).
// Implementations are registered by name in adapters/registry.cpp.
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"

namespace dembench {

struct Availability {
  bool found = false;
  std::string version;              // read from the engine itself
  std::filesystem::path executable; // empty for in-process engines
  std::string reason;               // why not found / not runnable
  std::string build;                // what of its build bears on its speed, where it says (reference: its force pass's copy)
  std::string debian_package;       // which package provides it
  bool runnable = false;            // adapter implemented in this build
};

// Progress of a running engine, for progress lines and campaign displays.
struct Progress {
  std::string stage;          // "compaction", "pre-shear", "production", ...
  double sim_time = 0.0;      // s
  double sim_time_end = 0.0;  // s, 0 if unknown
  double steps_per_second = 0.0;
};
using ProgressCallback = std::function<void(const Progress&)>;

// The early stop's side of a run (docs/design.md §7), for an engine that
// declares Capabilities::stops_early: the engine shows the check all that it
// writes to the trajectory, as it writes it, and ends the production after
// the first frame at which stop() is true. The check itself (the
// extractor's statistics) is dembench::validation::EarlyStopMonitor.
class StopCheck {
 public:
  virtual ~StopCheck() = default;
  virtual void begin(const TrajectoryHeader& header, const Box& box, const ParticleTable& particles) = 0;
  virtual void frame(const Frame& f, const ContactList* contacts) = 0;
  virtual void walls(const WallSample& w) = 0;
  // Asked after each production frame and the wall sample of its step.
  virtual bool stop() = 0;
  // Why stop() was true, one sentence: the trajectory's Timing::end_reason.
  [[nodiscard]] virtual std::string reason() const = 0;
};

struct RunOptions {
  int threads = 1;
  int ranks = 1;                             // MPI ranks (LIGGGHTS)
  std::chrono::seconds timeout{0};           // 0: none
  std::filesystem::path work_dir;            // engine's own folder (decks, logs, dumps)
  bool write_output = true;                  // false for benchmarks: loop timing only
  long long max_steps = 0;                   // >0: stop after this many steps (benchmarks)
  ProgressCallback progress;                 // may be empty
  // May be null; engines without Capabilities::stops_early ignore it and
  // run to max_strain (the caller says so, see app/cmd_run.cpp).
  std::shared_ptr<StopCheck> stop_check;
};

struct RunResult {
  std::filesystem::path trajectory;  // the written common-format file
  Timing timing;
  std::filesystem::path log;         // engine log, if any
};

// What an engine can do, declared by the engine itself: callers ask this,
// never the engine's name (adapters/registry.cpp lists the engines).
struct Capabilities {
  std::string engine;                    // the registered name, for messages
  int max_ranks = 1;                     // MPI ranks; 1: no MPI
  int max_threads = 1;                   // threads it uses at most; more are not used
  bool reference_baseline = false;       // the suite's own engine, the baseline of *_vs_reference comparisons
  bool stops_early = false;              // honours RunOptions::stop_check (the early stop, design §7)
  // The contact laws it runs exactly, by name (known_contact_laws(),
  // docs/contact_laws.md); the first is its own, run when a case names none.
  std::vector<std::string> contact_laws;
  std::vector<CaseKind> case_kinds;
  std::vector<GravityMode> gravity_modes;
  std::vector<Boundary> boundaries;
  [[nodiscard]] bool supports(CaseKind k) const;
  [[nodiscard]] bool supports(GravityMode m) const;
  [[nodiscard]] bool supports(Boundary b) const;
  // Whether a case's [contact] law (empty: the engine's own) runs here.
  [[nodiscard]] bool runs_law(const std::string& law) const;
  [[nodiscard]] std::string own_law() const;
  // The ranks a run asking for `ranks` gets: at most max_ranks.
  [[nodiscard]] int ranks_for(int ranks) const;
};

// Throws EngineError with a full sentence naming the engine, the case key
// (or run option) and its value when `caps` cannot run
// `c` with `options`; returns quietly otherwise. Threads beyond max_threads
// are not an error: the engine runs with what it can use.
void check_supported(const Capabilities& caps, const Case& c, const RunOptions& options = {});

class Engine {
 public:
  virtual ~Engine() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual Availability probe() const = 0;
  [[nodiscard]] virtual Capabilities capabilities() const = 0;
  // Runs `c` from `state` (the shared initial state for shear cases; the
  // two-body state of make_collision_state() for collision cases) and writes
  // the common trajectory to `out`. Throws EngineError on failure.
  virtual RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                        const RunOptions& options) = 0;
};

using EngineFactory = std::function<std::unique_ptr<Engine>()>;

struct EngineInfo {
  std::string name;
  std::string description;
  EngineFactory factory;
};

// All registered engines, in the order they are listed.
const std::vector<EngineInfo>& engine_registry();
// Adds an engine of the caller's own after the built-in ones, e.g. an outside
// project's to run the conformance suite on it (examples/engine_plugin). Call
// it before anything else uses the registry (the vector above grows); throws
// EngineError for an empty name or factory, or a name already registered.
void register_engine(EngineInfo info);
std::unique_ptr<Engine> make_engine(const std::string& name);  // EngineError if unknown
// The capabilities of a registered engine; EngineError if unknown.
Capabilities engine_capabilities(const std::string& name);
// The registered engine that declares itself the reference baseline; empty if none.
std::string reference_engine_name();

// Two-body state for a collision case (bodies touching at `gap`, along x).
State make_collision_state(const Case& c);

}  // namespace dembench
