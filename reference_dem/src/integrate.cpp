// Velocity-Verlet as LIGGGHTS fix nve/sphere, one fused pass per half step:
// the three records are streamed once for kick, drift and the speed that
// bounds the displacement. The loads hold the contact forces alone (the
// kick adds the body force). A force pass that sums them in a window writes
// them whole, and they are only read here; one that adds in place finds
// them cleared by this same loop (docs/design.md §10).
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "rdem/error.hpp"
#include "rdem/simulation.hpp"
#include "record_simd.hpp"
#include "simulation_internal.hpp"

namespace rdem {
namespace {

// Half kick under the contact forces and the body force; walls have zero
// inverses and keep their prescribed velocity.
inline void kick(Motion& m, const Load& l, double dtf) {
  const double dtfm = dtf * l.inv_mass, dti = dtf * l.inv_inertia;
  m.vx += dtfm * l.fx;
  m.vy += dtfm * (l.fy + m.body_fy);
  m.vz += dtfm * l.fz;
  m.wx += dti * l.tx;
  m.wy += dti * l.ty;
  m.wz += dti * l.tz;
}

}  // namespace

void Simulation::setup() {
  rebuild();
  compute_forces(false, false);
  // The next rebuild carries these contacts. Where their buffer is short it
  // is grown and touched here, so that its pages fault in the setup and not
  // in the middle of a run (docs/design.md §10).
  std::vector<CarriedContact>& carried = scratch_.carried;
  const std::size_t contacts = list_.rank(list_.entries.size());
  if (carried.capacity() < contacts) {
    detail::make_room(carried, contacts);
    carried.clear();
  }
}

void Simulation::step(bool record_contacts) { advance(record_contacts, false); }

void Simulation::run(long long n, bool record_last) {
  for (long long k = 0; k < n; ++k) advance(record_last && k + 1 == n, k + 1 < n);
}

void Simulation::advance(bool record_contacts, bool next_follows) {
  if (list_.offset.size() != pos_.size() + 1) setup();
  const double top_speed2 = kick_top_wall();
  if (integrated_ahead_) {
    finish_step_ahead(top_speed2, record_contacts);
  } else {
    set_top_wall_velocities();
    double sum = 0.0;  // the particles' loop moves the top wall with the rest
    drift_bound_ += cfg_.dt * std::sqrt(integrate_particles(sum));
    check_finite(sum);
  }
  // Each particle has moved at most drift_bound_ since the last rebuild,
  // as LIGGGHTS's skin/2 test requires, without keeping the old positions.
  // A rebuild permutes the loads with everything else.
  if (drift_bound_ > 0.5 * cfg_.skin) rebuild();
  compute_forces(true, record_contacts, true, next_follows);
  top_wall_waits_ = false;
  final_integrate();
  if (wall_averaging_) accumulate_wall_forces();
  time_ += cfg_.dt;
  ++step_;
}

// The last pass took this step's kick and drift for every slot but the top
// wall's, whose velocity needed the whole wall's load, and measured their
// speeds: the rest of integrate_particles, with the same arithmetic. The top
// wall's slots all move at the wall's velocity, of squared speed
// `top_speed2`. Where this step's pass sums its loads in a window and no
// rebuild comes first, they move as each enters the window
// (force::WindowCursor): walked here, scattered through the slot order,
// they had cost 3 % of a step at 8.5e5 particles.
void Simulation::finish_step_ahead(double top_speed2, bool record) {
  integrated_ahead_ = false;
  ++steps_ahead_;
  drift_bound_ += cfg_.dt * std::sqrt(std::max(top_speed2, ahead_.worst));
  const double sum = ahead_.sum + top_speed2 * static_cast<double>(top_slots_.size());
  top_wall_waits_ = !top_slots_.empty() && std::isfinite(sum) && !(drift_bound_ > 0.5 * cfg_.skin) &&
                    windowed_pass(true, record);
#if RDEM_RECORD_SIMD
  if (!top_wall_waits_)
    for (const std::int32_t i : top_slots_) {
      const auto s = static_cast<std::size_t>(i);
      simd::move_with_top_wall(pos_[s], mot_[s], load_[s], cfg_.top_vx, top_vy_, cfg_.dt);
    }
#endif
  check_finite(sum);
  finish_drift();
  loads_cleared_ = false;  // the pass wrote only the walls'
}

// The top wall's half kick. Returns the squared speed its particles move
// at (0 without any), as the particles' loop would find it.
double Simulation::kick_top_wall() {
  const double dtf = 0.5 * cfg_.dt;
  if (cfg_.top_mode == TopWallMode::free_y) top_vy_ += dtf * (top_fy_ - cfg_.top_load) / top_mass_;
  return top_slots_.empty() ? 0.0 : detail::squared_speed(cfg_.top_vx, top_vy_, 0.0);
}

// The top wall's particles take the body's velocity; with zero integration
// inverses, the particles' loop then moves them and leaves the frozen ones
// at rest.
void Simulation::set_top_wall_velocities() {
  for (const std::int32_t i : top_slots_) {
    Motion& m = mot_[static_cast<std::size_t>(i)];
    m.vx = cfg_.top_vx;
    m.vy = top_vy_;
    m.vz = 0.0;
  }
}

void Simulation::finish_drift() {
  kick_pending_ = false;
  loads_cleared_ = adds_loads_in_place();
  top_pos_[0] += cfg_.dt * cfg_.top_vx;
  top_pos_[1] += cfg_.dt * top_vy_;
}

double Simulation::integrate_particles(double& sum_out) {
  const double dt = cfg_.dt;
  const double dtf = 0.5 * dt;
  PosRad* __restrict pos = pos_.data();
  Motion* __restrict mot = mot_.data();
  Load* __restrict load = load_.data();
  const auto n = static_cast<std::int64_t>(pos_.size());
  const bool clear = adds_loads_in_place();
  const bool pending = kick_pending_;
  kick_pending_ = false;
  std::array<double, 256> worsts{}, sums{};
  detail::over_slots(cfg_.threads, n, [&](std::int64_t lo, std::int64_t hi) {
    double worst = 0.0, sum = 0.0;
    std::int64_t i = lo;
#if RDEM_RECORD_SIMD
    simd::integrate_fours(pos, mot, load, i, hi, dt, pending, clear, worst, sum);
#endif
    for (; i < hi; ++i) {
      Motion& m = mot[i];
      Load& l = load[i];
      PosRad& p = pos[i];
      if (pending) kick(m, l, dtf);  // the last step's second half
      kick(m, l, dtf);
      p.x += dt * m.vx;
      p.y += dt * m.vy;
      p.z += dt * m.vz;
      if (clear) clear_contacts(l);
      const double v2 = detail::squared_speed(m.vx, m.vy, m.vz);
      sum += v2;  // NaN-sticky, unlike max
      worst = worst > v2 ? worst : v2;
    }
    const auto t = static_cast<std::size_t>(omp_get_thread_num() % 256);
    worsts[t] = worst;
    sums[t] = sum;
  });
  double worst = 0.0, sum = 0.0;
  for (std::size_t t = 0; t < 256; ++t) {
    worst = std::max(worst, worsts[t]);
    sum += sums[t];
  }
  finish_drift();
  sum_out = sum;
  return worst;
}

void Simulation::check_finite(double sum) {
  if (std::isfinite(sum)) return;
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    const PosRad& p = pos_[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
    std::ostringstream msg;
    msg << "rdem: the simulation blew up at step " << step_ + 1 << ": particle "
        << input_of_slot_[i] << " has a non-finite position (" << p.x << ", " << p.y << ", "
        << p.z << ").";
    throw BlowUpError(msg.str(), step_ + 1, input_of_slot_[i], -1, std::nan(""));
  }
}

Motion Simulation::motion(std::size_t i) const {
  Motion m = mot_[i];
  if (kick_pending_) {
    const double dtf = 0.5 * cfg_.dt;
    kick(m, load_[i], dtf);
  }
  return m;
}

void Simulation::complete_kick() {
  if (!kick_pending_) return;
  kick_pending_ = false;
  const double dtf = 0.5 * cfg_.dt;
  Motion* __restrict mot = mot_.data();
  const Load* __restrict load = load_.data();
  detail::over_slots(cfg_.threads, static_cast<std::int64_t>(pos_.size()),
                     [&](std::int64_t lo, std::int64_t hi) {
                       for (std::int64_t i = lo; i < hi; ++i) kick(mot[i], load[i], dtf);
                     });
}

void Simulation::final_integrate() {
  const double dtf = 0.5 * cfg_.dt;
  kick_pending_ = true;  // the particles' half kick; see complete_kick()
  double fy_top = 0.0;
  for (const std::int32_t i : top_slots_) fy_top += load_[static_cast<std::size_t>(i)].fy;
  top_fy_ = fy_top;
  if (cfg_.top_mode == TopWallMode::free_y) {
    top_vy_ += dtf * (top_fy_ - cfg_.top_load) / top_mass_;
    for (const std::int32_t i : top_slots_) mot_[static_cast<std::size_t>(i)].vy = top_vy_;
  }
}

}  // namespace rdem
