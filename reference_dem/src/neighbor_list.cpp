#include "rdem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace rdem {
namespace {

std::int32_t clamp_index(double v, std::int32_t n) {
  const auto k = static_cast<std::int32_t>(std::floor(v));
  return std::clamp(k, std::int32_t{0}, n - 1);
}

bool excluded(const ParticleView& p, std::int32_t i, std::int32_t j) {
  return p.group[i] != 0 && p.group[j] != 0;
}

double distance2(const ParticleView& p, const Domain& d, std::int32_t i, std::int32_t j) {
  double dx = p.x[i] - p.x[j];
  const double dy = p.y[i] - p.y[j];
  double dz = p.z[i] - p.z[j];
  if (d.periodic_x) dx = minimum_image(dx, d.lx, 1.0 / d.lx);
  if (d.periodic_z) dz = minimum_image(dz, d.lz, 1.0 / d.lz);
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

void CellGrid::assign(const ParticleView& p, const Domain& d, double cell_size) {
  px_ = d.periodic_x;
  pz_ = d.periodic_z;
  double lo[3] = {0, 0, 0};
  double hi[3] = {0, 0, 0};
  if (p.n > 0) {
    lo[0] = hi[0] = p.x[0];
    lo[1] = hi[1] = p.y[0];
    lo[2] = hi[2] = p.z[0];
  }
  for (std::int32_t i = 1; i < p.n; ++i) {
    lo[0] = std::min(lo[0], p.x[i]);
    hi[0] = std::max(hi[0], p.x[i]);
    lo[1] = std::min(lo[1], p.y[i]);
    hi[1] = std::max(hi[1], p.y[i]);
    lo[2] = std::min(lo[2], p.z[i]);
    hi[2] = std::max(hi[2], p.z[i]);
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
  cell_of_.resize(static_cast<std::size_t>(p.n));
  start_.assign(static_cast<std::size_t>(cell_count()) + 1, 0);
  for (std::int32_t i = 0; i < p.n; ++i) {
    const std::int32_t cx = clamp_index((p.x[i] - x_lo_) * inv_wx_, nx_);
    const std::int32_t cy = clamp_index((p.y[i] - y_lo_) * inv_wy_, ny_);
    const std::int32_t cz = clamp_index((p.z[i] - z_lo_) * inv_wz_, nz_);
    // y slowest, then z, then x: rows of the bed stay together in memory.
    // (A Morton numbering measured no faster here, at 1e4 and 1e5.)
    const std::int32_t c = (cy * nz_ + cz) * nx_ + cx;
    cell_of_[static_cast<std::size_t>(i)] = c;
    ++start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  sorted_.resize(static_cast<std::size_t>(p.n));
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  for (std::int32_t i = 0; i < p.n; ++i) {
    sorted_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of_[static_cast<std::size_t>(i)])]++)] = i;
  }
}

void CellGrid::neighbours(std::int32_t c, std::vector<std::int32_t>& out) const {
  out.clear();
  const std::int32_t cx = c % nx_;
  const std::int32_t cz = (c / nx_) % nz_;
  const std::int32_t cy = c / (nx_ * nz_);
  // Distinct indices along each axis: with fewer than three cells a periodic
  // axis would otherwise visit the same cell twice.
  auto axis = [](std::int32_t k, std::int32_t n, bool periodic, std::int32_t* idx) {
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
  };
  std::int32_t ix[3], iy[3], iz[3];
  const int mx = axis(cx, nx_, px_, ix);
  const int my = axis(cy, ny_, false, iy);
  const int mz = axis(cz, nz_, pz_, iz);
  for (int a = 0; a < my; ++a)
    for (int b = 0; b < mz; ++b)
      for (int e = 0; e < mx; ++e) out.push_back((iy[a] * nz_ + iz[b]) * nx_ + ix[e]);
}

void build_neighbor_list(const ParticleView& p, const Domain& d, const CellGrid& grid,
                         double skin, NeighborList& list) {
  const auto n = static_cast<std::size_t>(p.n);
  list.offset.assign(n + 1, 0);
  list.entries.clear();
  list.entries.reserve(n * 8);
  const double inv_lx = 1.0 / d.lx;
  const double inv_lz = 1.0 / d.lz;
  const auto& start = grid.start();
  const auto& sorted = grid.sorted();
  const auto& cell_of = grid.cell_of();
  std::vector<std::int32_t> cells;
  cells.reserve(27);
  std::int32_t cached_cell = -1;
  for (std::int32_t i = 0; i < p.n; ++i) {
    const std::int32_t c = cell_of[static_cast<std::size_t>(i)];
    if (c != cached_cell) {
      grid.neighbours(c, cells);
      cached_cell = c;
    }
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i] + skin;
    const bool wall_i = p.group[i] != 0;
    // Each pair once: from the lower of the two cells, or within a cell
    // from the lower particle. The pair's row is i's, whichever index is lower.
    for (const std::int32_t nc : cells) {
      if (nc < c) continue;
      const std::int32_t b = start[static_cast<std::size_t>(nc)];
      const std::int32_t e = start[static_cast<std::size_t>(nc) + 1];
      for (std::int32_t k = b; k < e; ++k) {
        const std::int32_t j = sorted[static_cast<std::size_t>(k)];
        if (nc == c && j <= i) continue;
        if (wall_i && p.group[j] != 0) continue;
        double dx = xi - p.x[j];
        const double dy = yi - p.y[j];
        double dz = zi - p.z[j];
        if (d.periodic_x) dx = minimum_image(dx, d.lx, inv_lx);
        if (d.periodic_z) dz = minimum_image(dz, d.lz, inv_lz);
        const double cut = ri + p.radius[j];
        if (dx * dx + dy * dy + dz * dz < cut * cut) {
          NeighborEntry en;
          en.j = j;
          list.entries.push_back(en);
        }
      }
    }
    list.offset[static_cast<std::size_t>(i) + 1] = static_cast<std::int32_t>(list.entries.size());
  }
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
