// Piston compaction and the shear protocol of design §3.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "rdem/contact_law.hpp"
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
  sim.run(n, record_last);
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

namespace {

// Kinetic energy of everything that moves: free particles and the top wall.
double moving_energy(const Simulation& sim) {
  const double vw = sim.top_wall_velocity_y();
  return sim.kinetic_energy() + 0.5 * sim.top_wall_mass() * vw * vw;
}

// The undamped protocol: ring down on the contacts' damping alone.
void ring_down(Simulation& sim, const CompactionSpec& spec, long long chunk, ProgressTicker& ticker,
               CompactionResult& res) {
  const auto max_steps = static_cast<long long>(std::ceil(spec.max_time / sim.config().dt));
  const double t0 = sim.time();
  while (res.steps < max_steps) {
    const long long n = std::min(chunk, max_steps - res.steps);
    timed_steps(sim, n, false, res.loop_seconds);
    res.steps += n;
    res.kinetic_energy = moving_energy(sim);
    ticker.tick(sim.time() - t0, res.steps);
    // The loose packing starts at rest too: only count after min_time.
    if (res.kinetic_energy < spec.ke_threshold && sim.time() - t0 >= spec.min_time) {
      res.converged = true;
      break;
    }
  }
}

// The damped protocol's stages over one clock and one time limit.
class DampedCompaction {
 public:
  DampedCompaction(Simulation& sim, const CompactionSpec& spec, long long chunk, ProgressTicker& ticker,
                   CompactionResult& res)
      : sim_(sim), spec_(spec), chunk_(chunk), ticker_(ticker), res_(res), t0_(sim.time()),
        dt_(sim.config().dt), gamma_(2.0 * spec.slow_mode_frequency) {}

  void run() {
    sim_.set_time_step(dt_ * std::max(1.0, spec_.fast_dt_factor));
    const bool fell = fall();
    res_.piston_steps = res_.steps;
    // A first rebound can come off a bed not yet jammed everywhere, and
    // damping would then leave it to crawl denser for seconds.
    if (fell) settle(true);
    sim_.set_time_step(dt_);
    // A quarter period of the slow mode: long enough for a bed out of
    // balance to turn its stored energy into motion that the check sees.
    const auto verify = std::max(chunk_, static_cast<long long>(std::ceil(
                                             0.5 * law::kPi / spec_.slow_mode_frequency / dt_)));
    while (fell && steps_left() > 0) {
      advance(std::min(verify, steps_left()), 0.0);
      res_.kinetic_energy = moving_energy(sim_);
      if (res_.kinetic_energy < spec_.ke_threshold) {
        res_.converged = true;
        break;
      }
      settle(false);
    }
    res_.kinetic_energy = moving_energy(sim_);
  }

 private:
  long long steps_left() const {
    const double left = t0_ + spec_.max_time - sim_.time();
    return left > 0.0 ? static_cast<long long>(std::ceil(left / sim_.config().dt)) : 0;
  }

  // n steps, with the velocities decaying at rate gamma (0: none) in
  // exact exponential steps every few steps, cheap beside the force pass.
  void advance(long long n, double gamma) {
    constexpr long long every = 4;
    const double factor = std::exp(-gamma * static_cast<double>(every) * sim_.config().dt);
    const auto t_start = Clock::now();
    if (gamma > 0.0) {
      for (long long k = 0; k < n; k += every) {
        sim_.run(std::min(every, n - k));
        if (k + every <= n) sim_.damp_motion(factor);
      }
    } else {
      sim_.run(n);
    }
    res_.loop_seconds += seconds_since(t_start);
    res_.steps += n;
    if (gamma > 0.0) res_.damped_steps += n;
    ticker_.tick(sim_.time() - t0_, res_.steps);
  }

  // Undamped until the piston first moves up again, not before min_time:
  // damping earlier would brake the piston and change how the bed packs.
  bool fall() {
    const long long n = std::max(1LL, chunk_ / 20);
    bool moved_down = false;
    while (steps_left() > 0) {
      advance(std::min(n, steps_left()), 0.0);
      const double vy = sim_.top_wall_velocity_y();
      if (vy < 0.0) moved_down = true;
      else if (moved_down && sim_.time() - t0_ >= spec_.min_time) return true;
    }
    return false;
  }

  // Steps in `periods` periods of the slow mode at the current time step.
  long long slow_periods(double periods) const {
    const double t = periods * 2.0 * law::kPi / spec_.slow_mode_frequency;
    return std::min(steps_left(), static_cast<long long>(std::ceil(t / sim_.config().dt)));
  }

  // Rings undamped for ring_periods (if asked), then relaxes. A relaxation
  // that cannot bring the energy down within its budget has part of the bed
  // still creeping under the damping: it rings again, and undamped that
  // part collapses in a few bounces instead of crawling.
  void settle(bool ring_first) {
    bool ring = ring_first;
    while (steps_left() > 0) {
      if (ring) advance(slow_periods(spec_.ring_periods), 0.0);
      if (relax()) return;
      ring = true;
    }
  }

  // Damped, for at most 10 slow periods, until the kinetic energy is a
  // tenth of the threshold: a margin, or the undamped check that follows
  // finds the residual imbalance's motion just above it, again and again.
  bool relax() {
    const long long budget = slow_periods(10.0);
    for (long long done = 0; done < budget && steps_left() > 0;) {
      const long long n = std::min({chunk_, steps_left(), budget - done});
      advance(n, gamma_);
      done += n;
      if (moving_energy(sim_) < 0.1 * spec_.ke_threshold) return true;
    }
    return false;
  }

  Simulation& sim_;
  const CompactionSpec& spec_;
  long long chunk_;
  ProgressTicker& ticker_;
  CompactionResult& res_;
  double t0_, dt_, gamma_;
};

}  // namespace

CompactionResult compact(Simulation& sim, const CompactionSpec& spec, const Hooks& hooks) {
  sim.set_gravity(Gravity{});
  sim.set_top_wall(TopWallMode::free_y, 0.0);
  sim.set_top_load(spec.load);
  sim.setup();
  const double dt = sim.config().dt;
  const auto chunk = static_cast<long long>(
      std::max(1.0, spec.check_interval > 0.0 ? std::round(spec.check_interval / dt) : 200.0));
  CompactionResult res;
  ProgressTicker ticker(hooks, "compaction", spec.max_time);
  const double t0 = sim.time();
  if (spec.slow_mode_frequency > 0.0) DampedCompaction(sim, spec, chunk, ticker, res).run();
  else ring_down(sim, spec, chunk, ticker, res);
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
  // Linear profile start: from rest the shear would stay localised for seconds.
  const auto pos = sim.positions();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    if (sim.group(i) != Group::free) continue;
    const double vx = rate * (pos[i][1] - gap.y_bottom);
    sim.set_velocity(i, {vx, 0.0, 0.0}, {0.0, 0.0, -0.5 * rate});
  }
  const double dt = sim.config().dt;
  const auto steps = [dt](double t) { return t > 0.0 ? std::max<long long>(1, std::llround(t / dt)) : 0LL; };
  ShearStages st;
  st.top_velocity = u;
  st.constant_volume = spec.constant_volume;
  st.production_gravity = spec.production_gravity;
  st.preshear_steps = u != 0.0 ? steps(spec.preshear_strain / rate) : 0;
  st.production_steps = u != 0.0 ? steps(std::max(0.0, spec.max_strain - spec.preshear_strain) / rate) : 0;
  st.frame_every = steps(spec.frame_interval);
  st.wall_every = steps(spec.wall_interval);
  st.contacts = spec.contacts;
  st.stop_enabled = spec.stop_intruder_distance > 0.0;
  st.stop_height = gap.y_bottom + spec.stop_intruder_distance;
  if (spec.max_steps > 0) {
    // A step cap means a benchmark: loop timing only.
    st.preshear_steps = std::min(st.preshear_steps, spec.max_steps);
    st.production_steps = std::min(st.production_steps, spec.max_steps - st.preshear_steps);
    st.write = false;
  }
  ShearRunResult res = run_shear_stages(sim, st, hooks);
  res.gap = h;
  return res;
}

namespace {

// Pre-shear, no gravity, no output.
void run_preshear(Simulation& sim, const ShearStages& st, const Hooks& hooks, ShearRunResult& res) {
  ProgressTicker ticker(hooks, "pre-shear", static_cast<double>(st.preshear_steps) * sim.config().dt);
  long long done = 0;
  const long long chunk = 500;
  while (done < st.preshear_steps) {
    const long long n = std::min(chunk, st.preshear_steps - done);
    timed_steps(sim, n, false, res.loop_seconds);
    done += n;
    res.steps += n;
    ticker.tick(sim.time(), done);
  }
}

bool intruder_below(const Simulation& sim, const std::vector<std::size_t>& intruders, double y) {
  const auto p = sim.positions();
  for (const std::size_t i : intruders)
    if (p[i][1] < y) return true;
  return false;
}

}  // namespace

ShearRunResult run_shear_stages(Simulation& sim, const ShearStages& st, const Hooks& hooks) {
  ShearRunResult res;
  const TopWallMode pressure_mode = sim.config().top_mode;
  sim.set_top_wall(pressure_mode, st.top_velocity);
  sim.set_gravity(Gravity{});
  sim.setup();
  run_preshear(sim, st, hooks, res);
  if (st.constant_volume) sim.set_top_wall(TopWallMode::fixed_y, st.top_velocity);
  sim.set_gravity(st.production_gravity);

  // Production: output at the plan's intervals, counted from its start.
  res.production_start = sim.time();
  const long long frame_every = st.write ? st.frame_every : 0;
  const long long wall_every = st.write ? st.wall_every : 0;
  std::vector<std::size_t> intruders;
  for (std::size_t i = 0; i < sim.size(); ++i)
    if (sim.intruder(i)) intruders.push_back(i);
  // Each wall sample is the mean force over the steps since the last one.
  sim.set_wall_averaging(wall_every > 0);
  ProgressTicker ticker(hooks, "production", static_cast<double>(st.production_steps) * sim.config().dt);
  long long done = 0;
  res.end_reason = st.write ? ShearEndReason::max_strain : ShearEndReason::max_steps;
  while (done < st.production_steps) {
    // Next event: a frame, a wall sample, an intruder check or the end.
    long long next = std::min(st.production_steps, done + 500);
    if (frame_every > 0) next = std::min(next, (done / frame_every + 1) * frame_every);
    if (wall_every > 0) next = std::min(next, (done / wall_every + 1) * wall_every);
    const long long n = next - done;
    const bool frame_due = frame_every > 0 && next % frame_every == 0;
    timed_steps(sim, n, frame_due && st.contacts, res.loop_seconds);
    done = next;
    res.steps += n;
    if (frame_due && hooks.frame) hooks.frame(sim);
    if (wall_every > 0 && done % wall_every == 0) {
      if (hooks.wall) hooks.wall(sim);
      sim.restart_wall_mean();
    }
    ticker.tick(sim.time() - res.production_start, done);
    if (st.stop_enabled && !intruders.empty() && intruder_below(sim, intruders, st.stop_height)) {
      res.end_reason = ShearEndReason::intruder_reached_bottom;
      break;
    }
    if (frame_due && hooks.stop && hooks.stop(sim)) {
      res.end_reason = ShearEndReason::stop_hook;
      break;
    }
  }
  sim.set_wall_averaging(false);
  res.end_time = sim.time();
  ticker.tick(sim.time() - res.production_start, done, true);
  return res;
}

}  // namespace rdem
