#pragma once
// Verlet list from a cell grid. Each pair is stored once, in the row of one
// of its particles (find looks in both); the pairs in contact have their
// shear history beside the list, one spring per contact.
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace rdem {

struct Domain {
  double lx = 1.0;
  double lz = 1.0;
  bool periodic_x = true;
  bool periodic_z = true;
};

// Minimum-image shift for a separation d along a periodic axis of length l.
inline double minimum_image(double d, double l, double inv_l) {
  return d - l * __builtin_rint(d * inv_l);
}

// The row particle i is kept beside j so the force pass can treat the list
// as one flat stream of pairs, in blocks that cross row boundaries.
struct NeighborEntry {
  std::int32_t j = 0;
  std::int32_t i = 0;
};

// A pair's shear displacement (the row particle's relative to the other),
// padded to 32 bytes so the force pass moves it as one vector.
struct alignas(32) ShearSpring {
  double x = 0.0, y = 0.0, z = 0.0, pad = 0.0;
};

struct NeighborList {
  std::vector<std::int32_t> offset;  // N + 1
  std::vector<NeighborEntry> entries;
  // One bit per entry: the pair touched at the last force evaluation. A pair
  // that separates just clears its bit.
  std::vector<std::uint64_t> touching;
  // The shear springs of the entries whose bit is set, in entry order: entry
  // k's is shear[rank(k)]. Kept per contact rather than per entry, they are
  // a fifth of the bytes on the quick case's sheared bed (3.4 listed pairs
  // and 0.7 contacts per particle), and the force pass reads them densely,
  // in order, where the hardware prefetcher follows. The vector may be
  // longer than the count of set bits: the rest is room, and means nothing.
  std::vector<ShearSpring> shear;
  // For a law whose history turns with the contact plane (YADE's), each
  // contact's normal at the last force evaluation, in the same order as
  // `shear`; empty otherwise.
  std::vector<ShearSpring> normal_prev;
  [[nodiscard]] std::size_t pairs() const { return entries.size(); }
  [[nodiscard]] bool in_contact(std::size_t k) const { return (touching[k >> 6] >> (k & 63)) & 1U; }
  // The set bits before entry k: where its spring is while it is in contact.
  [[nodiscard]] std::size_t rank(std::size_t k) const {
    std::size_t r = 0;
    for (std::size_t w = 0; w < (k >> 6); ++w) r += static_cast<std::size_t>(std::popcount(touching[w]));
    const std::uint64_t below = (std::uint64_t{1} << (k & 63)) - 1U;
    return r + static_cast<std::size_t>(std::popcount(touching[k >> 6] & below));
  }
  // f(k, r) for every entry k in contact, in entry order; r = rank(k).
  template <class F>
  void for_each_contact(F&& f) const {
    std::size_t r = 0;
    for (std::size_t w = 0; w < touching.size(); ++w)
      for (std::uint64_t bits = touching[w]; bits != 0; bits &= bits - 1)
        f(64 * w + static_cast<std::size_t>(std::countr_zero(bits)), r++);
  }
  [[nodiscard]] std::array<double, 3> history(std::size_t k) const {
    if (!in_contact(k)) return {0.0, 0.0, 0.0};
    const ShearSpring& s = shear[rank(k)];
    return {s.x, s.y, s.z};
  }
  // Index of pair (a, b)'s entry, or -1; sign is -1 when it is stored in
  // b's row (its history is then b's displacement relative to a).
  [[nodiscard]] std::int64_t find(std::int32_t a, std::int32_t b, double& sign) const {
    for (int pass = 0; pass < 2; ++pass) {
      const std::int32_t row = pass == 0 ? a : b, other = pass == 0 ? b : a;
      for (std::int32_t k = offset[static_cast<std::size_t>(row)];
           k < offset[static_cast<std::size_t>(row) + 1]; ++k)
        if (entries[static_cast<std::size_t>(k)].j == other) {
          sign = pass == 0 ? 1.0 : -1.0;
          return k;
        }
    }
    return -1;
  }
};

// Particle i's coordinate is x[i * stride]: plain arrays have stride 1,
// the engine's packed {x, y, z, r} records stride 4.
struct ParticleView {
  const double* x;
  const double* y;
  const double* z;
  const double* radius;
  const std::uint8_t* group;  // pairs of two non-free particles are excluded
  std::int32_t n;
  std::int32_t stride = 1;
};

// Cell grid of cubes no smaller than cell_size covering the particles.
class CellGrid {
 public:
  void assign(const ParticleView& p, const Domain& d, double cell_size);
  // Whether assign() numbers a periodic middle axis folded (fold()); on by default.
  void set_folding(bool on) { folding_ = on; }
  // Whether assign() cuts the middle axis into strips of about `cells`
  // cells per slice (0: never; off by default). A strip is numbered whole,
  // slowest axis first, before the next (strip_width()): a pair then
  // reaches a slice of the strip ahead of its row, not one of the whole
  // middle axis, but for the pairs across a strip's edge (docs/design.md
  // §10). Strips replace the fold.
  void set_strip_slice(std::int32_t cells) { strip_slice_ = cells; }
  // Middle-axis cells of the widest strip, or 0: no strips.
  [[nodiscard]] std::int32_t strip_width() const { return strip_; }
  [[nodiscard]] std::int32_t cell_count() const { return nx_ * ny_ * nz_; }
  [[nodiscard]] const std::vector<std::int32_t>& cell_of() const { return cell_of_; }
  [[nodiscard]] const std::vector<std::int32_t>& start() const { return start_; }
  // Particles sorted by cell, stable in particle order.
  [[nodiscard]] const std::vector<std::int32_t>& sorted() const { return sorted_; }
  // After the caller has permuted the particles into sorted() order, the
  // grid follows it without a second pass over the positions.
  void follow_sort();
  // Whether the particles are in the grid's cell order (follow_sort).
  [[nodiscard]] bool in_cell_order() const { return in_cell_order_; }
  // Distinct neighbouring cells (including c itself) of cell c.
  void neighbours(std::int32_t c, std::vector<std::int32_t>& out) const;
  // Those from c on, as runs of consecutive cells [first, last]: with the
  // particles in cell order, a few runs of slots. `scratch` is the caller's.
  void forward_runs(std::int32_t c, std::vector<std::int32_t>& scratch,
                    std::vector<std::array<std::int32_t, 2>>& runs) const;
  // Cells per layer of the slowest-numbered axis (of a strip, with strips).
  [[nodiscard]] std::int32_t slice_cells() const {
    return (strip_ > 0 ? strip_ : extent_of_rank_[1]) * extent_of_rank_[2];
  }
  // Cells along the fastest-numbered axis: a column.
  [[nodiscard]] std::int32_t column_cells() const { return extent_of_rank_[2]; }

 private:
  void choose_numbering();
  [[nodiscard]] bool periodic(int axis) const;
  // forward_runs where the fastest axis does not wrap: one run per column.
  void column_runs(std::int32_t c, std::vector<std::array<std::int32_t, 2>>& runs) const;
  [[nodiscard]] std::int32_t cell_index(const std::array<std::int32_t, 3>& at) const;
  // The first cell of the column at (slowest, middle) axis coordinates.
  [[nodiscard]] std::int32_t column_start(std::int32_t slow, std::int32_t middle) const;
  [[nodiscard]] std::int32_t strip_first(std::int32_t s) const;  // its first middle-axis cell
  [[nodiscard]] std::int32_t strip_of(std::int32_t middle) const;
  [[nodiscard]] std::int32_t fold(std::int32_t k) const;    // the middle axis's numbering
  [[nodiscard]] std::int32_t unfold(std::int32_t f) const;  // and back
  [[nodiscard]] std::array<std::int32_t, 3> cell_coordinates(std::int32_t c) const;
  std::int32_t nx_ = 1, ny_ = 1, nz_ = 1;
  double x_lo_ = 0, y_lo_ = 0, z_lo_ = 0;
  double inv_wx_ = 1, inv_wy_ = 1, inv_wz_ = 1;
  bool px_ = true, pz_ = true;
  // The axes (0 x, 1 y, 2 z) from the slowest-numbered to the fastest, and
  // their cell counts.
  std::array<int, 3> axis_of_rank_{1, 2, 0};
  std::array<std::int32_t, 3> extent_of_rank_{1, 1, 1};
  bool folding_ = true;
  bool fold_middle_ = false;
  std::int32_t strip_slice_ = 0;
  std::int32_t strips_ = 0;  // strips along the middle axis, 0: none
  std::int32_t strip_ = 0;   // the widest one's middle-axis cells
  bool in_cell_order_ = false;
  std::vector<std::int32_t> cell_of_, start_, sorted_;
  // Scratch kept between rebuilds: a buffer the size of the particle or
  // cell count, allocated afresh at each rebuild, is a new mapping above
  // malloc's mmap threshold, and at 1e6 particles its page faults cost
  // more than the search itself.
  std::vector<std::int32_t> scratch_;
};

// Rebuilds `list` from the grid: every pair closer than r_i + r_j + skin.
// Every pair starts out of contact; the caller carries the history over.
void build_neighbor_list(const ParticleView& p, const Domain& d, const CellGrid& grid,
                         double skin, NeighborList& list);

// With the particles numbered in the grid's cell order, the largest j - i of
// any pair within two slices of the slowest axis (all but those across its
// periodic boundary, or a strip's edge): how far ahead of its row the force
// pass finds a particle's records.
std::int64_t forward_reach(const NeighborList& list, const CellGrid& grid);

// The window the force pass sums the loads in, kept in cache while each
// particle's load is written out once, whole, when its row is done (docs/
// design.md §10). With the particles in cell order, every pair that a block
// of `block` entries adds to lies within `slots` (a power of two) of the
// block's first row, but those that reach further than `reach` (across the
// periodic boundary of the slowest axis, or a strip's edge). Their far
// particles' loads wait apart until the window reaches them: a far pair's
// block starts a window or more before its far particle, and the blocks
// come in order, so every far pair has added to it before the window does.
// slots == 0: no window pays (a grid of few slices, or particles not in
// cell order), and the pass adds in place.
struct FarRead {
  std::int32_t entry = 0;  // a far pair's entry
  std::int32_t slot = 0;   // and its far particle
};
struct LoadWindow {
  std::int64_t slots = 0;
  std::int64_t span = 0;  // every pair but the far ones within this many slots from its block's first row on
  // The far particles, in slot order, then kFarEnd: the pass's cursors
  // stop at it without a count to test.
  std::vector<std::int32_t> far;
  // far_index[s]: where far particle s is in `far` (only those are set).
  std::vector<std::int32_t> far_index;
  // The far pairs in entry order, for the prefetch (their far particles
  // are not in the stream of slots a reach ahead of the rows), then one
  // whose entry is kFarEnd.
  std::vector<FarRead> far_reads;
  static constexpr std::int32_t kFarEnd = 0x7fffffff;
  [[nodiscard]] std::size_t far_particles() const { return far.empty() ? 0 : far.size() - 1; }
};
// Plans `w` in place: its buffers are reused from one rebuild to the next.
void plan_load_window(const NeighborList& list, std::int64_t n, std::int64_t block, std::int64_t reach,
                      LoadWindow& w);
LoadWindow load_window(const NeighborList& list, std::int64_t n, std::int64_t block, std::int64_t reach);

// Brute-force O(N^2) reference for tests.
std::vector<std::pair<std::int32_t, std::int32_t>> brute_force_pairs(const ParticleView& p,
                                                                     const Domain& d,
                                                                     double skin);

}  // namespace rdem
