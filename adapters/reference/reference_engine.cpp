// reference_dem behind the Engine interface: in process, no subprocess.
#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "dembench/engine_factories.hpp"
#include "dembench/error.hpp"
#include "reference_mapping.hpp"
#include "rdem/shear_cell.hpp"

namespace dembench {
namespace {

using Clock = std::chrono::steady_clock;

// Progress forwarding plus the run's timeout, checked at each progress call.
rdem::Hooks base_hooks(const RunOptions& o, Clock::time_point start) {
  rdem::Hooks h;
  h.progress_interval_s = 1.0;
  h.progress = [progress = o.progress, timeout = o.timeout, start](const rdem::ProgressInfo& p) {
    if (timeout.count() > 0 && Clock::now() - start > timeout)
      throw EngineError(fmt::format("reference_dem exceeded the run's timeout of {} s during {}.",
                                    timeout.count(), p.stage));
    if (progress) progress(reference::progress_of(p));
  };
  return h;
}

TrajectoryHeader header_for(const Case& c) {
  TrajectoryHeader h;
  h.engine = "reference";
  h.engine_version = reference::engine_version();
  h.case_name = c.name;
  h.case_sha256 = c.sha256();
  h.case_text = c.source_text;
  h.wall_force_sampling = WallForceSampling::interval_mean;  // rdem::run_shear's wall hook
  return h;
}

RunResult run_shear_case(const Case& c, const State& state, const std::filesystem::path& out,
                         const RunOptions& o) {
  const auto start = Clock::now();
  const auto& sc = c.shear;
  const DerivedQuantities q = derive(c);
  rdem::Simulation sim(reference::shear_config(c, o.threads), reference::particles_from_state(state));
  rdem::ShearRunSpec spec;
  spec.top_velocity = sc.driving.top_velocity;
  spec.constant_volume = sc.driving.boundary == Boundary::constant_volume;
  // The accelerations come from derive(), as in every engine.
  spec.production_gravity = {q.bed_gravity, q.intruder_gravity};
  spec.preshear_strain = sc.protocol.preshear_strain;
  spec.max_strain = sc.protocol.max_strain;
  spec.stop_intruder_distance = sc.protocol.stop_intruder_distance;
  spec.frame_interval = sc.output.frame_interval;
  spec.wall_interval = sc.output.wall_interval;
  spec.contacts = sc.output.contacts;
  spec.max_steps = o.max_steps;

  std::unique_ptr<TrajectoryWriter> writer;
  if (o.write_output) {
    Box box = state.box;
    writer = std::make_unique<TrajectoryWriter>(out, header_for(c), box, state.particles);
  }
  rdem::Hooks hooks = base_hooks(o, start);
  if (writer) {
    hooks.frame = [&](const rdem::Simulation& s) {
      const ContactList cl = reference::contacts_of(s);
      writer->append_frame(reference::frame_of(s), sc.output.contacts ? &cl : nullptr);
    };
    hooks.wall = [&](const rdem::Simulation& s) { writer->append_walls(reference::wall_sample_of(s)); };
  }
  const auto setup_done = Clock::now();
  const rdem::ShearRunResult r =
      reference::translating_errors([&] { return rdem::run_shear(sim, spec, hooks); });
  RunResult result;
  result.timing.steps = r.steps;
  result.timing.dt = q.dt;
  result.timing.loop_seconds = r.loop_seconds;
  result.timing.startup_seconds = std::chrono::duration<double>(setup_done - start).count();
  result.timing.threads = o.threads;
  result.timing.ranks = 1;
  if (writer) {
    writer->set_timing(result.timing);
    writer->close();
    result.trajectory = out;
  }
  return result;
}

RunResult run_collision_case(const Case& c, const State& given, const std::filesystem::path& out,
                             const RunOptions& o) {
  const auto start = Clock::now();
  const State state = given.frames.empty() ? make_collision_state(c) : given;
  const DerivedQuantities q = derive(c);
  rdem::Config cfg;
  cfg.periodic_x = false;
  cfg.periodic_z = false;
  cfg.dt = q.dt;
  double rmin = state.particles.radius[0];
  for (double r : state.particles.radius) rmin = std::min(rmin, r);
  cfg.skin = 0.1 * rmin;
  cfg.restitution = c.contact.restitution;
  cfg.materials = reference::materials(c);
  cfg.threads = 1;
  rdem::Simulation sim(cfg, reference::particles_from_state(state));
  const auto steps = static_cast<long long>(std::ceil(q.collision_duration / q.dt));
  const long long every =
      c.collision.output_interval > 0.0
          ? std::max<long long>(1, std::llround(c.collision.output_interval / q.dt))
          : 1;
  std::unique_ptr<TrajectoryWriter> writer;
  if (o.write_output) writer = std::make_unique<TrajectoryWriter>(out, header_for(c), state.box, state.particles);
  RunResult result;
  const auto setup_done = Clock::now();
  reference::translating_errors([&] {
    sim.setup();
    if (writer) {
      const ContactList cl = reference::contacts_of(sim);
      writer->append_frame(reference::frame_of(sim), &cl);
    }
    const long long n = o.max_steps > 0 ? std::min(steps, o.max_steps) : steps;
    for (long long k = 1; k <= n; ++k) {
      const bool out_now = writer && k % every == 0;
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
  result.timing.dt = q.dt;
  result.timing.startup_seconds = std::chrono::duration<double>(setup_done - start).count();
  result.timing.threads = 1;
  result.timing.ranks = 1;
  if (writer) {
    writer->set_timing(result.timing);
    writer->close();
    result.trajectory = out;
  }
  return result;
}

class ReferenceEngine final : public Engine {
 public:
  [[nodiscard]] std::string name() const override { return "reference"; }
  [[nodiscard]] Availability probe() const override {
    Availability a;
    a.found = true;
    a.runnable = true;
    a.version = reference::engine_version();
    a.reason = "built in (reference_dem, in process)";
    return a;
  }
  RunResult run(const Case& c, const State& state, const std::filesystem::path& out,
                const RunOptions& options) override {
    if (c.kind == CaseKind::collision) return run_collision_case(c, state, out, options);
    if (state.frames.size() != 1)
      throw EngineError(fmt::format(
          "reference_dem needs the shared initial state (one frame) to run shear case '{}'; got {} "
          "frames. Create it with 'dembench prepare'.",
          c.name, state.frames.size()));
    return run_shear_case(c, state, out, options);
  }
};

}  // namespace

std::unique_ptr<Engine> make_reference_engine() { return std::make_unique<ReferenceEngine>(); }

}  // namespace dembench
