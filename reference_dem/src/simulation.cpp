#include "rdem/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "rdem/contact_law.hpp"
#include "rdem/contact_law_yade.hpp"
#include "rdem/error.hpp"
#include "simulation_internal.hpp"

namespace rdem {

using detail::kFree;
using detail::kFrozen;
using detail::kTop;

namespace {

void check_config(const Config& cfg, std::size_t particle_count) {
  if (!(cfg.dt > 0.0)) throw Error("rdem: the time step must be positive.");
  if (cfg.skin < 0.0) throw Error("rdem: the neighbour skin must not be negative.");
  if (cfg.materials.empty()) throw Error("rdem: at least one material is required.");
  if (!(cfg.restitution > 0.0 && cfg.restitution <= 1.0))
    throw Error("rdem: the restitution coefficient must lie in (0, 1].");
  if (particle_count > static_cast<std::size_t>(INT32_MAX))
    throw Error("rdem: too many particles for 32-bit indices.");
}

// Row-major nm x nm tables over material pairs (a, b).
void fill_pair_tables(const std::vector<Material>& materials, std::vector<double>& yeff,
                      std::vector<double>& geff, std::vector<double>& mu) {
  const std::size_t nm = materials.size();
  yeff.resize(nm * nm);
  geff.resize(nm * nm);
  mu.resize(nm * nm);
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) {
      const auto& ma = materials[a];
      const auto& mb = materials[b];
      yeff[a * nm + b] = law::effective_youngs(ma.youngs, ma.poisson, mb.youngs, mb.poisson);
      geff[a * nm + b] = law::effective_shear(ma.youngs, ma.poisson, mb.youngs, mb.poisson);
      mu[a * nm + b] = std::min(ma.friction, mb.friction);
    }
}

}  // namespace

Simulation::Simulation(Config config, const std::vector<ParticleInit>& particles)
    : cfg_(std::move(config)) {
  check_config(cfg_, particles.size());
  (void)detail::max_isa_allows_avx512();
  nmat_ = static_cast<int>(cfg_.materials.size());
  if (nmat_ > 255) throw Error("rdem: at most 255 materials are supported.");
  const auto nm = static_cast<std::size_t>(nmat_);
  fill_pair_tables(cfg_.materials, pair_yeff_, pair_geff_, pair_mu_);
  beta_ = law::damping_beta(cfg_.restitution);

  const std::size_t n = particles.size();
  pos_.assign(n, PosRad{});
  mot_.assign(n, Motion{});
  load_.assign(n, Load{});
  inverse_.assign(n, Inverse{});
  mass_.assign(n, 0.0);
  mat_.assign(n, 0);
  group_.assign(n, 0);
  intruder_.assign(n, 0);
  input_of_slot_.resize(n);
  slot_of_input_.resize(n);
  double top_mass_sum = 0.0;
  std::size_t top_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = particles[i];
    if (!(p.radius > 0.0) || !(p.density > 0.0))
      throw Error("rdem: particle " + std::to_string(i) + " needs a positive radius and density.");
    if (p.material < 0 || p.material >= nmat_)
      throw Error("rdem: particle " + std::to_string(i) + " names an unknown material.");
    pos_[i] = PosRad{p.x[0], p.x[1], p.x[2], p.radius};
    mot_[i] = Motion{p.v[0], p.v[1], p.v[2], 0.0, p.w[0], p.w[1], p.w[2], 0.0};
    mass_[i] = (4.0 / 3.0) * law::kPi * p.radius * p.radius * p.radius * p.density;
    mat_[i] = static_cast<std::uint8_t>(p.material);
    group_[i] = static_cast<std::uint8_t>(p.group);
    intruder_[i] = p.intruder ? 1 : 0;
    input_of_slot_[i] = static_cast<std::int32_t>(i);
    slot_of_input_[i] = static_cast<std::int32_t>(i);
    rmax_ = std::max(rmax_, p.radius);
    if (p.group == Group::top_wall) {
      top_mass_sum += mass_[i];
      top_pos_[0] += p.x[0];
      top_pos_[1] += p.x[1];
      top_pos_[2] += p.x[2];
      ++top_count;
    }
    if (p.group == Group::free) ++free_count_;
  }
  if (top_count > 0)
    for (double& c : top_pos_) c /= static_cast<double>(top_count);
  top_mass_ = cfg_.top_mass > 0.0 ? cfg_.top_mass : top_mass_sum;
  // Top wall particles carry the wall's mass in equal shares, as a rigid body
  // in LIGGGHTS does through its per-particle densities.
  if (top_count > 0) {
    for (std::size_t i = 0; i < n; ++i)
      if (group_[i] == kTop) mass_[i] = top_mass_ / static_cast<double>(top_count);
  }
  pair_coef_.resize(nm * nm);
  for (std::size_t k = 0; k < nm * nm; ++k)
    pair_coef_[k] = cfg_.law == ContactLaw::yade
                        ? yade_law::coefficients(pair_yeff_[k], pair_geff_[k], cfg_.restitution)
                        : law::hertz_coefficients(pair_yeff_[k], pair_geff_[k], beta_);
  refresh_derived_arrays();
  set_top_wall(cfg_.top_mode, cfg_.top_vx);
  cfg_.threads = std::clamp(cfg_.threads, 1, 256);
}

void Simulation::set_gravity(const Gravity& gravity) {
  // The last step's pending half kick belongs to the old body forces; the
  // next step's first half kick then feels the new ones (a kick adds the body
  // force to the loads), as after LIGGGHTS's setup of a new run, which
  // recomputes the forces with the new fixes. Otherwise gravity would start
  // half a kick late.
  complete_kick();
  cfg_.gravity = gravity;
  refresh_derived_arrays();
}

void Simulation::refresh_derived_arrays() {
  const auto n = pos_.size();
  top_slots_.clear();
  bottom_slots_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t g = group_[i];
    const bool free = g == kFree;
    const double a = intruder_[i] ? cfg_.gravity.intruder : cfg_.gravity.bed;
    mot_[i].cim = g != kFrozen ? 1.0 / mass_[i] : 0.0;
    // The kick adds this to the contact forces, in the record it streams anyway.
    mot_[i].body_fy = free && a != 0.0 ? -mass_[i] * a : 0.0;
    inverse_[i].mass = free ? 1.0 / mass_[i] : 0.0;
    inverse_[i].inertia = free ? 1.0 / (0.4 * mass_[i] * pos_[i].r * pos_[i].r) : 0.0;
    load_[i].inv_mass = inverse_[i].mass;
    load_[i].inv_inertia = inverse_[i].inertia;
    if (g == kTop) top_slots_.push_back(static_cast<std::int32_t>(i));
    if (g == kFrozen) bottom_slots_.push_back(static_cast<std::int32_t>(i));
  }
}

void Simulation::set_top_wall(TopWallMode mode, double vx) {
  complete_kick();
  cfg_.top_mode = mode;
  cfg_.top_vx = vx;
  if (mode == TopWallMode::fixed_y) top_vy_ = 0.0;
  for (std::size_t i = 0; i < pos_.size(); ++i)
    if (group_[i] == kTop) {
      Motion& m = mot_[i];
      m.vx = vx;
      m.vy = top_vy_;
      m.vz = 0.0;
      m.wx = m.wy = m.wz = 0.0;
    }
}

std::vector<std::array<double, 3>> Simulation::positions() const {
  std::vector<std::array<double, 3>> out(pos_.size());
  for (std::size_t s = 0; s < pos_.size(); ++s)
    out[static_cast<std::size_t>(input_of_slot_[s])] = {pos_[s].x, pos_[s].y, pos_[s].z};
  return out;
}

std::vector<std::array<double, 3>> Simulation::velocities() const {
  std::vector<std::array<double, 3>> out(pos_.size());
  for (std::size_t s = 0; s < pos_.size(); ++s)
  {
    const Motion m = motion(s);
    out[static_cast<std::size_t>(input_of_slot_[s])] = {m.vx, m.vy, m.vz};
  }
  return out;
}

std::vector<std::array<double, 3>> Simulation::angular_velocities() const {
  std::vector<std::array<double, 3>> out(pos_.size());
  for (std::size_t s = 0; s < pos_.size(); ++s)
  {
    const Motion m = motion(s);
    out[static_cast<std::size_t>(input_of_slot_[s])] = {m.wx, m.wy, m.wz};
  }
  return out;
}

void Simulation::set_velocity(std::size_t input_index, const std::array<double, 3>& v,
                              const std::array<double, 3>& w) {
  const auto s = static_cast<std::size_t>(slot_of_input_.at(input_index));
  if (group_[s] != kFree) return;
  complete_kick();
  Motion& m = mot_[s];
  m.vx = v[0];
  m.vy = v[1];
  m.vz = v[2];
  m.wx = w[0];
  m.wy = w[1];
  m.wz = w[2];
}

double Simulation::radius(std::size_t k) const {
  return pos_[static_cast<std::size_t>(slot_of_input_.at(k))].r;
}
double Simulation::mass(std::size_t k) const {
  return mass_[static_cast<std::size_t>(slot_of_input_.at(k))];
}
Group Simulation::group(std::size_t k) const {
  return static_cast<Group>(group_[static_cast<std::size_t>(slot_of_input_.at(k))]);
}
bool Simulation::intruder(std::size_t k) const {
  return intruder_[static_cast<std::size_t>(slot_of_input_.at(k))] != 0;
}

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    if (group_[i] != kFree) continue;
    const Motion m = motion(i);
    const double v2 = m.vx * m.vx + m.vy * m.vy + m.vz * m.vz;
    const double w2 = m.wx * m.wx + m.wy * m.wy + m.wz * m.wz;
    e += 0.5 * mass_[i] * v2 + 0.5 * w2 * 0.4 * mass_[i] * pos_[i].r * pos_[i].r;
  }
  return e;
}

std::array<double, 3> Simulation::momentum() const {
  std::array<double, 3> p{};
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    if (group_[i] != kFree) continue;
    const Motion m = motion(i);
    p[0] += mass_[i] * m.vx;
    p[1] += mass_[i] * m.vy;
    p[2] += mass_[i] * m.vz;
  }
  return p;
}

std::array<double, 3> Simulation::shear_history(std::size_t a, std::size_t b) const {
  if (list_.offset.size() != pos_.size() + 1) return {0.0, 0.0, 0.0};
  double sign = 1.0;
  const std::int64_t k = list_.find(slot_of_input_.at(a), slot_of_input_.at(b), sign);
  if (k < 0) return {0.0, 0.0, 0.0};
  const std::array<double, 3> s = list_.history(static_cast<std::size_t>(k));
  return {sign * s[0], sign * s[1], sign * s[2]};
}

std::size_t Simulation::contact_count() const {
  const detail::Periodic box(cfg_);
  std::size_t count = 0;
  for (const NeighborEntry& e : list_.entries)
    count += detail::separation(pos_[static_cast<std::size_t>(e.i)], pos_[static_cast<std::size_t>(e.j)], box)
                     .touching()
                 ? 1
                 : 0;
  return count;
}

std::vector<std::array<std::int32_t, 2>> Simulation::neighbour_pairs() const {
  std::vector<std::array<std::int32_t, 2>> out;
  out.reserve(list_.entries.size());
  for (const NeighborEntry& e : list_.entries) {
    std::int32_t a = input_of_slot_[static_cast<std::size_t>(e.i)];
    std::int32_t b = input_of_slot_[static_cast<std::size_t>(e.j)];
    if (a > b) std::swap(a, b);
    out.push_back({a, b});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rdem
