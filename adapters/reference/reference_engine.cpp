// reference_dem behind the Engine interface: in process, no subprocess.
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "dembench/adapter_support.hpp"
#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"
#include "dembench/run_plan.hpp"
#include "reference_mapping.hpp"
#include "rdem/shear_cell.hpp"
#include "rdem/simulation.hpp"

namespace dembench {
namespace {

// The name this engine is registered under (adapters/registry.cpp).
constexpr const char* kEngineName = "reference";

using Clock = std::chrono::steady_clock;

// The run's timeout (RunOptions::timeout; 0: none), for every loop of a run.
struct Deadline {
  Clock::time_point start;
  std::chrono::seconds limit;
  void check(const std::string& stage) const {
    if (limit.count() > 0 && Clock::now() - start > limit)
      throw EngineError(fmt::format("reference_dem exceeded the run's timeout of {} s during {}.", limit.count(), stage));
  }
};

// Progress forwarding plus the run's timeout, checked at each progress call.
rdem::Hooks base_hooks(const RunOptions& o, Clock::time_point start) {
  rdem::Hooks h;
  h.progress_interval_s = 1.0;
  h.progress = [progress = o.progress, deadline = Deadline{start, o.timeout}](const rdem::ProgressInfo& p) {
    deadline.check(p.stage);
    if (progress) progress(reference::progress_of(p));
  };
  return h;
}

TrajectoryHeader header_for(const Case& c) {
  // rdem::run_shear_stages's wall hook gives interval means.
  return trajectory_header(c, kEngineName, reference::engine_version(), WallForceSampling::interval_mean);
}

void finish(RunResult& result, TrajectoryWriter* writer, const std::filesystem::path& out, double dt, int threads,
            Clock::time_point start, Clock::time_point setup_done) {
  result.timing.dt = dt;
  result.timing.startup_seconds = std::chrono::duration<double>(setup_done - start).count();
  result.timing.threads = threads;
  result.timing.ranks = 1;
  if (writer) {
    writer->set_timing(result.timing);
    writer->close();
    result.trajectory = out;
  }
}

RunResult run_shear_case(const Case& c, const State& state, const RunPlan& plan, const std::filesystem::path& out,
                         const RunOptions& o) {
  const auto start = Clock::now();
  rdem::Simulation sim(reference::shear_config(plan, state.box, o.threads), reference::particles_from_state(state));
  // The plan's start profile; rdem moves the walls itself.
  for (std::size_t i = 0; i < state.particles.size(); ++i) {
    const auto k = state.particles.kind[i];
    if (k != ParticleKind::bed && k != ParticleKind::intruder) continue;
    const Vec3& v = plan.velocity[i];
    const Vec3& w = plan.angular_velocity[i];
    sim.set_velocity(i, {v.x(), v.y(), v.z()}, {w.x(), w.y(), w.z()});
  }
  // With output asked for but turned off by a step cap, the trajectory holds
  // the header, particles and timing but no frames, as LIGGGHTS's does.
  std::unique_ptr<TrajectoryWriter> writer;
  if (o.write_output) writer = std::make_unique<TrajectoryWriter>(out, header_for(c), state.box, state.particles);
  rdem::Hooks hooks = base_hooks(o, start);
  // The early stop sees what the trajectory gets, as it gets it.
  StopCheck* check = writer ? o.stop_check.get() : nullptr;
  if (check) check->begin(header_for(c), state.box, state.particles);
  if (writer) {
    hooks.frame = [&](const rdem::Simulation& s) {
      const ContactList cl = reference::contacts_of(s);
      const Frame f = reference::frame_of(s);
      writer->append_frame(f, plan.contacts ? &cl : nullptr);
      if (check) check->frame(f, plan.contacts ? &cl : nullptr);
    };
    hooks.wall = [&](const rdem::Simulation& s) {
      const WallSample w = reference::wall_sample_of(s);
      writer->append_walls(w);
      if (check) check->walls(w);
    };
  }
  if (check) hooks.stop = [check](const rdem::Simulation&) { return check->stop(); };
  const auto setup_done = Clock::now();
  const rdem::ShearRunResult r = reference::translating_errors(
      [&] { return rdem::run_shear_stages(sim, reference::shear_stages(plan), hooks); });
  RunResult result;
  result.timing.steps = r.steps;
  result.timing.loop_seconds = r.loop_seconds;
  if (r.end_reason == rdem::ShearEndReason::stop_hook) result.timing.end_reason = check->reason();
  finish(result, writer.get(), out, plan.dt, o.threads, start, setup_done);
  return result;
}

RunResult run_collision_case(const Case& c, const State& state, const RunPlan& plan,
                             const std::filesystem::path& out, const RunOptions& o) {
  const auto start = Clock::now();
  rdem::Simulation sim(reference::collision_config(plan), reference::particles_from_state(state));
  std::unique_ptr<TrajectoryWriter> writer;
  if (o.write_output) writer = std::make_unique<TrajectoryWriter>(out, header_for(c), state.box, state.particles);
  RunResult result;
  const auto setup_done = Clock::now();
  reference::translating_errors([&] {
    sim.setup();
    const bool frames = writer && plan.write_output;
    if (frames && plan.initial_frame) {
      const ContactList cl = reference::contacts_of(sim);
      writer->append_frame(reference::frame_of(sim), &cl);
    }
    const long long n = plan.production_steps;
    const Deadline deadline{start, o.timeout};
    // A clock read costs about what a two-body step does, so not every step.
    constexpr long long kDeadlineEvery = 1024;
    for (long long k = 1; k <= n; ++k) {
      if (k % kDeadlineEvery == 0) deadline.check("the collision");
      const bool out_now = frames && k % plan.frame_every == 0;
      const auto t0 = Clock::now();
      sim.step(out_now);
      result.timing.loop_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      if (out_now) {
        const ContactList cl = reference::contacts_of(sim);
        writer->append_frame(reference::frame_of(sim), &cl);
      }
    }
    result.timing.steps = n;
    return 0;
  });
  finish(result, writer.get(), out, plan.dt, 1, start, setup_done);
  return result;
}

Capabilities reference_capabilities() {
  Capabilities caps;
  caps.engine = kEngineName;
  caps.max_ranks = 1;
  caps.max_threads = 256;  // rdem::Config::threads is clamped to 1..256
  caps.reference_baseline = true;
  caps.stops_early = true;  // in process: RunOptions::stop_check is asked after each frame
  caps.contact_laws = {"liggghts", "yade"};  // its own (design §4) first; docs/contact_laws.md
  caps.case_kinds = {CaseKind::shear, CaseKind::collision};
  caps.gravity_modes = {GravityMode::modified, GravityMode::intruder_weight, GravityMode::full};
  caps.boundaries = {Boundary::constant_pressure, Boundary::constant_volume};
  return caps;
}

class ReferenceEngine final : public Engine {
 public:
  [[nodiscard]] std::string name() const override { return kEngineName; }
  [[nodiscard]] Availability probe() const override {
    Availability a;
    a.found = true;
    a.runnable = true;
    a.version = reference::engine_version();
    a.reason = "built in (reference_dem, in process)";
    // Which copy of the force pass runs belongs with any timing of it
    // (RDEM_MAX_ISA, rdem::Simulation::wide_vectors_available).
    a.build = reference::translating_errors(
        [] { return fmt::format("force pass: {} copy", rdem::Simulation::vector_isa()); });
    return a;
  }
  [[nodiscard]] Capabilities capabilities() const override { return reference_capabilities(); }
  RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                const RunOptions& options) override {
    check_supported(capabilities(), c, options);
    if (c.kind == CaseKind::collision) {
      const State s = state.frames.empty() ? make_collision_state(c) : state;
      return run_collision_case(c, s, make_run_plan(c, s, options), out, options);
    }
    if (state.frames.size() != 1)
      throw EngineError(fmt::format(
          "reference_dem needs the shared initial state (one frame) to run shear case '{}'; got {} "
          "frames. Create it with 'dembench prepare'.",
          c.name, state.frames.size()));
    return run_shear_case(c, state, make_run_plan(c, state, options), out, options);
  }
};

}  // namespace

std::unique_ptr<Engine> make_reference_engine() { return std::make_unique<ReferenceEngine>(); }

}  // namespace dembench
