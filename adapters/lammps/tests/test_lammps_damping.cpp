// The map from design §4's restitution to LAMMPS's Tsuji damping argument,
// and the single (E, nu) whose self-pair LAMMPS mixes into a pair's Y*, G*.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dembench/error.hpp"
#include "lammps_damping.hpp"

namespace dembench::lammps {
namespace {

TEST(LammpsDamping, TsujiPolynomialFallsMonotonicallyOnTheUnitInterval) {
  // The bisection in tsuji_input relies on it.
  for (int k = 0; k < 10000; ++k)
    EXPECT_GT(tsuji_alpha(k / 10000.0), tsuji_alpha((k + 1) / 10000.0)) << "at e_in = " << k / 10000.0;
}

// alpha sqrt(m* k_n) must be design §4's 2 sqrt(5/6) (-beta) sqrt(S_n m*)
// at every overlap: k_n = (4/3) Y* sqrt(R* delta), S_n = 2 Y* sqrt(R* delta).
TEST(LammpsDamping, DesignAlphaGivesDesignSection4sNormalDamping) {
  const double y = 3.2e8, r = 0.0025, m = 2.1e-3;
  for (double e : {0.2, 0.5, 0.9, 0.98}) {
    const double l = std::log(e), beta = l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
    for (double delta : {1e-7, 3e-6, 4e-5}) {
      const double a = std::sqrt(r * delta);
      const double design = 2.0 * std::sqrt(5.0 / 6.0) * -beta * std::sqrt(2.0 * y * a * m);
      const double lammps = design_alpha(e) * std::sqrt(m * 4.0 / 3.0 * y * a);
      EXPECT_NEAR(lammps / design, 1.0, 1e-14) << "e = " << e;
    }
  }
  EXPECT_EQ(design_alpha(1.0), 0.0);
}

TEST(LammpsDamping, InputSolvesTsujisPolynomialForTheDesignDamping) {
  for (double e : {0.2, 0.5, 0.8, 0.9, 0.95, 0.98, 0.99}) {
    const double in = tsuji_input(e);
    EXPECT_NEAR(tsuji_alpha(in), design_alpha(e), 1e-14) << "e = " << e;
    EXPECT_LT(in, e) << "Tsuji's fit damps less than design §4 at the same e";
  }
  // The value measured on LAMMPS before this map existed (an input of
  // 0.36665 rebounded at 0.5; 0.5 rebounded at 0.616).
  EXPECT_NEAR(tsuji_input(0.5), 0.36665, 1e-5);
}

TEST(LammpsDamping, RestitutionsTsujisRangeCannotReachAreRefused) {
  EXPECT_GT(min_restitution(), 0.1);
  EXPECT_LT(min_restitution(), 0.12);
  EXPECT_GT(max_restitution(), 0.999);
  EXPECT_LT(max_restitution(), 1.0);
  for (double e : {0.05, 0.9999, 0.0, -0.5, 1.0}) {
    try {
      (void)tsuji_input(e);
      ADD_FAILURE() << "e = " << e << " was accepted";
    } catch (const EngineError& err) {
      EXPECT_NE(std::string(err.what()).find("restitution"), std::string::npos) << err.what();
    }
  }
}

// LAMMPS mixes Y* = 1 / (2 (1 - nu^2) / E) and G* = 1 / (4 (2 - nu) (1 + nu) / E).
TEST(LammpsDamping, EquivalentMaterialMixesBackIntoThePairsModuli) {
  struct M {
    double e, nu;
  };
  const M steel{193e9 / 100, 0.29}, acetate{2.9e9 / 100, 0.43};
  auto y_eff = [](M a, M b) { return 1.0 / ((1 - a.nu * a.nu) / a.e + (1 - b.nu * b.nu) / b.e); };
  auto g_eff = [](M a, M b) {
    return 1.0 / (2 * (2 - a.nu) * (1 + a.nu) / a.e + 2 * (2 - b.nu) * (1 + b.nu) / b.e);
  };
  for (auto [a, b] : {std::pair{steel, steel}, std::pair{steel, acetate}, std::pair{acetate, acetate}}) {
    const EquivalentMaterial q = equivalent_material(y_eff(a, b), g_eff(a, b));
    const M self{q.youngs, q.poisson};
    EXPECT_NEAR(y_eff(self, self) / y_eff(a, b), 1.0, 1e-14);
    EXPECT_NEAR(g_eff(self, self) / g_eff(a, b), 1.0, 1e-14);
  }
  const EquivalentMaterial s = equivalent_material(y_eff(steel, steel), g_eff(steel, steel));
  EXPECT_NEAR(s.youngs / steel.e, 1.0, 1e-14);
  EXPECT_NEAR(s.poisson, steel.nu, 1e-14);
  EXPECT_THROW((void)equivalent_material(1.0, 0.5), EngineError);
  EXPECT_NEAR(tangential_damping_ratio(4.0, 1.0), 1.0, 1e-15);
}

}  // namespace
}  // namespace dembench::lammps
