#include "lammps_damping.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dembench/error.hpp"

namespace dembench::lammps {
namespace {

// Halvings of [0, 1]: past the last bit of a double, whose spacing near 1
// (1.1e-16) a width test could never get under.
constexpr int kBisections = 80;

}  // namespace

double tsuji_alpha(double c) {
  // Horner form of LAMMPS's polynomial, same coefficients.
  return 1.2728 + c * (-4.2783 + c * (11.087 + c * (-22.348 + c * (27.467 + c * (-18.022 + c * 4.8218)))));
}

double design_alpha(double e) {
  if (e >= 1.0) return 0.0;
  const double l = std::log(e);
  const double beta = l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
  return -std::sqrt(5.0) * beta;
}

double min_restitution() {
  // design_alpha falls as e rises: bisect for design_alpha(e) = alpha(0).
  double lo = 1e-12, hi = 1.0;
  for (int k = 0; k < kBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (design_alpha(mid) > tsuji_alpha(0.0) ? lo : hi) = mid;
  }
  return hi;
}

double max_restitution() {
  double lo = 0.5, hi = 1.0;
  for (int k = 0; k < kBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (design_alpha(mid) > tsuji_alpha(1.0) ? lo : hi) = mid;
  }
  return lo;
}

double tsuji_input(double e) {
  const double target = design_alpha(e);
  if (!(e > 0.0) || e >= 1.0 || target > tsuji_alpha(0.0) || target < tsuji_alpha(1.0))
    throw EngineError(fmt::format(
        "The restitution e = {} cannot be run in LAMMPS: its Tsuji damping spans alpha from {:.4g} to {:.4g}, "
        "which covers design §4's damping for {:.4f} <= e <= {:.6f} (and e = 1, run undamped) only.",
        e, tsuji_alpha(1.0), tsuji_alpha(0.0), min_restitution(), max_restitution()));
  // alpha falls monotonically on [0, 1] (adapters/lammps/tests check it).
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < kBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_alpha(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double tangential_damping_ratio(double youngs_eff, double shear_eff) {
  return 2.0 * std::sqrt(shear_eff / youngs_eff);
}

EquivalentMaterial equivalent_material(double youngs_eff, double shear_eff) {
  const double r = shear_eff / youngs_eff;
  // r = (1 - nu) / (2 (2 - nu)) spans (1/6, 1/3) for -1 < nu < 1/2.
  if (!(r > 1.0 / 6.0) || !(r < 1.0 / 3.0))
    throw EngineError(fmt::format(
        "A contact pair has G*/Y* = {:.6g}, which no single Young's modulus and Poisson ratio give "
        "(LAMMPS's hertz/material needs 1/6 < G*/Y* < 1/3).",
        r));
  EquivalentMaterial m;
  m.poisson = (4.0 * r - 1.0) / (2.0 * r - 1.0);
  m.youngs = 2.0 * (1.0 - m.poisson * m.poisson) * youngs_eff;
  return m;
}

}  // namespace dembench::lammps
