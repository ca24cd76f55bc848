// Building the loose shear cell: square wall monolayers with fins, then a
// random sequential packing of intruders and bed particles between them.
#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "rdem/contact_law.hpp"
#include "rdem/error.hpp"
#include "rdem/shear_cell.hpp"

namespace rdem {
namespace {

// mt19937_64's output sequence is fixed by the standard; the conversion to a
// double is ours, so a seed gives the same packing with any library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

 private:
  std::mt19937_64 gen_;
};

// Hash grid of placed spheres for the overlap test of the packing.
class PlacementGrid {
 public:
  PlacementGrid(double cell, double lx, double lz) : cell_(cell), lx_(lx), lz_(lz) {
    nx_ = std::max(1, static_cast<int>(std::floor(lx / cell)));
    nz_ = std::max(1, static_cast<int>(std::floor(lz / cell)));
  }
  void add(const ParticleInit& p, std::size_t index) { cells_[key(p.x[0], p.x[1], p.x[2])].push_back(index); }
  bool overlaps(const std::vector<ParticleInit>& all, double x, double y, double z, double r) const {
    const int cx = cx_of(x), cy = cy_of(y), cz = cz_of(z);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(pack((cx + dx + nx_) % nx_, cy + dy, (cz + dz + nz_) % nz_));
          if (it == cells_.end()) continue;
          for (const std::size_t k : it->second) {
            const auto& q = all[k];
            double ddx = x - q.x[0];
            const double ddy = y - q.x[1];
            double ddz = z - q.x[2];
            ddx -= lx_ * std::rint(ddx / lx_);
            ddz -= lz_ * std::rint(ddz / lz_);
            const double s = r + q.radius;
            if (ddx * ddx + ddy * ddy + ddz * ddz < s * s) return true;
          }
        }
    return false;
  }

 private:
  int cx_of(double x) const { return std::clamp(static_cast<int>(std::floor(x / lx_ * nx_)), 0, nx_ - 1); }
  int cz_of(double z) const { return std::clamp(static_cast<int>(std::floor(z / lz_ * nz_)), 0, nz_ - 1); }
  int cy_of(double y) const { return static_cast<int>(std::floor(y / cell_)); }
  static long long pack(int cx, int cy, int cz) {
    return (static_cast<long long>(cy + (1 << 20)) << 40) | (static_cast<long long>(cz) << 20) | cx;
  }
  long long key(double x, double y, double z) const { return pack(cx_of(x), cy_of(y), cz_of(z)); }
  double cell_, lx_, lz_;
  int nx_, nz_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

double mean_cube(double r, double s) {
  // <r^3> for r uniform in [(1-s) r, (1+s) r]
  const double a = (1.0 - s) * r, b = (1.0 + s) * r;
  if (b - a <= 0.0) return r * r * r;
  return (b * b * b * b - a * a * a * a) / (4.0 * (b - a));
}

ParticleInit wall_sphere(double x, double y, double z, double r, const ShearCellSpec& s, Group g) {
  ParticleInit p;
  p.x = {x, y, z};
  p.radius = r;
  p.density = s.wall_density;
  p.material = s.wall_material;
  p.group = g;
  return p;
}

}  // namespace

int bed_count_for(double lx, double lz, double h, double mean_radius, double spread, double phi) {
  const double v = (4.0 / 3.0) * law::kPi * mean_cube(mean_radius, spread);
  return static_cast<int>(std::lround(phi * lx * lz * h / v));
}

std::vector<ParticleInit> build_loose_shear_cell(const ShearCellSpec& s) {
  if (!(s.lx > 0 && s.lz > 0 && s.mean_radius > 0 && s.wall_radius > 0 && s.bed_height > 0))
    throw Error("rdem: the shear cell needs positive box lengths, radii and bed height.");
  if (!(s.initial_packing_fraction > 0.0 && s.initial_packing_fraction < 0.35))
    throw Error("rdem: the loose packing fraction must lie in (0, 0.35) for random placement.");
  const double rw = s.wall_radius;
  const int nx = std::max(1, static_cast<int>(std::lround(s.lx / (2.0 * rw))));
  const int nz = std::max(1, static_cast<int>(std::lround(s.lz / (2.0 * rw))));
  const double sx = s.lx / nx, sz = s.lz / nz;
  // Fin columns: the lattice columns nearest to every fin_spacing in x.
  std::vector<int> fin_columns;
  if (s.fin_spacing > 0.0) {
    const int nf = std::max(1, static_cast<int>(std::lround(s.lx / s.fin_spacing)));
    for (int k = 0; k < nf; ++k) fin_columns.push_back(static_cast<int>(std::lround(k * nx / static_cast<double>(nf))) % nx);
  }
  const double y_b = 2.0 * rw;
  const double solid = (s.bed_count + s.intruder_count) * (4.0 / 3.0) * law::kPi *
                       mean_cube(s.mean_radius, s.radius_spread);
  const double h_loose = solid / (s.initial_packing_fraction * s.lx * s.lz);
  const double y_t = y_b + std::max(h_loose, s.bed_height);

  std::vector<ParticleInit> out;
  for (int pass = 0; pass < 2; ++pass) {
    const bool top = pass == 1;
    const Group g = top ? Group::top_wall : Group::frozen;
    const double y_layer = top ? y_t + rw : rw;
    const double y_fin = top ? y_t - rw : y_b + rw;
    for (int iz = 0; iz < nz; ++iz)
      for (int ix = 0; ix < nx; ++ix)
        out.push_back(wall_sphere((ix + 0.5) * sx, y_layer, (iz + 0.5) * sz, rw, s, g));
    for (const int ix : fin_columns)
      for (int iz = 0; iz < nz; ++iz)
        out.push_back(wall_sphere((ix + 0.5) * sx, y_fin, (iz + 0.5) * sz, rw, s, g));
  }

  Random rng(s.seed);
  const double rmax = std::max(rw, (1.0 + s.radius_spread) * s.mean_radius);
  PlacementGrid grid(2.0 * rmax, s.lx, s.lz);
  for (std::size_t k = 0; k < out.size(); ++k) grid.add(out[k], k);
  const double h_span = y_t - y_b;
  auto place = [&](bool intruder, double u_lo, double u_hi) {
    const double r = s.mean_radius * rng.uniform(1.0 - s.radius_spread, 1.0 + s.radius_spread);
    const double lo = std::max(y_b + r, y_b + u_lo * h_span);
    const double hi = std::min(y_t - r, y_b + u_hi * h_span);
    for (int attempt = 0; attempt < 200000; ++attempt) {
      const double x = rng.uniform(0.0, s.lx);
      const double z = rng.uniform(0.0, s.lz);
      const double y = rng.uniform(lo, hi);
      if (grid.overlaps(out, x, y, z, r)) continue;
      ParticleInit p;
      p.x = {x, y, z};
      p.radius = r;
      p.intruder = intruder;
      p.density = intruder ? s.intruder_density : s.bed_density;
      p.material = intruder ? s.intruder_material : s.bed_material;
      out.push_back(p);
      grid.add(out.back(), out.size() - 1);
      return;
    }
    throw Error("rdem: could not place a particle in the loose packing; lower "
                "initial_packing_fraction or enlarge the box.");
  };
  // Intruders in the upper fraction of the bed, at least the clearance below
  // the top wall, both measured as fractions of the compacted bed.
  const double u_hi = 1.0 - s.intruder_top_clearance / s.bed_height;
  const double u_lo = 1.0 - s.intruder_region_fraction;
  if (s.intruder_count > 0 && !(u_hi > u_lo))
    throw Error("rdem: the intruder region is empty: intruder_top_clearance leaves no room in the "
                "upper fraction of the bed.");
  for (int k = 0; k < s.intruder_count; ++k) place(true, u_lo, u_hi);
  for (int k = 0; k < s.bed_count; ++k) place(false, 0.0, 1.0);
  return out;
}

}  // namespace rdem
