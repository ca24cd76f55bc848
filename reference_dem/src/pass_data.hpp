#pragma once
// What the force pass's stages read and write (PassData), and the two
// streams it keeps beside the blocks: the prefetch of the particle records
// ahead of the rows, and the window the loads are summed in and written out
// from (LoadWindow, docs/design.md §10).
#include <algorithm>
#include <cstdint>

#include "rdem/contact_law.hpp"
#include "rdem/neighbor_list.hpp"
#include "rdem/particle_records.hpp"
#include "record_simd.hpp"
#include "simulation_internal.hpp"

namespace rdem::force {

// What stages 1, 2 and 4 read and write.
struct PassData {
  PosRad* __restrict pos;  // written only by a pass that integrates ahead
  Motion* __restrict mot;
  const std::uint8_t* __restrict mat;
  const law::HertzCoefficients* __restrict coef;
  const double* __restrict mu;
  std::size_t nmat;
  const NeighborEntry* __restrict ent;
  // The springs of the pairs that touched, in entry order, and this pass's
  // (NeighborList::shear); for YADE's law also their normals, likewise.
  const ShearSpring* __restrict shear_in;
  ShearSpring* __restrict shear_out;
  const ShearSpring* __restrict normal_in;
  ShearSpring* __restrict normal_out;
  Load* __restrict loads;  // where the pass leaves every particle's load, whole
  // The window the loads are summed in (LoadWindow), for the pass's copy
  // that has one: slot s's at ring[s & ring_mask] from the block that first
  // adds to it until its own row is done, or, for a far pair's far
  // particle, at far[far_index[s]] until the window reaches s. far_slots
  // are the far particles in slot order (far_count of them), far_reads the
  // far pairs; both end in LoadWindow::kFarEnd.
  Load* __restrict ring;
  std::int64_t ring_mask, ring_slots;
  Load* __restrict far;
  const std::int32_t* __restrict far_slots;
  std::int64_t far_count;
  const std::int32_t* __restrict far_index;
  const FarRead* __restrict far_reads;
  const Inverse* __restrict inverse;  // the fourth lanes of a load written whole
  detail::Periodic box;
  std::int64_t n;      // particles
  std::int64_t reach;  // how far ahead of a row its pairs reach, or -1: no prefetch
  // The windowed copy only (Config::integrate_ahead_above): each slot
  // but the top wall's takes the next step's kick and drift as its load is
  // written out, and the largest squared speed is measured (Simulation::run).
  // Needs the vector build.
  const std::uint8_t* __restrict group;
  double dt;
  bool ahead;
  // top: the last pass took this step's kick and drift ahead for every
  // slot but the top wall's, and this pass takes theirs as each enters the
  // window, at the wall's velocity (top_vx, top_vy, 0), before any pair
  // reads it.
  bool top;
  double top_vx, top_vy;
  std::int64_t span;  // LoadWindow::span
};

// Slot s's load while it is summed, from a block whose first row is at or
// past `done` (the slots below are written out).
[[gnu::always_inline]] inline Load& load_of(const PassData& d, std::int64_t s, std::int64_t done) {
  return s - done < d.ring_slots ? d.ring[s & d.ring_mask] : d.far[d.far_index[s]];
}

// Writes out the loads of the slots [done, upto), whose rows are all done,
// and readies their ring entries for the slots one window on. Streaming
// stores: the loads are next read by the integration, after the whole pass,
// so bringing their lines in to write them would only cost a read.
// `ahead`: the slots but the top wall's take the next step's kick and drift
// here instead, while their records are still in cache, and only the walls'
// loads, which the step's bookkeeping reads, are written. No pair of this
// pass reads a slot after its row is done: each pair's second particle lies
// past its row. A far particle's entry starts from what the far pairs
// added (`far_next`: the first far particle not yet reached, at slot
// `far_slot`, kept apart so that a slot that is not far costs a compare).
// Returns upto.
[[gnu::always_inline]] inline std::int64_t write_out_loads(const PassData& d, std::int64_t done, std::int64_t upto,
                                                          [[maybe_unused]] bool ahead,
                                                          [[maybe_unused]] Ahead& speeds, std::int64_t& far_next,
                                                          std::int64_t& far_slot) {
  for (; done < upto; ++done) {
    Load& r = d.ring[done & d.ring_mask];
    const Inverse& w = d.inverse[done];
#if RDEM_RECORD_SIMD
    const __m256d f = _mm256_blend_pd(_mm256_load_pd(&r.fx), _mm256_set1_pd(w.mass), 0b1000);
    const __m256d t = _mm256_blend_pd(_mm256_load_pd(&r.tx), _mm256_set1_pd(w.inertia), 0b1000);
    const std::uint8_t g = d.group[done];
    if (!ahead || g != detail::kFree) {
      _mm256_stream_pd(&d.loads[done].fx, f);
      _mm256_stream_pd(&d.loads[done].tx, t);
    }
    if (ahead && g != detail::kTop) {  // its velocity waits for the whole wall's load
      alignas(32) double vv[4];
      _mm256_store_pd(vv, simd::kick_and_drift(d.pos[done], d.mot[done], f, t, d.dt, true));
      const double v2 = detail::squared_speed(vv[0], vv[1], vv[2]);
      speeds.sum += v2;
      speeds.worst = speeds.worst > v2 ? speeds.worst : v2;
    }
#else
    d.loads[done] = r;
    d.loads[done].inv_mass = w.mass;
    d.loads[done].inv_inertia = w.inertia;
#endif
    const std::int64_t next = done + d.ring_slots;
    if (next == far_slot) [[unlikely]] {
      r = d.far[far_next];
      far_slot = d.far_slots[++far_next];
    } else {
      r = Load{};
    }
  }
  return upto;
}

// Where the windowed pass stands in slot order: the slots below `done` have
// their loads written out (the first rows of the list may have no pairs, and
// the last slots no row). `ahead` as for write_out_loads; the pass turns it
// off for the rest of its slots once a contact has blown up, so that the
// report finds the positions of the pairs it flags as they were.
struct WindowCursor {
  std::int64_t done = 0;
  bool ahead = false;
  std::int64_t front = 0;     // with d.top, the top wall's slots below it have moved
  std::int64_t far_next = 0;  // the first far particle the window has not reached
  std::int64_t far_slot = 0;  // and its slot
  std::int64_t far_front = 0;  // the first far particle at or past `front`
  // Before the first block, whose first row is `first_row`. The far
  // particles go first: a far pair reads its far particle a window or more
  // before the front reaches it.
  [[gnu::always_inline]] void start(const PassData& d, std::int64_t first_row, Ahead& next) {
    ahead = d.ahead;
    far_slot = d.far_slots[0];
    if (d.top) {
      for (std::int64_t f = 0; f < d.far_count; ++f) move_if_top_wall(d, d.far_slots[f]);
    }
    reach(d, first_row);
    rows_done(d, first_row, next);
  }
  // Before a block whose first row is `row`: every slot it can touch.
  [[gnu::always_inline]] void reach(const PassData& d, std::int64_t row) {
    if (d.top && front < d.n) front = move_top_wall(d, front, std::min(row + d.span, d.n));
  }
  // Every row below `upto` is done.
  [[gnu::always_inline]] void rows_done(const PassData& d, std::int64_t upto, Ahead& next) {
    reach(d, upto);
    done = write_out_loads(d, done, upto, ahead, next, far_next, far_slot);
  }

 private:
  // Slot s, if it is the top wall's (simd::move_with_top_wall).
  [[gnu::always_inline]] static void move_if_top_wall([[maybe_unused]] const PassData& d,
                                                      [[maybe_unused]] std::int64_t s) {
#if RDEM_RECORD_SIMD
    if (d.group[s] == detail::kTop)
      simd::move_with_top_wall(d.pos[s], d.mot[s], d.loads[s], d.top_vx, d.top_vy, d.dt);
#endif
  }
  // The top wall's slots in [from, to) but the far ones, which moved first.
  // Returns to.
  [[gnu::always_inline]] std::int64_t move_top_wall([[maybe_unused]] const PassData& d,
                                                    [[maybe_unused]] std::int64_t from, std::int64_t to) {
#if RDEM_RECORD_SIMD
    for (; from < to; ++from) {
      if (d.group[from] != detail::kTop) continue;
      while (d.far_slots[far_front] < from) ++far_front;
      if (d.far_slots[far_front] == from) continue;
      simd::move_with_top_wall(d.pos[from], d.mot[from], d.loads[from], d.top_vx, d.top_vy, d.dt);
    }
#endif
    return to;
  }
};

// The records the pairs read of slot s: its geometry and its motion.
// Always inlined, as the callers below (GCC drops prefetch-only calls).
template <int Locality>
[[gnu::always_inline]] inline void prefetch_records(const PassData& d, std::int64_t s) {
  __builtin_prefetch(&d.pos[s], 0, Locality);
  __builtin_prefetch(&d.mot[s], 0, Locality);
}

// Every pair's second particle lies at most d.reach slots past its row
// (forward_reach), so asking, in slot order, for the records of every
// particle up to that far past the row of entry `last` brings each one into
// L2 before its first use as a neighbour; it stays there until its own row.
// Returns the next slot to ask for. Always inlined: GCC's IPA judged a helper
// holding nothing but prefetches free of side effects and dropped its calls,
// prefetches and all (the ctest rdem.prefetch_emitted checks the library).
template <bool Windowed>
[[gnu::always_inline]] inline std::int64_t prefetch_ahead(const PassData& d, std::int64_t from, std::int64_t last) {
  const std::int64_t to = std::min<std::int64_t>(d.n, std::int64_t{d.ent[last].i} + d.reach + 1);
  // With the window, into L1 as well (prefetcht0): 0.95 of the step time
  // with prefetcht1 at 8.5e5 particles and 0.94 at 9.4e4 (in process, 8
  // alternating rounds, twice at 8.5e5). Measured for that copy only.
  constexpr int kLocality = Windowed ? 3 : 2;
  for (; from < to; ++from) {
    prefetch_records<kLocality>(d, from);
    if constexpr (!Windowed) __builtin_prefetch(&d.loads[from], 1, 2);  // the window's are not read
    if constexpr (Windowed) {
      if (d.top && d.group[from] == detail::kTop) __builtin_prefetch(&d.loads[from], 0, kLocality);
    }
  }
  return from;
}

// Where a pair reaches far (d.reach from kNearReach slots on), the records
// asked for a reach ahead have left L1, and some L2, by the time their own
// row and its nearest neighbours read them: the gather's loads and the kick
// and drift of the step taken ahead wait on them. So the rows through entry
// `last`, and kNearSlots past them (a row's own column and the next two),
// are asked for once more, into L1. In process against the pass without it
// (10 alternating rounds each, 2026-12-18): 0.91-0.94 of the step time at
// 8.5e5 particles (reach about 4,000) with 64-128 slots (the AVX2 copy
// 0.90), 0.96-0.97 at 2.6e5 and 0.94-0.97 at 1.05e6; 32 slots gave 0.96
// and 160-256 0.95-1.04 at 8.5e5. At 9.4e4 (reach about 1,400), where L2
// still holds the records, it cost 2-3 %. Unconfirmed: half an hour later,
// three more runs at 8.5e5 gave 1.007-1.021 (design §10).
inline constexpr std::int64_t kNearReach = 2048, kNearSlots = 96;
[[gnu::always_inline]] inline std::int64_t prefetch_near(const PassData& d, std::int64_t from, std::int64_t last) {
  if (d.reach < kNearReach) return from;
  const std::int64_t to = std::min<std::int64_t>(d.n, std::int64_t{d.ent[last].i} + kNearSlots);
  for (; from < to; ++from) prefetch_records<3>(d, from);
  return from;
}

// The far particles of the far pairs through entry `last`, which the
// stream of slots a reach ahead of the rows does not hold (LoadWindow::
// far_reads, from `from` on). Returns the next far pair to ask for.
[[gnu::always_inline]] inline std::int64_t prefetch_far(const PassData& d, std::int64_t from, std::int64_t last) {
  // Their far loads too, for writing, took 1.03 of the old step time where
  // without them it took 0.94 (in process, 8.5e5 particles, both with the
  // far loads zeroed as the window took them).
  for (; d.far_reads[from].entry <= last; ++from)
    prefetch_records<2>(d, d.far_reads[from].slot);
  return from;
}

}  // namespace rdem::force
