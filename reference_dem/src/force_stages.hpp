#pragma once
// Stages 1, 2 and 4 of the force pass (force_pass.cpp) and the block they
// fill: the filter that packs the pairs in contact, the gather of their
// records into block arrays, and the scatter of forces, torques and history.
// With AVX2 and FMA they move whole records as vectors (record_simd.hpp);
// without, the same stages run one pair at a time.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "rdem/contact_law.hpp"
#include "rdem/neighbor_list.hpp"
#include "rdem/particle_records.hpp"
#include "pass_data.hpp"
#include "record_simd.hpp"
#include "simulation_internal.hpp"

namespace rdem::force {

// 256 pairs: on the paper state 8 % faster than 128 and 4 % faster than
// 512 (best of 4 alternating runs each); the block, about 100 KiB, stays in
// L2. A multiple of 64, so that a block owns whole words of the touching
// bits.
constexpr int kBlock = 256;
static_assert(kBlock % 64 == 0);

// Block-local structure of arrays; `alignas` lets the vector loop use
// aligned loads, and being local, nothing in it aliases the particle data.
// Four lanes of slack past kBlock take the padding of the last group of four.
constexpr int kLanes = kBlock + 4;
struct ContactBlock {
  alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes], rsq[kLanes];
  alignas(64) double ri[kLanes], rj[kLanes], cims[kLanes];
  alignas(64) double vrx[kLanes], vry[kLanes], vrz[kLanes];
  alignas(64) double wix[kLanes], wiy[kLanes], wiz[kLanes];
  alignas(64) double wjx[kLanes], wjy[kLanes], wjz[kLanes];
  alignas(64) double kn[kLanes], kt[kLanes], damp[kLanes], ratio[kLanes], mu[kLanes];
  alignas(64) double shx[kLanes], shy[kLanes], shz[kLanes];
  // outputs
  alignas(64) double fx[kLanes], fy[kLanes], fz[kLanes];
  alignas(64) double tix[kLanes], tiy[kLanes], tiz[kLanes];
  alignas(64) double tjx[kLanes], tjy[kLanes], tjz[kLanes];
  alignas(64) double overlap[kLanes], fn[kLanes], ftx[kLanes], fty[kLanes], ftz[kLanes];
  alignas(64) double nx[kLanes], ny[kLanes], nz[kLanes];
  alignas(16) std::int32_t at[kLanes];  // position of each contact in the block
  // Where each contact's last spring is in PassData::shear_in, if it touched.
  alignas(16) std::int64_t from[kLanes];
  std::uint64_t was[kBlock / 64], now[kBlock / 64];  // touching bits before and after
  std::int64_t was_before[kBlock / 64];  // the springs before each word of `was`
};

inline bool was_touching(const ContactBlock& b, int q) { return (b.was[q >> 6] >> (q & 63)) & 1U; }

// Loads the block's touching bits from entry k0 on, and counts the springs
// before each word: the block's first is at `first` in shear_in. Returns the
// count of the block's springs.
inline std::int64_t load_was(ContactBlock& b, const std::uint64_t* touching, std::int64_t k0, int nb,
                             std::int64_t first) {
  std::int64_t r = first;
  for (int w = 0; w < (nb + 63) / 64; ++w) {
    b.was[w] = touching[(k0 >> 6) + w];
    b.was_before[w] = r;
    r += std::popcount(b.was[w]);
  }
  return r - first;
}

// Where the spring of the block's pair q is in shear_in, while it touches.
inline std::int64_t spring_of(const ContactBlock& b, int q) {
  const std::uint64_t below = (std::uint64_t{1} << (q & 63)) - 1U;
  return b.was_before[q >> 6] + std::popcount(b.was[q >> 6] & below);
}

// Stage 3's first and last parts, the same for every law. The geometry of
// contact q: the unit normal, the overlap, R* and m*, with 1/r, R* and m*
// from one division.
struct ContactGeometry {
  double n[3];
  double overlap, reff, meff;
};
[[gnu::always_inline]] inline ContactGeometry contact_geometry(const ContactBlock& b, int q) {
  const double r = std::sqrt(b.rsq[q]);
  const double radsum = b.ri[q] + b.rj[q];
  const double cimsum = b.cims[q];
  const double inv = 1.0 / (radsum * cimsum * r);
  const double rinv = radsum * cimsum * inv;
  return {{b.dx[q] * rinv, b.dy[q] * rinv, b.dz[q] * rinv},
          radsum - r,
          b.ri[q] * b.rj[q] * cimsum * r * inv,
          radsum * r * inv};
}

// The force on i, both torques (-c n x F_t, the cross product shared) and,
// when recorded, the contact's values; KeepNormal also when not recorded.
template <bool Record, bool KeepNormal>
[[gnu::always_inline]] inline void store_contact(ContactBlock& b, int q, const ContactGeometry& g, double fn,
                                                 const double* ft, double ci, double cj) {
  const double* n = g.n;
  b.fx[q] = fn * n[0] + ft[0];
  b.fy[q] = fn * n[1] + ft[1];
  b.fz[q] = fn * n[2] + ft[2];
  const double c0 = n[1] * ft[2] - n[2] * ft[1];
  const double c1 = n[2] * ft[0] - n[0] * ft[2];
  const double c2 = n[0] * ft[1] - n[1] * ft[0];
  b.tix[q] = -(ci * c0);
  b.tiy[q] = -(ci * c1);
  b.tiz[q] = -(ci * c2);
  b.tjx[q] = -(cj * c0);
  b.tjy[q] = -(cj * c1);
  b.tjz[q] = -(cj * c2);
  if constexpr (Record || KeepNormal) {
    b.nx[q] = n[0];
    b.ny[q] = n[1];
    b.nz[q] = n[2];
  }
  if constexpr (Record) {
    b.overlap[q] = g.overlap;
    b.fn[q] = fn;
    b.ftx[q] = ft[0];
    b.fty[q] = ft[1];
    b.ftz[q] = ft[2];
  }
}

#if RDEM_RECORD_SIMD
using namespace simd;

// Stage 1: the positions in the block of the nb pairs from k0 that touch,
// packed into b.at; their bits into b.now. Returns their count.
template <bool Tail>
[[gnu::always_inline]] inline unsigned filter_group(const PassData& d, const BoxLanes& box,
                                                   std::int64_t k0, int q0, int nb) {
  __m256d r[4];
  for (int l = 0; l < 4; ++l) {
    const NeighborEntry& e = d.ent[k0 + (Tail ? std::min(q0 + l, nb - 1) : q0 + l)];
    r[l] = difference_and_sum(load(d.pos[e.i]), load(d.pos[e.j]));
  }
  transpose(r);  // dx, dy, dz, r_i + r_j
  const unsigned bits = touching_lanes(box.distance_squared(r[0], r[1], r[2]), r[3]);
  return Tail ? bits & valid_lanes(nb - q0) : bits;
}

[[gnu::always_inline]] inline int filter(const PassData& d, std::int64_t k0, int nb, ContactBlock& b) {
  const BoxLanes box(d.box);
  int m = 0;
  for (int w = 0; w * 64 < nb; ++w) {
    // The word stays in a register: or-ing into memory chained every group
    // to the last one's store.
    std::uint64_t word = 0;
    const int full = std::min(nb, 64 * (w + 1)) & ~3;
    int q0 = 64 * w;
    for (; q0 < full; q0 += 4) {
      const unsigned bits = filter_group<false>(d, box, k0, q0, nb);
      word |= std::uint64_t{bits} << (q0 & 63);
      m += pack_lanes(bits, q0, &b.at[m]);
    }
    if (q0 < std::min(nb, 64 * (w + 1))) {
      const unsigned bits = filter_group<true>(d, box, k0, q0, nb);
      word |= std::uint64_t{bits} << (q0 & 63);
      m += pack_lanes(bits, q0, &b.at[m]);
    }
    b.now[w] = word;
  }
  return m;
}

// Stage 2, four contacts at a time; the last group repeats its last contact.
[[gnu::always_inline]] inline void gather(const PassData& d, std::int64_t k0, int m, ContactBlock& b) {
  const BoxLanes box(d.box);
  for (int q0 = 0; q0 < m; q0 += 4) {
    __m256d pi[4], pj[4], vr[4], wi[4], wj[4], cf[4], sh[4];
    double mu[4];
    for (int l = 0; l < 4; ++l) {
      const int at = b.at[q0 + l];
      const NeighborEntry& e = d.ent[k0 + at];
      const Motion& mi = d.mot[e.i];
      const Motion& mj = d.mot[e.j];
      pi[l] = load(d.pos[e.i]);
      pj[l] = load(d.pos[e.j]);
      vr[l] = difference_and_sum(load_velocity(mi), load_velocity(mj));  // v_i - v_j, 1/m_i + 1/m_j
      wi[l] = load_spin(mi);
      wj[l] = load_spin(mj);
      const std::size_t pm = d.mat[e.i] * d.nmat + d.mat[e.j];
      cf[l] = load(d.coef[pm]);
      mu[l] = d.mu[pm];
      const std::int64_t from = spring_of(b, at);
      b.from[q0 + l] = from;
      sh[l] = keep_if(load(d.shear_in[from]), was_touching(b, at));
    }
    transpose(pi);
    transpose(pj);
    const __m256d dx = box.image_x(_mm256_sub_pd(pi[0], pj[0]));
    const __m256d dy = _mm256_sub_pd(pi[1], pj[1]);
    const __m256d dz = box.image_z(_mm256_sub_pd(pi[2], pj[2]));
    store(&b.dx[q0], dx);
    store(&b.dy[q0], dy);
    store(&b.dz[q0], dz);
    store(&b.rsq[q0], squared_norm(dx, dy, dz));
    store(&b.ri[q0], pi[3]);
    store(&b.rj[q0], pj[3]);
    store_transposed(vr, &b.vrx[q0], &b.vry[q0], &b.vrz[q0], &b.cims[q0]);
    store_transposed(wi, &b.wix[q0], &b.wiy[q0], &b.wiz[q0]);
    store_transposed(wj, &b.wjx[q0], &b.wjy[q0], &b.wjz[q0]);
    store_transposed(cf, &b.kn[q0], &b.kt[q0], &b.damp[q0], &b.ratio[q0]);
    store(&b.mu[q0], _mm256_loadu_pd(mu));
    store_transposed(sh, &b.shx[q0], &b.shy[q0], &b.shz[q0]);
  }
}

// Stage 4: forces and torques back, contact by contact in order, and the
// springs to shear_out from `out` on: every contact's, updated or not, since
// the next pass finds them by the bits.
template <bool Windowed>
[[gnu::always_inline]] inline void scatter(const PassData& d, std::int64_t k0, int m, std::int64_t out,
                                           std::int64_t done, const ContactBlock& b) {
  for (int q0 = 0; q0 < m; q0 += 4) {
    __m256d f[4], ti[4], tj[4], sh[4];
    load_transposed(f, &b.fx[q0], &b.fy[q0], &b.fz[q0]);
    load_transposed(ti, &b.tix[q0], &b.tiy[q0], &b.tiz[q0]);
    load_transposed(tj, &b.tjx[q0], &b.tjy[q0], &b.tjz[q0]);
    load_transposed(sh, &b.shx[q0], &b.shy[q0], &b.shz[q0]);
    const int lanes = std::min(4, m - q0);
    for (int l = 0; l < lanes; ++l) {
      const int at = b.at[q0 + l];
      const NeighborEntry& e = d.ent[k0 + at];
      // Streamed where the loads are: the next pass reads them in order,
      // from memory, and bringing their lines in to write them costs a read.
      if constexpr (Windowed) {
        _mm256_stream_pd(&d.shear_out[out + q0 + l].x, sh[l]);
        add_force(d.ring[e.i & d.ring_mask], f[l], ti[l]);  // a row is never far
        subtract_force(load_of(d, e.j, done), f[l], tj[l]);
      } else {
        store(d.shear_out[out + q0 + l], sh[l]);
        add_force(d.loads[e.i], f[l], ti[l]);
        subtract_force(d.loads[e.j], f[l], tj[l]);
      }
    }
  }
}

#else

[[gnu::always_inline]] inline int filter(const PassData& d, std::int64_t k0, int nb, ContactBlock& b) {
  int m = 0;
  for (std::uint64_t& w : b.now) w = 0;
  for (int q = 0; q < nb; ++q) {
    const NeighborEntry& e = d.ent[k0 + q];
    const bool touching = detail::separation(d.pos[e.i], d.pos[e.j], d.box).touching();
    b.now[q >> 6] |= std::uint64_t{touching} << (q & 63);
    b.at[m] = q;
    m += touching ? 1 : 0;
  }
  return m;
}

[[gnu::always_inline]] inline void gather(const PassData& d, std::int64_t k0, int m, ContactBlock& b) {
  for (int q = 0; q < ((m + 3) & ~3); ++q) {
    const int at = b.at[q];
    const NeighborEntry& e = d.ent[k0 + at];
    const detail::Separation sep = detail::separation(d.pos[e.i], d.pos[e.j], d.box);
    b.dx[q] = sep.dx;
    b.dy[q] = sep.dy;
    b.dz[q] = sep.dz;
    b.rsq[q] = sep.rsq;
    b.ri[q] = d.pos[e.i].r;
    b.rj[q] = d.pos[e.j].r;
    const Motion& mi = d.mot[e.i];
    const Motion& mj = d.mot[e.j];
    b.vrx[q] = mi.vx - mj.vx;
    b.vry[q] = mi.vy - mj.vy;
    b.vrz[q] = mi.vz - mj.vz;
    b.cims[q] = mi.cim + mj.cim;
    b.wix[q] = mi.wx;
    b.wiy[q] = mi.wy;
    b.wiz[q] = mi.wz;
    b.wjx[q] = mj.wx;
    b.wjy[q] = mj.wy;
    b.wjz[q] = mj.wz;
    const std::size_t pm = d.mat[e.i] * d.nmat + d.mat[e.j];
    b.kn[q] = d.coef[pm].kn;
    b.kt[q] = d.coef[pm].kt;
    b.damp[q] = d.coef[pm].damp_n;
    b.ratio[q] = d.coef[pm].ratio_t;
    b.mu[q] = d.mu[pm];
    const bool was = was_touching(b, at);
    b.from[q] = spring_of(b, at);
    const ShearSpring& s = d.shear_in[b.from[q]];
    b.shx[q] = was ? s.x : 0.0;
    b.shy[q] = was ? s.y : 0.0;
    b.shz[q] = was ? s.z : 0.0;
  }
}

template <bool Windowed>
[[gnu::always_inline]] inline void scatter(const PassData& d, std::int64_t k0, int m, std::int64_t out,
                                           std::int64_t done, const ContactBlock& b) {
  for (int q = 0; q < m; ++q) {
    const int at = b.at[q];
    const NeighborEntry& e = d.ent[k0 + at];
    d.shear_out[out + q] = ShearSpring{b.shx[q], b.shy[q], b.shz[q], 0.0};
    Load& li = Windowed ? d.ring[e.i & d.ring_mask] : d.loads[e.i];
    li.fx += b.fx[q];
    li.fy += b.fy[q];
    li.fz += b.fz[q];
    li.tx += b.tix[q];
    li.ty += b.tiy[q];
    li.tz += b.tiz[q];
    Load& lj = Windowed ? load_of(d, e.j, done) : d.loads[e.j];
    lj.fx -= b.fx[q];
    lj.fy -= b.fy[q];
    lj.fz -= b.fz[q];
    lj.tx += b.tjx[q];
    lj.ty += b.tjy[q];
    lj.tz += b.tjz[q];
  }
}

#endif

}  // namespace rdem::force
