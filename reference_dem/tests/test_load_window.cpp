// The window the force pass sums the loads in (LoadWindow), planned from
// the list at each rebuild, and the strips that bound how far a pair
// reaches (CellGrid::set_strip_slice; docs/design.md §10).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

#include "cell_ordered_gas.hpp"
#include "rdem/neighbor_list.hpp"

namespace rdem {
namespace {

using test::CellOrderedGas;
using test::in_cell_order;
using test::random_gas;

// The force pass sums each block's loads in a window of LoadWindow::slots
// from the block's first row (design §10): every pair of a block lies within
// its span of it, but the far ones, whose far particles wait apart. Those
// reach a window or more past the block's first row, are listed in slot
// order and in the far reads in entry order, and `far_ok` says why each is
// far. Returns the far pairs.
template <class FarOk>
std::size_t expect_window_holds(const NeighborList& list, std::int64_t n, std::int64_t block, std::int64_t reach,
                                FarOk far_ok) {
  const LoadWindow w = load_window(list, n, block, reach);
  EXPECT_GT(w.slots, 0) << "block " << block;
  EXPECT_EQ(std::popcount(static_cast<std::uint64_t>(w.slots)), 1);
  EXPECT_LE(4 * w.slots, n);
  // The window is the power of two from its span on, no larger: a ring
  // twice the size would only push more of the records out of L2.
  EXPECT_GT(2 * w.span, w.slots);
  EXPECT_LE(w.span, w.slots);
  EXPECT_TRUE(std::is_sorted(w.far.begin(), w.far.end()));
  EXPECT_EQ(std::adjacent_find(w.far.begin(), w.far.end()), w.far.end()) << "a far particle listed twice";
  // Each list ends where the pass's cursors stop.
  if (w.far.empty() || w.far_reads.empty()) {
    ADD_FAILURE() << "the far lists have no end";
    return 0;
  }
  EXPECT_EQ(w.far.back(), LoadWindow::kFarEnd);
  EXPECT_EQ(w.far_reads.back().entry, LoadWindow::kFarEnd);
  EXPECT_EQ(w.far_particles(), w.far.size() - 1);
  std::size_t far = 0;
  std::set<std::int32_t> far_slots;
  for (std::size_t k0 = 0; k0 < list.entries.size(); k0 += static_cast<std::size_t>(block)) {
    const std::int64_t base = list.entries[k0].i;
    for (std::size_t k = k0; k < std::min(list.entries.size(), k0 + static_cast<std::size_t>(block)); ++k) {
      const NeighborEntry& e = list.entries[k];
      EXPECT_LT(e.i - base, w.slots) << "a row outside the window";
      if (e.j - base < w.slots) {
        EXPECT_LT(e.j - base, w.span) << "entry " << k << " is past the span";
        continue;
      }
      EXPECT_TRUE(far_ok(e)) << "entry " << k << " is far for no reason";
      EXPECT_GT(e.j - e.i, reach) << "entry " << k << " is far within the reach";
      far_slots.insert(e.j);
      if (far + 1 >= w.far_reads.size()) {
        ADD_FAILURE() << "entry " << k << " is missing from the far reads";
        return far;
      }
      EXPECT_EQ(w.far_reads[far].entry, static_cast<std::int32_t>(k));
      EXPECT_EQ(w.far_reads[far].slot, e.j);
      const std::int32_t f = w.far_index[static_cast<std::size_t>(e.j)];
      EXPECT_EQ(w.far[static_cast<std::size_t>(f)], e.j) << "far_index of entry " << k;
      ++far;
    }
  }
  EXPECT_EQ(far + 1, w.far_reads.size());
  EXPECT_EQ(far_slots, std::set<std::int32_t>(w.far.begin(), w.far.end() - 1));
  return far;
}

// Without strips the far pairs are those wrapped across the slowest axis;
// without the cell order, no window pays.
TEST(NeighbourList, LoadWindowHoldsEveryBlocksPairs) {
  const double lx = 0.6, ly = 0.1, lz = 0.15;
  const CellOrderedGas sorted = in_cell_order(random_gas(3000, lx, ly, lz, 9), Domain{lx, lz, true, true}, 0.025, 0.004);
  const std::vector<ParticleInit>& gas = sorted.gas;
  const auto n = static_cast<std::int64_t>(gas.size());
  const std::int64_t reach = forward_reach(sorted.list, sorted.grid);
  EXPECT_EQ(load_window(sorted.input_order, n, 256, n).slots, 0) << "particles in input order";
  for (const std::int64_t block : {16, 64, 256, 512}) {
    const std::size_t far = expect_window_holds(sorted.list, n, block, reach, [&](const NeighborEntry& e) {
      return std::abs(gas[static_cast<std::size_t>(e.i)].x[0] - gas[static_cast<std::size_t>(e.j)].x[0]) > 0.5 * lx;
    });
    EXPECT_GT(far, 0U) << "the box is periodic in x: some pairs wrap";
  }
}

// Cut into strips along the middle axis (z), the grid numbers each strip
// whole, so a pair reaches a slice of its strip ahead, not one of the whole
// box: the reach shrinks with the strip. The list is still brute force's,
// each pair points forward, and the pairs past the reach (those across a
// strip's edge, or wrapped across x) are the window's far ones.
TEST(NeighbourList, StripsBoundTheReach) {
  // 24 x 3 x 16 cells of 0.03, no smaller than the largest cut (0.028).
  const double lx = 0.73, ly = 0.1, lz = 0.49;
  const std::vector<ParticleInit> input = random_gas(8000, lx, ly, lz, 21);
  const Domain d{lx, lz, true, true};
  const CellOrderedGas folded = in_cell_order(input, d, 0.03, 0.004);
  const CellOrderedGas striped = in_cell_order(input, d, 0.03, 0.004, 12);
  ASSERT_EQ(folded.grid.strip_width(), 0);
  ASSERT_EQ(striped.grid.column_cells(), 3);
  const std::int32_t width = striped.grid.strip_width();
  ASSERT_EQ(width, 4) << "12 cells per slice, 3 per column";
  EXPECT_EQ(striped.grid.slice_cells(), 12);
  const std::vector<ParticleInit>& gas = striped.gas;
  const auto n = static_cast<std::int32_t>(gas.size());
  std::set<std::pair<std::int32_t, std::int32_t>> listed;
  for (const NeighborEntry& e : striped.list.entries) {
    ASSERT_GT(e.j, e.i) << "a pair points backwards";
    listed.insert({e.i, e.j});
  }
  const auto pairs = brute_force_pairs(test::GasArrays(gas).view(), d, 0.004);
  using PairSet = std::set<std::pair<std::int32_t, std::int32_t>>;
  EXPECT_EQ(listed, PairSet(pairs.begin(), pairs.end()));
  EXPECT_EQ(listed.size(), striped.list.entries.size()) << "a pair listed twice";
  const std::int64_t reach = forward_reach(striped.list, striped.grid);
  EXPECT_LT(2 * reach, forward_reach(folded.list, folded.grid)) << "strips a quarter of the axis wide";
  const auto strip = [&](double zc) { return static_cast<int>(zc / (width * lz / 16)); };
  const auto far_ok = [&](const NeighborEntry& e) {
    const auto& a = gas[static_cast<std::size_t>(e.i)].x;
    const auto& b = gas[static_cast<std::size_t>(e.j)].x;
    return std::abs(a[0] - b[0]) > 0.5 * lx || strip(a[2]) != strip(b[2]);
  };
  std::size_t beyond = 0;
  for (const NeighborEntry& e : striped.list.entries)
    if (e.j - e.i > reach) {
      ++beyond;
      EXPECT_TRUE(far_ok(e)) << "a pair past the reach within one strip";
    }
  EXPECT_GT(beyond, 0U);
  EXPECT_LT(beyond, striped.list.entries.size() / 2);
  for (const std::int64_t block : {16, 256}) EXPECT_GT(expect_window_holds(striped.list, n, block, reach, far_ok), 0U);
}

}  // namespace
}  // namespace rdem
