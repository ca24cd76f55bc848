#pragma once
// AVX2 pieces of the force pass and the integration. Every record they
// touch is four doubles (PosRad, either half of Motion or Load,
// HertzCoefficients, ShearSpring), so one vector load fetches a record and
// a 4 x 4 transpose turns four records into the lanes the contact law's
// block arrays hold; the scatter transposes back. Each lane's arithmetic is
// the scalar code's, operation for operation (detail::separation, the law's
// differences and sums, the kick and drift), so vector and scalar builds
// agree.
#if defined(__AVX2__) && defined(__FMA__)
#define RDEM_RECORD_SIMD 1
#include <immintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>

#include "rdem/contact_law.hpp"
#include "rdem/neighbor_list.hpp"
#include "rdem/particle_records.hpp"
#include "simulation_internal.hpp"

namespace rdem::simd {

inline __m256d load(const PosRad& p) { return _mm256_load_pd(&p.x); }
inline __m256d load(const ShearSpring& s) { return _mm256_load_pd(&s.x); }
inline __m256d load(const law::HertzCoefficients& c) { return _mm256_loadu_pd(&c.kn); }
inline __m256d load_velocity(const Motion& m) { return _mm256_load_pd(&m.vx); }  // vx vy vz 1/m
inline __m256d load_spin(const Motion& m) { return _mm256_load_pd(&m.wx); }
inline __m256d load_force(const Load& l) { return _mm256_load_pd(&l.fx); }  // fx fy fz 0
inline __m256d load_torque(const Load& l) { return _mm256_load_pd(&l.tx); }
inline void store(PosRad& p, __m256d v) { _mm256_store_pd(&p.x, v); }
inline void store_velocity(Motion& m, __m256d v) { _mm256_store_pd(&m.vx, v); }
inline void store_spin(Motion& m, __m256d v) { _mm256_store_pd(&m.wx, v); }
inline void store(double* at, __m256d v) { _mm256_store_pd(at, v); }
inline void store(ShearSpring& s, __m256d v) { _mm256_store_pd(&s.x, v); }

// {a0 - b0, a1 - b1, a2 - b2, a3 + b3}: the separation and the radius sum
// of two PosRad, or the relative velocity and the inverse-mass sum of two
// Motion. The products are by ±1, exact, so each lane is one rounding, as
// a plain difference or sum.
inline __m256d difference_and_sum(__m256d a, __m256d b) {
  return _mm256_fmadd_pd(b, _mm256_setr_pd(-1.0, -1.0, -1.0, 1.0), a);
}

// Rows r[0..3] become columns.
inline void transpose(__m256d r[4]) {
  const __m256d t0 = _mm256_unpacklo_pd(r[0], r[1]);
  const __m256d t1 = _mm256_unpackhi_pd(r[0], r[1]);
  const __m256d t2 = _mm256_unpacklo_pd(r[2], r[3]);
  const __m256d t3 = _mm256_unpackhi_pd(r[2], r[3]);
  r[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  r[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  r[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  r[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// Four records' first three (or four) fields into block arrays.
inline void store_transposed(__m256d r[4], double* a, double* b, double* c, double* d = nullptr) {
  transpose(r);
  store(a, r[0]);
  store(b, r[1]);
  store(c, r[2]);
  if (d) store(d, r[3]);
}

// Block arrays a, b, c at four contacts into {a, b, c, 0} per contact.
inline void load_transposed(__m256d r[4], const double* a, const double* b, const double* c) {
  r[0] = _mm256_load_pd(a);
  r[1] = _mm256_load_pd(b);
  r[2] = _mm256_load_pd(c);
  r[3] = _mm256_setzero_pd();
  transpose(r);
}

// dx dx + dy dy + dz dz, contracted as GCC contracts detail::separation's.
inline __m256d squared_norm(__m256d dx, __m256d dy, __m256d dz) {
  return _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
}

// detail::Periodic in lanes: minimum_image() is d - l rint(d / l).
struct BoxLanes {
  __m256d lx, inv_lx, lz, inv_lz;
  explicit BoxLanes(const detail::Periodic& p) : BoxLanes(p.lx, p.inv_lx, p.lz, p.inv_lz) {}
  BoxLanes(double l_x, double inv_l_x, double l_z, double inv_l_z)
      : lx(_mm256_set1_pd(l_x)), inv_lx(_mm256_set1_pd(inv_l_x)), lz(_mm256_set1_pd(l_z)),
        inv_lz(_mm256_set1_pd(inv_l_z)) {}
  [[nodiscard]] __m256d image_x(__m256d d) const { return image(d, lx, inv_lx); }
  [[nodiscard]] __m256d image_z(__m256d d) const { return image(d, lz, inv_lz); }
  [[nodiscard]] __m256d distance_squared(__m256d dx, __m256d dy, __m256d dz) const {
    return squared_norm(image_x(dx), dy, image_z(dz));
  }

 private:
  static __m256d image(__m256d d, __m256d l, __m256d inv_l) {
    const __m256d k = _mm256_round_pd(_mm256_mul_pd(d, inv_l), _MM_FROUND_CUR_DIRECTION);
    return _mm256_fnmadd_pd(k, l, d);
  }
};

// Bit l set where lane l touches (Separation::touching).
inline unsigned touching_lanes(__m256d rsq, __m256d radsum) {
  return static_cast<unsigned>(
      _mm256_movemask_pd(_mm256_cmp_pd(rsq, _mm256_mul_pd(radsum, radsum), _CMP_LT_OQ)));
}
inline unsigned valid_lanes(int left) { return left >= 4 ? 0xFU : (1U << left) - 1U; }

// Writes q0 + l for every set bit l, packed, to out (four ints of room);
// returns how many. A table of the 16 lane orders keeps it branch-free.
inline int pack_lanes(unsigned bits, int q0, std::int32_t* out) {
  alignas(16) static constexpr std::int32_t kOrder[16][4] = {
      {0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0},
      {1, 2, 0, 0}, {0, 1, 2, 0}, {3, 0, 0, 0}, {0, 3, 0, 0}, {1, 3, 0, 0}, {0, 1, 3, 0},
      {2, 3, 0, 0}, {0, 2, 3, 0}, {1, 2, 3, 0}, {0, 1, 2, 3}};
  const __m128i order = _mm_load_si128(reinterpret_cast<const __m128i*>(kOrder[bits]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_add_epi32(order, _mm_set1_epi32(q0)));
  return std::popcount(bits);
}

// The entries {j0 + l, i} for every set bit l, packed, to out (four of
// room); returns how many.
inline int pack_entries(unsigned bits, std::int32_t i, std::int32_t j0, NeighborEntry* out) {
  static_assert(sizeof(NeighborEntry) == 8 && offsetof(NeighborEntry, j) == 0);
  alignas(16) std::int32_t lanes[4];
  const int m = pack_lanes(bits, j0, lanes);
  const __m256i js = _mm256_cvtepi32_epi64(_mm_load_si128(reinterpret_cast<const __m128i*>(lanes)));
  const __m256i row = _mm256_set1_epi64x(static_cast<std::int64_t>(static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_or_si256(js, row));
  return m;
}

// v where keep, else zero (a history that did not survive a separation).
inline __m256d keep_if(__m256d v, bool keep) {
  return _mm256_and_pd(v, _mm256_castsi256_pd(_mm256_set1_epi64x(-static_cast<std::int64_t>(keep))));
}

// Load = {fx fy fz 0, tx ty tz 0}; f and t carry a zero fourth lane, so the
// pads stay zero.
inline void add_force(Load& l, __m256d f, __m256d t) {
  _mm256_store_pd(&l.fx, _mm256_add_pd(_mm256_load_pd(&l.fx), f));
  _mm256_store_pd(&l.tx, _mm256_add_pd(_mm256_load_pd(&l.tx), t));
}
inline void subtract_force(Load& l, __m256d f, __m256d t) {
  _mm256_store_pd(&l.fx, _mm256_sub_pd(_mm256_load_pd(&l.fx), f));
  _mm256_store_pd(&l.tx, _mm256_add_pd(_mm256_load_pd(&l.tx), t));
}

// A record's velocity and spin after the pending half kick (where there is
// one) and the step's own, under the load's force f and torque t, whose
// fourth lanes hold 1/m and 1/I. The integration and the force pass that
// takes the next step's kick and drift both take them here, so that they
// agree to the bit.
struct Kicked {
  __m256d vel, spin;
};
[[gnu::always_inline]] inline Kicked kicked(const Motion& m, __m256d f, __m256d t, double dtf, bool pending) {
  const __m256d zero = _mm256_setzero_pd();
  __m256d vel = load_velocity(m), spin = load_spin(m);
  const __m256d body = _mm256_blend_pd(zero, _mm256_permute4x64_pd(spin, 0xFF), 0b0010);  // {0, body_fy, 0, 0}
  const __m256d a = _mm256_set1_pd(dtf * f[3]), b = _mm256_set1_pd(dtf * t[3]);
  const __m256d f3 = _mm256_blend_pd(_mm256_add_pd(f, body), zero, 0b1000), t3 = _mm256_blend_pd(t, zero, 0b1000);
  if (pending) {
    vel = _mm256_fmadd_pd(a, f3, vel);
    spin = _mm256_fmadd_pd(b, t3, spin);
  }
  return {_mm256_fmadd_pd(a, f3, vel), _mm256_fmadd_pd(b, t3, spin)};
}

// Both kicks and the drift of one record under the force f and torque t
// (fourth lanes 1/m and 1/I); returns the new velocity.
[[gnu::always_inline]] inline __m256d kick_and_drift(PosRad& p, Motion& m, __m256d f, __m256d t, double dt,
                                                     bool pending) {
  const Kicked k = kicked(m, f, t, 0.5 * dt, pending);
  store(p, _mm256_fmadd_pd(_mm256_setr_pd(dt, dt, dt, 0.0), k.vel, load(p)));
  store_velocity(m, k.vel);
  store_spin(m, k.spin);
  return k.vel;
}
[[gnu::always_inline]] inline __m256d kick_and_drift(PosRad& p, Motion& m, const Load& l, double dt, bool pending) {
  return kick_and_drift(p, m, load_force(l), load_torque(l), dt, pending);
}

// A top wall's slot takes the wall's velocity (vx, vy, 0) and the step's
// kick and drift, as the integration takes them after the wall's half kick
// (its zero inverses make the kick add nothing).
[[gnu::always_inline]] inline void move_with_top_wall(PosRad& p, Motion& m, const Load& l, double vx, double vy,
                                                      double dt) {
  m.vx = vx;
  m.vy = vy;
  m.vz = 0.0;
  kick_and_drift(p, m, l, dt, true);
}

// initial_integrate's loop over whole groups of four from i, as the scalar
// loop: each record is one vector, and the fourth lanes ride along
// unchanged (the kick and drift add zero there). Advances i past them. The
// body force goes into the y lane as the scalar loop adds it; the x and z
// lanes add +0.0, which changes nothing, since a sum of contact forces
// begun at +0.0 is never -0.0.
inline void integrate_fours(PosRad* __restrict pos, Motion* __restrict mot, Load* __restrict loads,
                            std::int64_t& i, std::int64_t end, double dt, bool pending, bool clear,
                            double& worst, double& sum) {
  const __m256d zero = _mm256_setzero_pd();
  __m256d worst4 = _mm256_setzero_pd(), sum4 = _mm256_setzero_pd();
  for (; i + 4 <= end; i += 4) {
    __m256d v[4];
    for (int q = 0; q < 4; ++q) {
      Load& l = loads[i + q];
      v[q] = kick_and_drift(pos[i + q], mot[i + q], l, dt, pending);
      if (clear) {  // clear_contacts(), for a force pass that adds in place
        _mm256_store_pd(&l.fx, _mm256_blend_pd(zero, load_force(l), 0b1000));
        _mm256_store_pd(&l.tx, _mm256_blend_pd(zero, load_torque(l), 0b1000));
      }
    }
    transpose(v);
    const __m256d v2 = squared_norm(v[0], v[1], v[2]);
    sum4 = _mm256_add_pd(sum4, v2);
    worst4 = _mm256_max_pd(worst4, v2);
  }
  alignas(32) double w4[4], s4[4];
  _mm256_store_pd(w4, worst4);
  _mm256_store_pd(s4, sum4);
  for (int q = 0; q < 4; ++q) {
    worst = worst > w4[q] ? worst : w4[q];
    sum += s4[q];
  }
}

}  // namespace rdem::simd
#else
#define RDEM_RECORD_SIMD 0
#endif
