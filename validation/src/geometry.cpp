#include "dembench/validation/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dembench::validation {

double sphere_slab_volume(double yc, double r, double a, double b) {
  if (!(r > 0.0) || !(b > a)) return 0.0;
  const double u1 = std::clamp(a - yc, -r, r);
  const double u2 = std::clamp(b - yc, -r, r);
  if (u2 <= u1) return 0.0;
  // Integral of the cross-section pi (r^2 - u^2) from u1 to u2.
  const auto prim = [r](double u) { return r * r * u - u * u * u / 3.0; };
  return std::numbers::pi * (prim(u2) - prim(u1));
}

double slab_packing_fraction(const std::vector<double>& y, const std::vector<double>& r,
                             double a, double b, double lx, double lz) {
  double v = 0.0;
  const std::size_t n = std::min(y.size(), r.size());
  for (std::size_t i = 0; i < n; ++i) v += sphere_slab_volume(y[i], r[i], a, b);
  return v / (lx * lz * (b - a));
}

}  // namespace dembench::validation
