#pragma once
// Exact volumes for the packing fraction: the box is periodic in x and z, so
// only the y extent of a slab cuts a sphere, and the cut volume is a
// difference of spherical-cap integrals.
#include <vector>

namespace dembench::validation {

// Volume of the sphere (centre height yc, radius r) lying in a <= y <= b.
double sphere_slab_volume(double yc, double r, double a, double b);

// Sum of sphere_slab_volume over spheres / (lx lz (b - a)).
double slab_packing_fraction(const std::vector<double>& y, const std::vector<double>& r,
                             double a, double b, double lx, double lz);

}  // namespace dembench::validation
