// Piston compaction and the shear protocol of design §3.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "rdem/error.hpp"
#include "rdem/shear_cell.hpp"

namespace rdem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Runs `n` steps, adding the stepping's wall clock to `loop_seconds`.
void timed_steps(Simulation& sim, long long n, bool record_last, double& loop_seconds) {
  const auto t0 = Clock::now();
  for (long long k = 0; k < n; ++k) sim.step(record_last && k + 1 == n);
  loop_seconds += seconds_since(t0);
}

// Progress reporting at most every hooks.progress_interval_s of wall clock.
class ProgressTicker {
 public:
  ProgressTicker(const Hooks& hooks, std::string stage, double t_end)
      : hooks_(hooks), stage_(std::move(stage)), t_end_(t_end), last_(Clock::now()) {}
  void tick(double t, long long steps, bool force = false) {
    if (!hooks_.progress) return;
    const double dt = seconds_since(last_);
    if (!force && dt < hooks_.progress_interval_s) return;
    ProgressInfo p;
    p.stage = stage_;
    p.sim_time = t;
    p.sim_time_end = t_end_;
    p.steps_per_second = dt > 0.0 ? static_cast<double>(steps - last_steps_) / dt : 0.0;
    hooks_.progress(p);
    last_ = Clock::now();
    last_steps_ = steps;
  }

 private:
  const Hooks& hooks_;
  std::string stage_;
  double t_end_;
  Clock::time_point last_;
  long long last_steps_ = 0;
};

}  // namespace

Gap measure_gap(const Simulation& sim) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  double r_lo = 0.0, r_hi = 0.0;
  const auto pos = sim.positions();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const Group g = sim.group(i);
    if (g == Group::frozen && pos[i][1] < lo) {
      lo = pos[i][1];
      r_lo = sim.radius(i);
    } else if (g == Group::top_wall && pos[i][1] > hi) {
      hi = pos[i][1];
      r_hi = sim.radius(i);
    }
  }
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw Error("rdem: the shear cell needs both a frozen bottom wall and a top wall.");
  return Gap{lo + r_lo, hi - r_hi};
}

CompactionResult compact(Simulation& sim, const CompactionSpec& spec, const Hooks& hooks) {
  sim.set_gravity(Gravity{});
  sim.set_top_wall(TopWallMode::free_y, 0.0);
  sim.set_top_load(spec.load);
  sim.setup();
  const double dt = sim.config().dt;
  const auto chunk = static_cast<long long>(
      std::max(1.0, spec.check_interval > 0.0 ? std::round(spec.check_interval / dt) : 200.0));
  const auto max_steps = static_cast<long long>(std::ceil(spec.max_time / dt));
  CompactionResult res;
  ProgressTicker ticker(hooks, "compaction", spec.max_time);
  const double t0 = sim.time();
  while (res.steps < max_steps) {
    const long long n = std::min(chunk, max_steps - res.steps);
    timed_steps(sim, n, false, res.loop_seconds);
    res.steps += n;
    const double vw = sim.top_wall_velocity_y();
    const double ke = sim.kinetic_energy() + 0.5 * sim.top_wall_mass() * vw * vw;
    res.kinetic_energy = ke;
    ticker.tick(sim.time() - t0, res.steps);
    // The loose packing starts at rest too: only count after min_time.
    if (ke < spec.ke_threshold && sim.time() - t0 >= spec.min_time) {
      res.converged = true;
      break;
    }
  }
  res.time = sim.time() - t0;
  ticker.tick(res.time, res.steps, true);
  return res;
}

ShearRunResult run_shear(Simulation& sim, const ShearRunSpec& spec, const Hooks& hooks) {
  const Gap gap = measure_gap(sim);
  const double h = gap.h();
  if (!(h > 0.0)) throw Error("rdem: the top wall lies below the bottom wall.");
  const double u = spec.top_velocity;
  const double rate = u / h;
  ShearRunResult res;
  res.gap = h;
  // Linear profile start: from rest the shear would stay localised for seconds.
  const auto pos = sim.positions();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    if (sim.group(i) != Group::free) continue;
    const double vx = rate * (pos[i][1] - gap.y_bottom);
    sim.set_velocity(i, {vx, 0.0, 0.0}, {0.0, 0.0, -0.5 * rate});
  }
  const TopWallMode pressure_mode = sim.config().top_mode;
  sim.set_top_wall(pressure_mode, u);
  sim.set_gravity(Gravity{});
  sim.setup();
  const double dt = sim.config().dt;
  const bool capped = spec.max_steps > 0;
  auto steps_left = [&] { return capped ? spec.max_steps - res.steps : std::numeric_limits<long long>::max(); };

  // Pre-shear, no gravity, no output.
  const double t_pre = u != 0.0 ? spec.preshear_strain / rate : 0.0;
  const auto pre_steps = static_cast<long long>(std::llround(t_pre / dt));
  {
    ProgressTicker ticker(hooks, "pre-shear", t_pre);
    long long done = 0;
    const long long chunk = 500;
    while (done < pre_steps && steps_left() > 0) {
      const long long n = std::min({chunk, pre_steps - done, steps_left()});
      timed_steps(sim, n, false, res.loop_seconds);
      done += n;
      res.steps += n;
      ticker.tick(sim.time(), done);
    }
  }
  if (capped && steps_left() <= 0) {
    res.end_reason = "max_steps";
    res.end_time = sim.time();
    return res;
  }
  if (spec.constant_volume) sim.set_top_wall(TopWallMode::fixed_y, u);
  sim.set_gravity(spec.production_gravity);

  // Production: output at the case's intervals, measured from its start.
  res.production_start = sim.time();
  const double t_prod = u != 0.0 ? std::max(0.0, spec.max_strain - spec.preshear_strain) / rate : 0.0;
  const auto prod_steps = static_cast<long long>(std::llround(t_prod / dt));
  const auto every = [dt](double interval) {
    return interval > 0.0 ? std::max<long long>(1, std::llround(interval / dt)) : 0LL;
  };
  const long long frame_every = every(spec.frame_interval);
  const long long wall_every = every(spec.wall_interval);
  std::vector<std::size_t> intruders;
  for (std::size_t i = 0; i < sim.size(); ++i)
    if (sim.intruder(i)) intruders.push_back(i);
  const bool write = !capped;
  // Each wall sample is the mean force over the steps since the last one.
  sim.set_wall_averaging(write && wall_every > 0);
  ProgressTicker ticker(hooks, "production", t_prod);
  long long done = 0;
  res.end_reason = "max_strain";
  while (done < prod_steps) {
    if (capped && steps_left() <= 0) {
      res.end_reason = "max_steps";
      break;
    }
    // Next event: a frame, a wall sample, an intruder check or the end.
    long long next = prod_steps;
    if (frame_every > 0) next = std::min(next, (done / frame_every + 1) * frame_every);
    if (wall_every > 0) next = std::min(next, (done / wall_every + 1) * wall_every);
    next = std::min(next, done + 500);
    long long n = next - done;
    if (capped) n = std::min(n, steps_left());
    const bool frame_due = write && frame_every > 0 && (done + n) % frame_every == 0;
    timed_steps(sim, n, frame_due && spec.contacts, res.loop_seconds);
    done += n;
    res.steps += n;
    if (write && frame_due && hooks.frame) hooks.frame(sim);
    if (write && wall_every > 0 && done % wall_every == 0) {
      if (hooks.wall) hooks.wall(sim);
      sim.restart_wall_mean();
    }
    ticker.tick(sim.time() - res.production_start, done);
    if (spec.stop_intruder_distance > 0.0 && !intruders.empty()) {
      const auto p = sim.positions();
      bool reached = false;
      for (const std::size_t i : intruders)
        reached = reached || p[i][1] - gap.y_bottom < spec.stop_intruder_distance;
      if (reached) {
        res.end_reason = "intruder_reached_bottom";
        break;
      }
    }
  }
  sim.set_wall_averaging(false);
  res.end_time = sim.time();
  ticker.tick(sim.time() - res.production_start, done, true);
  return res;
}

}  // namespace rdem
