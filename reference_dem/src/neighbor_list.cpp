#include "rdem/neighbor_list.hpp"

#include <algorithm>
#include <bit>
#include <array>
#include <cmath>
#include <numeric>

#include "record_simd.hpp"

namespace rdem {
namespace {

std::int32_t clamp_index(double v, std::int32_t n) {
  const auto k = static_cast<std::int32_t>(std::floor(v));
  return std::clamp(k, std::int32_t{0}, n - 1);
}

bool excluded(const ParticleView& p, std::int32_t i, std::int32_t j) {
  return p.group[i] != 0 && p.group[j] != 0;
}

// Coordinates through the view's stride.
struct At {
  const ParticleView& p;
  [[nodiscard]] double x(std::int32_t i) const { return p.x[static_cast<std::ptrdiff_t>(i) * p.stride]; }
  [[nodiscard]] double y(std::int32_t i) const { return p.y[static_cast<std::ptrdiff_t>(i) * p.stride]; }
  [[nodiscard]] double z(std::int32_t i) const { return p.z[static_cast<std::ptrdiff_t>(i) * p.stride]; }
  [[nodiscard]] double r(std::int32_t i) const { return p.radius[static_cast<std::ptrdiff_t>(i) * p.stride]; }
};

double distance2(const ParticleView& p, const Domain& d, std::int32_t i, std::int32_t j) {
  const At at{p};
  double dx = at.x(i) - at.x(j);
  const double dy = at.y(i) - at.y(j);
  double dz = at.z(i) - at.z(j);
  if (d.periodic_x) dx = minimum_image(dx, d.lx, 1.0 / d.lx);
  if (d.periodic_z) dz = minimum_image(dz, d.lz, 1.0 / d.lz);
  return dx * dx + dy * dy + dz * dz;
}

// The distinct cells next to k (and k) along one axis of n cells: with
// fewer than three a periodic axis would otherwise give the same cell twice.
int distinct_neighbours(std::int32_t k, std::int32_t n, bool periodic, std::int32_t* idx) {
  int m = 0;
  for (std::int32_t dk = -1; dk <= 1; ++dk) {
    std::int32_t v = k + dk;
    if (periodic) {
      v = (v + n) % n;
    } else if (v < 0 || v >= n) {
      continue;
    }
    bool seen = false;
    for (int q = 0; q < m; ++q) seen = seen || idx[q] == v;
    if (!seen) idx[m++] = v;
  }
  return m;
}

#if RDEM_RECORD_SIMD
// The candidate loop over a run of slots, four at a time, where the view is
// packed {x, y, z, r} records (the engine's PosRad): the same lanes, the
// same roundings (minimum image, FMA-contracted squared distance) and so
// the same list as the scalar loop; with the column runs, a rebuild at 1e4
// takes 23 % less (docs/design.md §10). Writes the entries in range from
// dst[count] on; returns the first j not tested.
std::int32_t candidate_fours(const ParticleView& p, const simd::BoxLanes& box, std::int32_t i, double skin,
                             std::int32_t j, std::int32_t end, NeighborEntry* dst, std::size_t& count) {
  using namespace simd;
  const double* rec = p.x;
  const __m256d xi = _mm256_set1_pd(rec[4 * std::ptrdiff_t{i}]), yi = _mm256_set1_pd(rec[4 * std::ptrdiff_t{i} + 1]);
  const __m256d zi = _mm256_set1_pd(rec[4 * std::ptrdiff_t{i} + 2]);
  const __m256d ri = _mm256_set1_pd(rec[4 * std::ptrdiff_t{i} + 3] + skin);
  const bool wall_i = p.group[i] != 0;
  for (; j + 4 <= end; j += 4) {
    __m256d r[4];
    for (int l = 0; l < 4; ++l) r[l] = _mm256_loadu_pd(rec + 4 * std::ptrdiff_t{j + l});
    transpose(r);
    const __m256d rsq = box.distance_squared(_mm256_sub_pd(xi, r[0]), _mm256_sub_pd(yi, r[1]), _mm256_sub_pd(zi, r[2]));
    unsigned bits = touching_lanes(rsq, _mm256_add_pd(ri, r[3]));
    if (wall_i)
      for (int l = 0; l < 4; ++l) bits &= ~(unsigned{p.group[j + l] != 0} << l);
    count += static_cast<std::size_t>(pack_entries(bits, i, j, dst + count));
  }
  return j;
}
#endif

}  // namespace

void CellGrid::assign(const ParticleView& p, const Domain& d, double cell_size) {
  px_ = d.periodic_x;
  pz_ = d.periodic_z;
  const At at{p};
  double lo[3] = {0, 0, 0};
  double hi[3] = {0, 0, 0};
  if (p.n > 0) {
    lo[0] = hi[0] = at.x(0);
    lo[1] = hi[1] = at.y(0);
    lo[2] = hi[2] = at.z(0);
  }
  for (std::int32_t i = 1; i < p.n; ++i) {
    lo[0] = std::min(lo[0], at.x(i));
    hi[0] = std::max(hi[0], at.x(i));
    lo[1] = std::min(lo[1], at.y(i));
    hi[1] = std::max(hi[1], at.y(i));
    lo[2] = std::min(lo[2], at.z(i));
    hi[2] = std::max(hi[2], at.z(i));
  }
  // A periodic axis is cut into whole cells of at least cell_size; positions
  // are wrapped by the caller, so [0, L) covers them.
  auto axis = [cell_size](bool periodic, double l, double a, double b, double& origin,
                          double& inv_w) {
    double extent = periodic ? l : std::max(b - a, cell_size);
    origin = periodic ? 0.0 : a;
    auto n = static_cast<std::int32_t>(std::floor(extent / cell_size));
    n = std::clamp(n, std::int32_t{1}, std::int32_t{1024});
    inv_w = n / extent;
    return n;
  };
  nx_ = axis(px_, d.lx, lo[0], hi[0], x_lo_, inv_wx_);
  ny_ = axis(false, 0.0, lo[1], hi[1], y_lo_, inv_wy_);
  nz_ = axis(pz_, d.lz, lo[2], hi[2], z_lo_, inv_wz_);
  choose_numbering();
  in_cell_order_ = false;
  cell_of_.resize(static_cast<std::size_t>(p.n));
  start_.assign(static_cast<std::size_t>(cell_count()) + 1, 0);
  for (std::int32_t i = 0; i < p.n; ++i) {
    const std::int32_t cx = clamp_index((at.x(i) - x_lo_) * inv_wx_, nx_);
    const std::int32_t cy = clamp_index((at.y(i) - y_lo_) * inv_wy_, ny_);
    const std::int32_t cz = clamp_index((at.z(i) - z_lo_) * inv_wz_, nz_);
    const std::int32_t c = cell_index({cx, cy, cz});
    cell_of_[static_cast<std::size_t>(i)] = c;
    ++start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  sorted_.resize(static_cast<std::size_t>(p.n));
  std::vector<std::int32_t>& fill = scratch_;
  fill.assign(start_.begin(), start_.end() - 1);
  for (std::int32_t i = 0; i < p.n; ++i) {
    sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of_[static_cast<std::size_t>(i)])]++)] = i;
  }
}

std::int64_t forward_reach(const NeighborList& list, const CellGrid& grid) {
  const std::vector<std::int32_t>& cell_of = grid.cell_of();
  const std::int64_t two_slices = 2 * std::int64_t{grid.slice_cells()};
  std::int64_t reach = 0;
  for (const NeighborEntry& e : list.entries) {
    // Pairs across the periodic boundary of the slowest axis are a whole
    // grid apart; prefetching that far ahead would evict what it fetched.
    const std::int64_t cells = std::int64_t{cell_of[static_cast<std::size_t>(e.j)]} -
                               cell_of[static_cast<std::size_t>(e.i)];
    if (cells <= two_slices) reach = std::max<std::int64_t>(reach, std::int64_t{e.j} - e.i);
  }
  return reach;
}

void CellGrid::follow_sort() {
  std::vector<std::int32_t>& cells = scratch_;
  cells.resize(cell_of_.size());
  for (std::size_t k = 0; k < cells.size(); ++k)
    cells[k] = cell_of_[static_cast<std::size_t>(sorted_[k])];
  cell_of_.swap(cells);
  std::iota(sorted_.begin(), sorted_.end(), 0);
  in_cell_order_ = true;
}

// With the particles in cell order, the cells from c on among its
// neighbours are a few runs of consecutive cells: along the fastest axis
// three neighbouring cells are one run. Where that axis does not wrap, each
// neighbouring column of the two slower axes gives one run directly. Listing
// all 27 cells and sorting them took a quarter of a rebuild at 9.4e4
// particles (docs/design.md §10). Runs are not merged: two runs that touch
// give the same slots, in the same order, as one.
void CellGrid::forward_runs(std::int32_t c, std::vector<std::int32_t>& cells,
                            std::vector<std::array<std::int32_t, 2>>& runs) const {
  if (!periodic(axis_of_rank_[2])) {
    column_runs(c, runs);
    return;
  }
  neighbours(c, cells);
  std::erase_if(cells, [c](std::int32_t nc) { return nc < c; });
  std::sort(cells.begin(), cells.end());
  runs.clear();
  for (std::size_t a = 0; a < cells.size();) {
    std::size_t b = a;
    while (b + 1 < cells.size() && cells[b + 1] == cells[b] + 1) ++b;
    runs.push_back({cells[a], cells[b]});
    a = b + 1;
  }
}

void CellGrid::column_runs(std::int32_t c, std::vector<std::array<std::int32_t, 2>>& runs) const {
  const std::array<std::int32_t, 3> at = cell_coordinates(c);
  std::int32_t slow[3], middle[3];
  const int ns = distinct_neighbours(at[axis_of_rank_[0]], extent_of_rank_[0], periodic(axis_of_rank_[0]), slow);
  const int nm = distinct_neighbours(at[axis_of_rank_[1]], extent_of_rank_[1], periodic(axis_of_rank_[1]), middle);
  const std::int32_t n = extent_of_rank_[2];
  const std::int32_t f = at[axis_of_rank_[2]];
  const std::int32_t f_lo = std::max(f - 1, 0), f_hi = std::min(f + 1, n - 1);
  runs.clear();
  for (int a = 0; a < ns; ++a)
    for (int b = 0; b < nm; ++b) {
      // A column behind c's ends before c; c's own starts at c.
      const std::int32_t column = column_start(slow[a], middle[b]);
      const std::int32_t lo = std::max(column + f_lo, c), hi = column + f_hi;
      if (lo <= hi) runs.push_back({lo, hi});
    }
  // At most nine, nearly in order: std::sort's set-up cost more than this.
  for (std::size_t k = 1; k < runs.size(); ++k)
    for (std::size_t q = k; q > 0 && runs[q][0] < runs[q - 1][0]; --q) std::swap(runs[q], runs[q - 1]);
}

bool CellGrid::periodic(int axis) const { return axis == 0 ? px_ : axis == 2 ? pz_ : false; }

void CellGrid::neighbours(std::int32_t c, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::array<std::int32_t, 3> at = cell_coordinates(c);
  const std::int32_t cx = at[0], cy = at[1], cz = at[2];
  std::int32_t ix[3], iy[3], iz[3];
  const int mx = distinct_neighbours(cx, nx_, px_, ix);
  const int my = distinct_neighbours(cy, ny_, false, iy);
  const int mz = distinct_neighbours(cz, nz_, pz_, iz);
  for (int a = 0; a < my; ++a)
    for (int b = 0; b < mz; ++b)
      for (int e = 0; e < mx; ++e) out.push_back(cell_index({ix[e], iy[a], iz[b]}));
}

void build_neighbor_list(const ParticleView& p, const Domain& d, const CellGrid& grid,
                         double skin, NeighborList& list) {
  const auto n = static_cast<std::size_t>(p.n);
  const At at{p};
  list.offset.assign(n + 1, 0);
  const double inv_lx = d.periodic_x ? 1.0 / d.lx : 0.0;  // 0: minimum image is a no-op
  const double inv_lz = d.periodic_z ? 1.0 / d.lz : 0.0;
  const auto& start = grid.start();
  const auto& sorted = grid.sorted();
  const auto& cell_of = grid.cell_of();
  std::int32_t max_occupancy = 0;
  for (std::size_t c = 0; c + 1 < start.size(); ++c) max_occupancy = std::max(max_occupancy, start[c + 1] - start[c]);
  // The candidate loop writes every candidate and advances only past pairs
  // that are in range, so it has no unpredictable branch; the list is kept
  // long enough for one particle's worth of candidates past the end.
  const std::size_t headroom = 27 * static_cast<std::size_t>(max_occupancy);
  auto& out = list.entries;
  if (out.size() < n * 4 + headroom) out.resize(n * 4 + headroom);
  std::size_t count = 0;
  std::vector<std::int32_t> cells;
  cells.reserve(27);
  std::vector<std::array<std::int32_t, 2>> runs;
  std::int32_t cached_cell = -1;
  const bool in_cell_order = grid.in_cell_order();
  [[maybe_unused]] const bool packed =
      p.stride == 4 && p.y == p.x + 1 && p.z == p.x + 2 && p.radius == p.x + 3;
#if RDEM_RECORD_SIMD
  const simd::BoxLanes box(d.lx, inv_lx, d.lz, inv_lz);
#endif
  for (std::int32_t i = 0; i < p.n; ++i) {
    const std::int32_t c = cell_of[static_cast<std::size_t>(i)];
    if (c != cached_cell) {
      if (in_cell_order) {
        grid.forward_runs(c, cells, runs);
        for (auto& [lo, hi] : runs) {  // cells to slots
          lo = start[static_cast<std::size_t>(lo)];
          hi = start[static_cast<std::size_t>(hi) + 1];
        }
      } else {
        grid.neighbours(c, cells);
      }
      cached_cell = c;
    }
    if (out.size() < count + headroom) out.resize(2 * (count + headroom));
    NeighborEntry* dst = out.data();
    const double xi = at.x(i), yi = at.y(i), zi = at.z(i), ri = at.r(i) + skin;
    const bool wall_i = p.group[i] != 0;
    // Each pair once: from the lower of the two cells, or within a cell
    // from the lower particle. The pair's row is i's, whichever index is lower.
    auto candidate = [&](std::int32_t j, bool keep_order) {
      double dx = xi - at.x(j);
      const double dy = yi - at.y(j);
      double dz = zi - at.z(j);
      dx = minimum_image(dx, d.lx, inv_lx);
      dz = minimum_image(dz, d.lz, inv_lz);
      const double cut = ri + at.r(j);
      const bool keep = (dx * dx + dy * dy + dz * dz < cut * cut) & keep_order & !(wall_i && p.group[j] != 0);
      NeighborEntry& en = dst[count];
      en.j = j;
      en.i = i;
      count += keep ? 1 : 0;
    };
    if (in_cell_order) {
      // The forward cells' particles are a few runs of slots, all past i.
      for (const auto& [lo, hi] : runs) {
        std::int32_t j = std::max(lo, i + 1);
#if RDEM_RECORD_SIMD
        if (packed) j = candidate_fours(p, box, i, skin, j, hi, dst, count);
#endif
        for (; j < hi; ++j) candidate(j, true);
      }
    } else {
      for (const std::int32_t nc : cells) {
        if (nc < c) continue;
        const std::int32_t b = start[static_cast<std::size_t>(nc)];
        const std::int32_t e = start[static_cast<std::size_t>(nc) + 1];
        for (std::int32_t k = b; k < e; ++k) {
          const std::int32_t j = sorted[static_cast<std::size_t>(k)];
          candidate(j, nc != c || j > i);
        }
      }
    }
    list.offset[static_cast<std::size_t>(i) + 1] = static_cast<std::int32_t>(count);
  }
  out.resize(count);
  // No pair is in contact yet, so no spring means anything: the caller
  // sizes them and carries the history over.
  list.touching.assign(count / 64 + 1, 0);
}

std::vector<std::pair<std::int32_t, std::int32_t>> brute_force_pairs(const ParticleView& p,
                                                                     const Domain& d,
                                                                     double skin) {
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (std::int32_t i = 0; i < p.n; ++i)
    for (std::int32_t j = i + 1; j < p.n; ++j) {
      if (excluded(p, i, j)) continue;
      const double cut = p.radius[i] + p.radius[j] + skin;
      if (distance2(p, d, i, j) < cut * cut) out.emplace_back(i, j);
    }
  return out;
}

}  // namespace rdem
