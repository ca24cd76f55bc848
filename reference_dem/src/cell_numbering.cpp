// How the cell grid numbers its cells (CellGrid, rdem/neighbor_list.hpp):
// the order of the axes, the fold of a periodic middle axis, and the strips
// that replace it at scale (docs/design.md §10). With the particles sorted
// by cell, this order is the slot order the force pass streams.
#include <algorithm>
#include <array>
#include <cstdint>

#include "rdem/neighbor_list.hpp"

namespace rdem {

// The axis with the most cells is numbered slowest and the one with the
// fewest fastest, so that a particle's forward neighbours lie within a slice
// of the slowest axis (a slice: the product of the two smaller counts) and
// three columns ahead of it, but for the pairs across that axis's periodic
// boundary; a periodic middle axis is folded (fold()) to keep it so. The
// force pass prefetches that far ahead (forward_reach), and the records it
// touches stay in L2 between their first use as a neighbour and their own
// row: on the sheared bed tiled to 8.5e5 particles, 41 ms a force
// pass against 58 ms with y slowest (best of 6 alternating rounds). The
// numbering alone, without the prefetch, changed nothing (docs/design.md §10).
void CellGrid::choose_numbering() {
  const std::array<std::int32_t, 3> n{nx_, ny_, nz_};
  // Ties keep x, then z, then y the slower: rows of the bed stay together.
  std::array<int, 3> axes{0, 2, 1};
  std::stable_sort(axes.begin(), axes.end(), [&n](int a, int b) { return n[a] > n[b]; });
  for (int k = 0; k < 3; ++k) axis_of_rank_[k] = axes[k];
  extent_of_rank_ = {n[axes[0]], n[axes[1]], n[axes[2]]};
  const int middle = axis_of_rank_[1];
  // Strips pay where a slice of the whole middle axis is more than twice
  // the wanted one, and where the slowest axis is long enough that a pair
  // across a strip's edge is farther than two of the strip's slices.
  // The strips share the axis evenly, so that none is left a cell or two
  // wide: all of a thin strip's particles would be at its edges.
  strip_ = strips_ = 0;
  if (strip_slice_ > 0 && extent_of_rank_[0] >= 8) {
    const std::int32_t width = std::max<std::int32_t>(2, strip_slice_ / extent_of_rank_[2]);
    if (extent_of_rank_[1] >= 2 * width) {
      strips_ = extent_of_rank_[1] / width;
      strip_ = (extent_of_rank_[1] + strips_ - 1) / strips_;
    }
  }
  fold_middle_ = strip_ == 0 && folding_ && (middle == 0 ? px_ : middle == 2 ? pz_ : false) &&
                 extent_of_rank_[1] >= 3;
}

// A periodic middle axis is numbered folded: 0, n-1, 1, n-2, ... Its
// neighbours across the boundary are then two places apart, as all others
// are, and not a whole slice: the reach of the forward pairs halves, from
// two slices to one, and so do the records the prefetch keeps in L2.
std::int32_t CellGrid::fold(std::int32_t k) const {
  const std::int32_t n = extent_of_rank_[1];
  if (!fold_middle_) return k;
  return 2 * k < n ? 2 * k : 2 * (n - 1 - k) + 1;
}
std::int32_t CellGrid::unfold(std::int32_t f) const {
  const std::int32_t n = extent_of_rank_[1];
  if (!fold_middle_) return f;
  return f % 2 == 0 ? f / 2 : n - 1 - (f - 1) / 2;
}

// With strips, strip s holds the middle-axis cells [first(s), first(s + 1))
// and its cells follow those of strip s - 1: slowest axis, then its part of
// the middle one, then the fastest.
std::int32_t CellGrid::strip_first(std::int32_t s) const { return s * extent_of_rank_[1] / strips_; }
std::int32_t CellGrid::strip_of(std::int32_t middle) const {
  return ((middle + 1) * strips_ - 1) / extent_of_rank_[1];
}

std::int32_t CellGrid::column_start(std::int32_t slow, std::int32_t middle) const {
  const std::int32_t n1 = extent_of_rank_[1];
  if (strips_ == 0) return (slow * n1 + fold(middle)) * extent_of_rank_[2];
  const std::int32_t s = strip_of(middle), first = strip_first(s);
  const std::int32_t width = strip_first(s + 1) - first;
  return (first * extent_of_rank_[0] + slow * width + (middle - first)) * extent_of_rank_[2];
}

std::int32_t CellGrid::cell_index(const std::array<std::int32_t, 3>& at) const {
  return column_start(at[axis_of_rank_[0]], at[axis_of_rank_[1]]) + at[axis_of_rank_[2]];
}

std::array<std::int32_t, 3> CellGrid::cell_coordinates(std::int32_t c) const {
  std::array<std::int32_t, 3> at{};
  at[axis_of_rank_[2]] = c % extent_of_rank_[2];
  const std::int32_t column = c / extent_of_rank_[2];
  if (strips_ > 0) {
    // A strip's columns start at first(s) times the slowest axis's cells.
    const std::int32_t n0 = extent_of_rank_[0], s = strip_of(column / n0), first = strip_first(s);
    const std::int32_t width = strip_first(s + 1) - first, in_strip = column - first * n0;
    at[axis_of_rank_[0]] = in_strip / width;
    at[axis_of_rank_[1]] = first + in_strip % width;
    return at;
  }
  at[axis_of_rank_[1]] = unfold(column % extent_of_rank_[1]);
  at[axis_of_rank_[0]] = column / extent_of_rank_[1];
  return at;
}

}  // namespace rdem
