#include "rdem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rdem/contact_law.hpp"
#include "rdem/error.hpp"

namespace rdem {
namespace {

constexpr std::uint8_t kFree = static_cast<std::uint8_t>(Group::free);
constexpr std::uint8_t kFrozen = static_cast<std::uint8_t>(Group::frozen);
constexpr std::uint8_t kTop = static_cast<std::uint8_t>(Group::top_wall);

template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::int32_t>& order, std::vector<T>& tmp) {
  if (tmp.size() != v.size()) tmp.assign(v.size(), T{});
  T* dst = tmp.data();
  const T* src = v.data();
  for (std::size_t k = 0; k < order.size(); ++k) dst[k] = src[static_cast<std::size_t>(order[k])];
  v.swap(tmp);
}

double wrap(double v, double l) {
  v -= l * std::floor(v / l);
  return v >= l ? v - l : v;
}

}  // namespace

Simulation::Simulation(Config config, const std::vector<ParticleInit>& particles)
    : cfg_(std::move(config)) {
  if (!(cfg_.dt > 0.0)) throw Error("rdem: the time step must be positive.");
  if (cfg_.skin < 0.0) throw Error("rdem: the neighbour skin must not be negative.");
  if (cfg_.materials.empty()) throw Error("rdem: at least one material is required.");
  if (!(cfg_.restitution > 0.0 && cfg_.restitution <= 1.0))
    throw Error("rdem: the restitution coefficient must lie in (0, 1].");
  if (particles.size() > static_cast<std::size_t>(INT32_MAX))
    throw Error("rdem: too many particles for 32-bit indices.");
  nmat_ = static_cast<int>(cfg_.materials.size());
  if (nmat_ > 255) throw Error("rdem: at most 255 materials are supported.");
  const auto nm = static_cast<std::size_t>(nmat_);
  pair_yeff_.resize(nm * nm);
  pair_geff_.resize(nm * nm);
  pair_mu_.resize(nm * nm);
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) {
      const auto& ma = cfg_.materials[a];
      const auto& mb = cfg_.materials[b];
      pair_yeff_[a * nm + b] = law::effective_youngs(ma.youngs, ma.poisson, mb.youngs, mb.poisson);
      pair_geff_[a * nm + b] = law::effective_shear(ma.youngs, ma.poisson, mb.youngs, mb.poisson);
      pair_mu_[a * nm + b] = std::min(ma.friction, mb.friction);
    }
  beta_ = law::damping_beta(cfg_.restitution);

  const std::size_t n = particles.size();
  for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &wx_, &wy_, &wz_, &fx_, &fy_, &fz_, &tx_, &ty_,
                  &tz_, &rad_, &mass_, &x0_, &y0_, &z0_})
    v->assign(n, 0.0);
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
    x_[i] = p.x[0];
    y_[i] = p.x[1];
    z_[i] = p.x[2];
    vx_[i] = p.v[0];
    vy_[i] = p.v[1];
    vz_[i] = p.v[2];
    wx_[i] = p.w[0];
    wy_[i] = p.w[1];
    wz_[i] = p.w[2];
    rad_[i] = p.radius;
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
    pair_coef_[k] = law::hertz_coefficients(pair_yeff_[k], pair_geff_[k], beta_);
  refresh_derived_arrays();
  set_top_wall(cfg_.top_mode, cfg_.top_vx);
  cfg_.threads = std::clamp(cfg_.threads, 1, 256);
}

void Simulation::set_gravity(GravityMode mode) {
  cfg_.gravity = mode;
  refresh_derived_arrays();
}

void Simulation::refresh_derived_arrays() {
  const auto n = x_.size();
  move_inv_mass_.assign(n, 0.0);
  move_inv_inertia_.assign(n, 0.0);
  contact_inv_mass_.assign(n, 0.0);
  gravity_fy_.assign(n, 0.0);
  top_slots_.clear();
  const bool all = cfg_.gravity == GravityMode::all;
  const bool any = cfg_.gravity != GravityMode::none;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t g = group_[i];
    if (g != kFrozen) contact_inv_mass_[i] = 1.0 / mass_[i];
    if (g == kTop) top_slots_.push_back(static_cast<std::int32_t>(i));
    if (g != kFree) continue;
    move_inv_mass_[i] = 1.0 / mass_[i];
    move_inv_inertia_[i] = 1.0 / (0.4 * mass_[i] * rad_[i] * rad_[i]);
    if (any && (all || intruder_[i])) gravity_fy_[i] = -mass_[i] * cfg_.g;
  }
}

void Simulation::set_top_wall(TopWallMode mode, double vx) {
  cfg_.top_mode = mode;
  cfg_.top_vx = vx;
  if (mode == TopWallMode::fixed_y) top_vy_ = 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (group_[i] == kTop) {
      vx_[i] = vx;
      vy_[i] = top_vy_;
      vz_[i] = 0.0;
      wx_[i] = wy_[i] = wz_[i] = 0.0;
    }
}

void Simulation::setup() {
  rebuild();
  compute_forces(false, false);
}

void Simulation::step(bool record_contacts) {
  if (list_.offset.size() != x_.size() + 1) setup();
  initial_integrate();
  if (needs_rebuild()) rebuild();
  compute_forces(true, record_contacts);
  final_integrate();
  time_ += cfg_.dt;
  ++step_;
}

namespace {

// Half kick and drift of every particle; walls have zero inverses. Written
// with restrict pointers over a slot range so it vectorises and threads.
struct KickArrays {
  double* __restrict x;
  double* __restrict y;
  double* __restrict z;
  double* __restrict vx;
  double* __restrict vy;
  double* __restrict vz;
  double* __restrict wx;
  double* __restrict wy;
  double* __restrict wz;
  const double* __restrict fx;
  const double* __restrict fy;
  const double* __restrict fz;
  const double* __restrict tx;
  const double* __restrict ty;
  const double* __restrict tz;
  const double* __restrict im;
  const double* __restrict ii;
};

void kick(const KickArrays& a, std::int64_t lo, std::int64_t hi, double dtf) {
  double* __restrict vx = a.vx;
  double* __restrict vy = a.vy;
  double* __restrict vz = a.vz;
  double* __restrict wx = a.wx;
  double* __restrict wy = a.wy;
  double* __restrict wz = a.wz;
  for (std::int64_t i = lo; i < hi; ++i) {
    const double dtfm = dtf * a.im[i];
    vx[i] += dtfm * a.fx[i];
    vy[i] += dtfm * a.fy[i];
    vz[i] += dtfm * a.fz[i];
    const double dti = dtf * a.ii[i];
    wx[i] += dti * a.tx[i];
    wy[i] += dti * a.ty[i];
    wz[i] += dti * a.tz[i];
  }
}

void drift(const KickArrays& a, std::int64_t lo, std::int64_t hi, double dt) {
  double* __restrict x = a.x;
  double* __restrict y = a.y;
  double* __restrict z = a.z;
  for (std::int64_t i = lo; i < hi; ++i) {
    x[i] += dt * a.vx[i];
    y[i] += dt * a.vy[i];
    z[i] += dt * a.vz[i];
  }
}

template <class F>
void over_slots(int threads, std::int64_t n, F&& f) {
  if (threads <= 1) {
    f(0, n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const std::int64_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    f(n * t / nt, n * (t + 1) / nt);
  }
}

}  // namespace

void Simulation::initial_integrate() {
  const double dt = cfg_.dt;
  const double dtf = 0.5 * dt;
  if (cfg_.top_mode == TopWallMode::free_y) top_vy_ += dtf * (top_fy_ - cfg_.top_load) / top_mass_;
  // The top wall's particles move with the body's velocity; with zero
  // integration inverses, the one loop moves them and leaves the frozen
  // ones at rest.
  for (const std::int32_t i : top_slots_) {
    vx_[static_cast<std::size_t>(i)] = cfg_.top_vx;
    vy_[static_cast<std::size_t>(i)] = top_vy_;
    vz_[static_cast<std::size_t>(i)] = 0.0;
  }
  const KickArrays a{x_.data(),  y_.data(),  z_.data(),  vx_.data(), vy_.data(), vz_.data(),
                     wx_.data(), wy_.data(), wz_.data(), fx_.data(), fy_.data(), fz_.data(),
                     tx_.data(), ty_.data(), tz_.data(), move_inv_mass_.data(),
                     move_inv_inertia_.data()};
  over_slots(cfg_.threads, static_cast<std::int64_t>(x_.size()), [&](std::int64_t lo, std::int64_t hi) {
    kick(a, lo, hi, dtf);
    drift(a, lo, hi, dt);
  });
  top_pos_[0] += dt * cfg_.top_vx;
  top_pos_[1] += dt * top_vy_;
}

void Simulation::final_integrate() {
  const double dtf = 0.5 * cfg_.dt;
  const KickArrays a{x_.data(),  y_.data(),  z_.data(),  vx_.data(), vy_.data(), vz_.data(),
                     wx_.data(), wy_.data(), wz_.data(), fx_.data(), fy_.data(), fz_.data(),
                     tx_.data(), ty_.data(), tz_.data(), move_inv_mass_.data(),
                     move_inv_inertia_.data()};
  over_slots(cfg_.threads, static_cast<std::int64_t>(x_.size()),
             [&](std::int64_t lo, std::int64_t hi) { kick(a, lo, hi, dtf); });
  double fy_top = 0.0;
  for (const std::int32_t i : top_slots_) fy_top += fy_[static_cast<std::size_t>(i)];
  top_fy_ = fy_top;
  if (cfg_.top_mode == TopWallMode::free_y) {
    top_vy_ += dtf * (top_fy_ - cfg_.top_load) / top_mass_;
    for (const std::int32_t i : top_slots_) vy_[static_cast<std::size_t>(i)] = top_vy_;
  }
}

bool Simulation::needs_rebuild() {
  const double lim = 0.25 * cfg_.skin * cfg_.skin;
  const auto n = x_.size();
  double worst = 0.0;
  double sum = 0.0;  // NaN-sticky, unlike max
  const double* x = x_.data();
  const double* y = y_.data();
  const double* z = z_.data();
  const double* x0 = x0_.data();
  const double* y0 = y0_.data();
  const double* z0 = z0_.data();
#pragma omp simd reduction(max : worst) reduction(+ : sum)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x0[i];
    const double dy = y[i] - y0[i];
    const double dz = z[i] - z0[i];
    const double d2 = dx * dx + dy * dy + dz * dz;
    sum += d2;
    worst = worst > d2 ? worst : d2;
  }
  if (!std::isfinite(sum)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(x_[i]) && std::isfinite(y_[i]) && std::isfinite(z_[i])) continue;
      std::ostringstream msg;
      msg << "rdem: the simulation blew up at step " << step_ + 1 << ": particle "
          << input_of_slot_[i] << " has a non-finite position (" << x_[i] << ", " << y_[i] << ", "
          << z_[i] << ").";
      throw BlowUpError(msg.str(), step_ + 1, input_of_slot_[i], -1, std::nan(""));
    }
  }
  return worst > lim;
}

void Simulation::permute(const std::vector<std::int32_t>& order) {
  std::vector<double> tmp;
  for (auto* v : {&x_, &y_, &z_, &vx_, &vy_, &vz_, &wx_, &wy_, &wz_, &fx_, &fy_, &fz_, &tx_, &ty_,
                  &tz_, &rad_, &mass_})
    apply_order(*v, order, tmp);
  std::vector<std::uint8_t> tmp8;
  apply_order(mat_, order, tmp8);
  apply_order(group_, order, tmp8);
  apply_order(intruder_, order, tmp8);
  std::vector<std::int32_t> tmp32;
  apply_order(input_of_slot_, order, tmp32);
  for (std::size_t k = 0; k < order.size(); ++k)
    slot_of_input_[static_cast<std::size_t>(input_of_slot_[k])] = static_cast<std::int32_t>(k);
  refresh_derived_arrays();
}

void Simulation::rebuild() {
  const auto n = static_cast<std::int32_t>(x_.size());
  const Domain dom{cfg_.lx, cfg_.lz, cfg_.periodic_x, cfg_.periodic_z};
  // Wrap into the primary cell (forces use the minimum image, so this moves
  // nothing physically) so the periodic grid covers every particle.
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (cfg_.periodic_x) x_[i] = wrap(x_[i], cfg_.lx);
    if (cfg_.periodic_z) z_[i] = wrap(z_[i], cfg_.lz);
  }
  // Old contacts with history, keyed by input index, so they survive both
  // the new pair order and the new slot order.
  struct Carried {
    std::int32_t a, b;
    double s[3];
  };
  std::vector<Carried> carried;
  if (list_.offset.size() == x_.size() + 1) {
    for (std::int32_t i = 0; i < n; ++i)
      for (std::int32_t k = list_.offset[static_cast<std::size_t>(i)];
           k < list_.offset[static_cast<std::size_t>(i) + 1]; ++k) {
        const auto& e = list_.entries[static_cast<std::size_t>(k)];
        if (e.shear[0] != 0.0 || e.shear[1] != 0.0 || e.shear[2] != 0.0)
          carried.push_back({input_of_slot_[static_cast<std::size_t>(i)],
                             input_of_slot_[static_cast<std::size_t>(e.j)],
                             {e.shear[0], e.shear[1], e.shear[2]}});
      }
  }
  const double cell = 2.0 * rmax_ + cfg_.skin;
  CellGrid& grid = grid_;
  ParticleView view{x_.data(), y_.data(), z_.data(), rad_.data(), group_.data(), n};
  grid.assign(view, dom, cell);
  if (cfg_.reorder) {
    permute(grid.sorted());
    view = ParticleView{x_.data(), y_.data(), z_.data(), rad_.data(), group_.data(), n};
    grid.assign(view, dom, cell);
  }
  build_neighbor_list(view, dom, grid, cfg_.skin, list_);
  for (const auto& c : carried) {
    double sign = 1.0;
    const std::int64_t k = list_.find(slot_of_input_[static_cast<std::size_t>(c.a)],
                                      slot_of_input_[static_cast<std::size_t>(c.b)], sign);
    // History is the row particle's displacement relative to the other.
    if (k >= 0)
      for (int q = 0; q < 3; ++q) list_.entries[static_cast<std::size_t>(k)].shear[q] = sign * c.s[q];
  }
  x0_ = x_;
  y0_ = y_;
  z0_ = z_;
  ++rebuilds_;
}

template <bool Record, bool UpdateHistory>
void Simulation::force_rows(std::int32_t begin, std::int32_t end, double* fx, double* fy,
                            double* fz, double* tx, double* ty, double* tz,
                            std::vector<ContactRecord>* records, int* bad) {
  const double dt = cfg_.dt;
  // A non-periodic axis gets inverse length 0: the minimum image is then a
  // no-op, and the loop has no branch on periodicity.
  const double lx = cfg_.lx, inv_lx = cfg_.periodic_x ? 1.0 / cfg_.lx : 0.0;
  const double lz = cfg_.lz, inv_lz = cfg_.periodic_z ? 1.0 / cfg_.lz : 0.0;
  const double blow = cfg_.blowup_overlap_fraction;
  const auto nm = static_cast<std::size_t>(nmat_);
  const double* x = x_.data();
  const double* y = y_.data();
  const double* z = z_.data();
  const double* vx = vx_.data();
  const double* vy = vy_.data();
  const double* vz = vz_.data();
  const double* wx = wx_.data();
  const double* wy = wy_.data();
  const double* wz = wz_.data();
  const double* rad = rad_.data();
  const double* cim = contact_inv_mass_.data();
  const std::uint8_t* mat = mat_.data();
  const law::HertzCoefficients* coef = pair_coef_.data();
  const std::int32_t* off = list_.offset.data();
  NeighborEntry* ent = list_.entries.data();
  int local_bad = 0;
  for (std::int32_t i = begin; i < end; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    const double ri = rad[i], cimi = cim[i];
    const std::size_t mrow = mat[i] * nm;
    const double wi[3] = {wx[i], wy[i], wz[i]};
    double fxi = 0, fyi = 0, fzi = 0, txi = 0, tyi = 0, tzi = 0;
    for (std::int32_t k = off[i]; k < off[i + 1]; ++k) {
      NeighborEntry& e = ent[k];
      const std::int32_t j = e.j;
      double dx = xi - x[j];
      const double dy = yi - y[j];
      double dz = zi - z[j];
      dx = minimum_image(dx, lx, inv_lx);
      dz = minimum_image(dz, lz, inv_lz);
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double rj = rad[j];
      const double radsum = ri + rj;
      if (rsq >= radsum * radsum) {
        e.shear[0] = e.shear[1] = e.shear[2] = 0.0;
        continue;
      }
      const double r = std::sqrt(rsq);
      // 1/r, R* = r_i r_j/(r_i + r_j) and m* = 1/(1/m_i + 1/m_j) from one division
      const double cimsum = cimi + cim[j];
      const double inv = 1.0 / (radsum * cimsum * r);
      const double rinv = radsum * cimsum * inv;
      const double reff = ri * rj * cimsum * r * inv;
      const double meff = radsum * r * inv;
      const double n[3] = {dx * rinv, dy * rinv, dz * rinv};
      const double overlap = radsum - r;
      local_bad |= overlap > blow * reff ? 1 : 0;
      const std::size_t pm = mrow + mat[j];
      const double vr[3] = {vx[i] - vx[j], vy[i] - vy[j], vz[i] - vz[j]};
      const double wj[3] = {wx[j], wy[j], wz[j]};
      const double ci = law::contact_radius(ri, overlap);
      const double cj = law::contact_radius(rj, overlap);
      double vt[3];
      double vn;
      law::contact_tangential_velocity(vr, n, wi, wj, ci, cj, vt, &vn);
      const law::NormalForce nf = law::hertz_normal(coef[pm], reff, meff, overlap, vn);
      double ft[3];
      law::tangential_history(e.shear, n, vt, dt, nf.kt, nf.gamma_t, pair_mu_[pm], nf.fn,
                              UpdateHistory, ft);
      const double f0 = nf.fn * n[0] + ft[0];
      const double f1 = nf.fn * n[1] + ft[1];
      const double f2 = nf.fn * n[2] + ft[2];
      // n x F_t, shared by both torques
      const double c0 = n[1] * ft[2] - n[2] * ft[1];
      const double c1 = n[2] * ft[0] - n[0] * ft[2];
      const double c2 = n[0] * ft[1] - n[1] * ft[0];
      fxi += f0;
      fyi += f1;
      fzi += f2;
      txi -= ci * c0;
      tyi -= ci * c1;
      tzi -= ci * c2;
      fx[j] -= f0;
      fy[j] -= f1;
      fz[j] -= f2;
      tx[j] -= cj * c0;
      ty[j] -= cj * c1;
      tz[j] -= cj * c2;
      if constexpr (Record) {
        ContactRecord rec;
        rec.i = input_of_slot_[static_cast<std::size_t>(i)];
        rec.j = input_of_slot_[static_cast<std::size_t>(j)];
        rec.overlap = overlap;
        rec.fn = {nf.fn * n[0], nf.fn * n[1], nf.fn * n[2]};
        rec.ft = {ft[0], ft[1], ft[2]};
        records->push_back(rec);
      }
    }
    fx[i] += fxi;
    fy[i] += fyi;
    fz[i] += fzi;
    tx[i] += txi;
    ty[i] += tyi;
    tz[i] += tzi;
  }
  *bad |= local_bad;
}

void Simulation::rows(std::int32_t lo, std::int32_t hi, double* fx, double* fy, double* fz,
                      double* tx, double* ty, double* tz, bool update_history,
                      std::vector<ContactRecord>* records, int* bad) {
  if (records) {
    if (update_history)
      force_rows<true, true>(lo, hi, fx, fy, fz, tx, ty, tz, records, bad);
    else
      force_rows<true, false>(lo, hi, fx, fy, fz, tx, ty, tz, records, bad);
  } else if (update_history) {
    force_rows<false, true>(lo, hi, fx, fy, fz, tx, ty, tz, nullptr, bad);
  } else {
    force_rows<false, false>(lo, hi, fx, fy, fz, tx, ty, tz, nullptr, bad);
  }
}

void Simulation::compute_forces(bool update_history, bool record) {
  const auto n = x_.size();
  const int nt = cfg_.threads;
  // Body forces first (gravity in y), then the contacts add to them.
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::copy(gravity_fy_.begin(), gravity_fy_.end(), fy_.begin());
  std::fill(fz_.begin(), fz_.end(), 0.0);
  std::fill(tx_.begin(), tx_.end(), 0.0);
  std::fill(ty_.begin(), ty_.end(), 0.0);
  std::fill(tz_.begin(), tz_.end(), 0.0);
  if (record) contacts_.clear();
  int bad = 0;
  const auto ni = static_cast<std::int32_t>(n);
  if (nt == 1) {
    rows(0, ni, fx_.data(), fy_.data(), fz_.data(), tx_.data(), ty_.data(), tz_.data(), update_history,
         record ? &contacts_ : nullptr, &bad);
  } else {
    // Each thread owns a contiguous block of rows (balanced by pair count)
    // and its own force buffer; the buffers are summed in thread order, so a
    // run is reproducible for a given thread count.
    thread_buffers_.resize(static_cast<std::size_t>(nt));
    thread_records_.resize(static_cast<std::size_t>(nt));
    std::array<std::int32_t, 257> bounds{};
    bounds.fill(ni);
    bounds[0] = 0;
    const auto total = static_cast<double>(list_.entries.size());
    std::int32_t row = 0;
    for (int t = 1; t < nt; ++t) {
      const auto target = static_cast<std::int32_t>(total * t / nt);
      while (row < ni && list_.offset[static_cast<std::size_t>(row)] < target) ++row;
      bounds[static_cast<std::size_t>(t)] = row;
    }
    int bads[256] = {0};
#pragma omp parallel num_threads(nt)
    {
      const int t = omp_get_thread_num();
      auto& buf = thread_buffers_[static_cast<std::size_t>(t)];
      buf.assign(6 * n, 0.0);
      double* b = buf.data();
      auto& recs = thread_records_[static_cast<std::size_t>(t)];
      recs.clear();
      const std::int32_t lo = bounds[static_cast<std::size_t>(t)];
      const std::int32_t hi = bounds[static_cast<std::size_t>(t) + 1];
      rows(lo, hi, b, b + n, b + 2 * n, b + 3 * n, b + 4 * n, b + 5 * n, update_history,
           record ? &recs : nullptr, &bads[t % 256]);
#pragma omp barrier
      double* out[6] = {fx_.data(), fy_.data(), fz_.data(), tx_.data(), ty_.data(), tz_.data()};
#pragma omp for schedule(static)
      for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
        for (int c = 0; c < 6; ++c) {
          double s = 0.0;
          for (int q = 0; q < nt; ++q)
            s += thread_buffers_[static_cast<std::size_t>(q)][static_cast<std::size_t>(c) * n +
                                                              static_cast<std::size_t>(k)];
          out[c][k] += s;  // onto the body forces already there
        }
      }
    }
    for (int t = 0; t < nt; ++t) bad |= bads[t % 256];
    if (record)
      for (const auto& r : thread_records_) contacts_.insert(contacts_.end(), r.begin(), r.end());
  }
  if (bad) check_blow_up();
}

void Simulation::check_blow_up() {
  const Domain dom{cfg_.lx, cfg_.lz, cfg_.periodic_x, cfg_.periodic_z};
  double worst = -1.0;
  std::int32_t wa = -1, wb = -1;
  double wov = 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i)
    for (std::int32_t k = list_.offset[i]; k < list_.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(list_.entries[static_cast<std::size_t>(k)].j);
      double dx = x_[i] - x_[j];
      const double dy = y_[i] - y_[j];
      double dz = z_[i] - z_[j];
      if (dom.periodic_x) dx = minimum_image(dx, dom.lx, 1.0 / dom.lx);
      if (dom.periodic_z) dz = minimum_image(dz, dom.lz, 1.0 / dom.lz);
      const double ov = rad_[i] + rad_[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      const double ratio = ov / law::effective_radius(rad_[i], rad_[j]);
      if (ratio > worst) {
        worst = ratio;
        wa = input_of_slot_[i];
        wb = input_of_slot_[j];
        wov = ov;
      }
    }
  std::ostringstream msg;
  msg << "rdem: the simulation blew up at step " << step_ + 1 << " (t = " << time_ + cfg_.dt
      << " s): particles " << wa << " and " << wb << " overlap by " << wov << " m, "
      << worst << " x R*, above the limit of " << cfg_.blowup_overlap_fraction
      << " x R*. Reduce the time step or check the initial state.";
  throw BlowUpError(msg.str(), step_ + 1, wa, wb, wov);
}

std::vector<std::array<double, 3>> Simulation::positions() const {
  std::vector<std::array<double, 3>> out(x_.size());
  for (std::size_t s = 0; s < x_.size(); ++s)
    out[static_cast<std::size_t>(input_of_slot_[s])] = {x_[s], y_[s], z_[s]};
  return out;
}

std::vector<std::array<double, 3>> Simulation::velocities() const {
  std::vector<std::array<double, 3>> out(x_.size());
  for (std::size_t s = 0; s < x_.size(); ++s)
    out[static_cast<std::size_t>(input_of_slot_[s])] = {vx_[s], vy_[s], vz_[s]};
  return out;
}

std::vector<std::array<double, 3>> Simulation::angular_velocities() const {
  std::vector<std::array<double, 3>> out(x_.size());
  for (std::size_t s = 0; s < x_.size(); ++s)
    out[static_cast<std::size_t>(input_of_slot_[s])] = {wx_[s], wy_[s], wz_[s]};
  return out;
}

void Simulation::set_velocity(std::size_t input_index, const std::array<double, 3>& v,
                              const std::array<double, 3>& w) {
  const auto s = static_cast<std::size_t>(slot_of_input_.at(input_index));
  if (group_[s] != kFree) return;
  vx_[s] = v[0];
  vy_[s] = v[1];
  vz_[s] = v[2];
  wx_[s] = w[0];
  wy_[s] = w[1];
  wz_[s] = w[2];
}

double Simulation::radius(std::size_t k) const {
  return rad_[static_cast<std::size_t>(slot_of_input_.at(k))];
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

WallForces Simulation::wall_forces() const {
  WallForces w;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (group_[i] == kTop) {
      w.top[0] += fx_[i];
      w.top[1] += fy_[i];
      w.top[2] += fz_[i];
    } else if (group_[i] == kFrozen) {
      w.bottom[0] += fx_[i];
      w.bottom[1] += fy_[i];
      w.bottom[2] += fz_[i];
    }
  }
  return w;
}

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (group_[i] != kFree) continue;
    const double v2 = vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i];
    const double w2 = wx_[i] * wx_[i] + wy_[i] * wy_[i] + wz_[i] * wz_[i];
    e += 0.5 * mass_[i] * v2 + 0.5 * w2 * 0.4 * mass_[i] * rad_[i] * rad_[i];
  }
  return e;
}

std::array<double, 3> Simulation::momentum() const {
  std::array<double, 3> p{};
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (group_[i] != kFree) continue;
    p[0] += mass_[i] * vx_[i];
    p[1] += mass_[i] * vy_[i];
    p[2] += mass_[i] * vz_[i];
  }
  return p;
}

std::array<double, 3> Simulation::shear_history(std::size_t a, std::size_t b) const {
  if (list_.offset.size() != x_.size() + 1) return {0.0, 0.0, 0.0};
  double sign = 1.0;
  const std::int64_t k = list_.find(slot_of_input_.at(a), slot_of_input_.at(b), sign);
  if (k < 0) return {0.0, 0.0, 0.0};
  const auto& e = list_.entries[static_cast<std::size_t>(k)];
  return {sign * e.shear[0], sign * e.shear[1], sign * e.shear[2]};
}

std::vector<std::array<std::int32_t, 2>> Simulation::neighbour_pairs() const {
  std::vector<std::array<std::int32_t, 2>> out;
  for (std::size_t i = 0; i + 1 < list_.offset.size(); ++i)
    for (std::int32_t k = list_.offset[i]; k < list_.offset[i + 1]; ++k) {
      std::int32_t a = input_of_slot_[i];
      std::int32_t b = input_of_slot_[static_cast<std::size_t>(list_.entries[static_cast<std::size_t>(k)].j)];
      if (a > b) std::swap(a, b);
      out.push_back({a, b});
    }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rdem
