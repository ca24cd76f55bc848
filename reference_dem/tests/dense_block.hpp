#pragma once
// A dense, compressed block of spheres with random velocities in a box
// periodic in x and z, and the configuration the conservation tests step it
// under: contacts everywhere, rebuilds within a few hundred steps.
#include <cstdint>
#include <random>
#include <vector>

#include "rdem/contact_law.hpp"
#include "rdem/simulation.hpp"
#include "test_support.hpp"

namespace rdem::test {

inline constexpr double kLx = 0.06, kLz = 0.06;
inline constexpr double kE = 1e9;

// A compressed simple-cubic arrangement with random velocities; optional
// frozen layers below and above keep it dense.
inline std::vector<ParticleInit> dense_block(bool walls, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 6;
  const double a = kLx / n;  // spacing
  const double r = 0.51 * a; // 2 % diameter overlap on average
  std::vector<ParticleInit> out;
  for (int iy = 0; iy < n; ++iy)
    for (int iz = 0; iz < n; ++iz)
      for (int ix = 0; ix < n; ++ix) {
        ParticleInit p;
        p.x = {(ix + 0.5) * a + 0.01 * a * u(gen), (iy + 1.5) * a + 0.01 * a * u(gen),
               (iz + 0.5) * a + 0.01 * a * u(gen)};
        p.v = {u(gen), u(gen), u(gen)};
        p.w = {100.0 * u(gen), 100.0 * u(gen), 100.0 * u(gen)};
        p.radius = r * (1.0 + 0.01 * u(gen));
        p.density = 2500.0;
        out.push_back(p);
      }
  if (walls)
    for (const double y : {0.5 * a, (n + 1.5) * a})
      for (int iz = 0; iz < n; ++iz)
        for (int ix = 0; ix < n; ++ix) {
          ParticleInit p;
          p.x = {(ix + 0.5) * a, y, (iz + 0.5) * a};
          p.radius = 0.5 * a;
          p.density = 2500.0;
          p.group = Group::frozen;
          out.push_back(p);
        }
  return out;
}

inline Config periodic_config(double e, double mu, ContactLaw law = ContactLaw::liggghts) {
  Config c;
  c.law = law;
  c.lx = kLx;
  c.lz = kLz;
  Material m{kE, 0.3, mu};
  c.materials = {m};
  c.restitution = e;
  const double r = 0.005, mass = sphere_mass(r, 2500.0);
  c.dt = hertz_theory(0.5 * mass, 0.5 * r, law::effective_youngs(kE, 0.3, kE, 0.3), 2.0).t_c / 50.0;
  c.skin = 0.1 * r;
  return c;
}

}  // namespace rdem::test
