#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dembench/validation/geometry.hpp"

namespace dv = dembench::validation;
using std::numbers::pi;

// Brute force: over the slab part of the sphere's height, midpoint layers,
// each layer's cross-section counted on a fine square grid.
static double grid_volume(double yc, double r, double a, double b, int ny, int nxz) {
  const double lo = std::max(a, yc - r), hi = std::min(b, yc + r);
  if (hi <= lo) return 0.0;
  const double hy = (hi - lo) / ny, h = 2 * r / nxz;
  double v = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double u = lo + (j + 0.5) * hy - yc;
    long long inside = 0;
    for (int i = 0; i < nxz; ++i)
      for (int k = 0; k < nxz; ++k) {
        const double x = -r + (i + 0.5) * h, z = -r + (k + 0.5) * h;
        if (x * x + u * u + z * z <= r * r) ++inside;
      }
    v += static_cast<double>(inside) * h * h * hy;
  }
  return v;
}

TEST(Geometry, SlabVolumeMatchesBruteForce) {
  const double r = 1.3;
  const struct { double yc, a, b; } cases[] = {
      {0.0, -0.5, 0.7}, {0.0, 0.4, 5.0}, {2.0, 0.0, 1.5}, {0.0, -3.0, 3.0}, {0.0, 1.4, 3.0}};
  for (const auto& c : cases) {
    const double exact = dv::sphere_slab_volume(c.yc, r, c.a, c.b);
    const double brute = grid_volume(c.yc, r, c.a, c.b, 200, 300);
    EXPECT_NEAR(exact, brute, 1e-3 * (4.0 / 3.0) * pi * r * r * r) << c.yc << " " << c.a << " " << c.b;
  }
  EXPECT_NEAR(dv::sphere_slab_volume(0.0, r, -5, 5), 4.0 / 3.0 * pi * r * r * r, 1e-12);
  EXPECT_NEAR(dv::sphere_slab_volume(0.0, r, 0, 5), 2.0 / 3.0 * pi * r * r * r, 1e-12);
  EXPECT_EQ(dv::sphere_slab_volume(0.0, r, 2.0, 3.0), 0.0);
}

// Simple cubic: phi = pi/6 for any slab spanning whole lattice periods.
TEST(Geometry, SimpleCubicLattice) {
  const double a = 1.0;
  std::vector<double> y, r;
  const int n = 4;
  for (int i = 0; i < n; ++i)
    for (int j = -2; j < 12; ++j)
      for (int k = 0; k < n; ++k) {
        y.push_back(j * a);
        r.push_back(0.5 * a);
      }
  for (double offset : {0.0, 0.137, 0.5}) {
    EXPECT_NEAR(dv::slab_packing_fraction(y, r, offset + 1.0, offset + 6.0, n * a, n * a), pi / 6,
                1e-12);
  }
}

// FCC (conventional cube of side a, 4 spheres of radius a sqrt(2)/4): pi/(3 sqrt 2).
TEST(Geometry, FccLattice) {
  const double a = 1.0, r0 = a * std::sqrt(2.0) / 4.0;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<double> y, r;
  const int n = 3;
  for (int i = 0; i < n; ++i)
    for (int j = -2; j < 10; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& b : basis) {
          y.push_back((j + b[1]) * a);
          r.push_back(r0);
        }
  const double expected = pi / (3.0 * std::sqrt(2.0));
  EXPECT_NEAR(expected, 0.7405, 1e-4);
  EXPECT_NEAR(dv::slab_packing_fraction(y, r, 0.3, 4.3, n * a, n * a), expected, 1e-12);
  EXPECT_NEAR(dv::slab_packing_fraction(y, r, 1.0, 3.5, n * a, n * a), expected, 1e-12);
}
