// Each piece of YADE's law (rdem/contact_law_yade.hpp) against its formula,
// and its coefficients against the numbers the installed YADE 2023.02a
// reports for a pair of dissimilar spheres (MindlinPhys.kno, kso, betan).
#include <gtest/gtest.h>

#include <cmath>

#include "rdem/contact_law.hpp"
#include "rdem/contact_law_yade.hpp"

namespace rdem::yade_law {
namespace {

// Thornton et al. (2013) Eq. (B7) summed term by term, then (B6).
double thornton_by_powers(double e) {
  const double h[10] = {-6.918798, -16.41105, 146.8049,  -796.4559, 2928.711,
                        -7206.864, 11494.29,  -11342.18, 6276.757,  -1489.915};
  double alpha = 0.0;
  for (int k = 0; k < 10; ++k) alpha += h[k] * std::pow(e, k + 1);
  return std::sqrt(1.0 / (1.0 - std::pow(1.0 + e, 2) * std::exp(alpha)) - 1.0);
}

TEST(YadeLaw, ThorntonRatioIsEqB6OfEqB7) {
  EXPECT_DOUBLE_EQ(thornton_damping_ratio(1.0), 0.0);
  for (double e : {0.3, 0.5, 0.7, 0.9, 0.99})
    EXPECT_NEAR(thornton_damping_ratio(e), thornton_by_powers(e), 1e-12 * thornton_by_powers(e)) << e;
  // The value the installed YADE gives MindlinPhys.betan for en = 0.9.
  EXPECT_NEAR(thornton_damping_ratio(0.9), 0.031306565990159074, 1e-15);
  // Less damping for a higher restitution.
  EXPECT_GT(thornton_damping_ratio(0.5), thornton_damping_ratio(0.7));
}

TEST(YadeLaw, CoefficientsAreThoseOfTheInstalledYade) {
  // FrictMat(young=3e9, poisson=0.35) r = 1 mm against (2e11, 0.29) r = 1.5 mm;
  // YADE 2023.02a: kno = 109936442.05375679, kso = 130027543.32952742.
  const double ea = 3e9, na = 0.35, eb = 2e11, nb = 0.29, ra = 0.001, rb = 0.0015;
  const double y = law::effective_youngs(ea, na, eb, nb), g = law::effective_shear(ea, na, eb, nb);
  const law::HertzCoefficients c = coefficients(y, g, 0.9);
  const double sqrt_r = std::sqrt(law::effective_radius(ra, rb));
  EXPECT_NEAR(c.kn * sqrt_r, 109936442.05375679, 1e-13 * 1.1e8);
  EXPECT_NEAR(c.kt * sqrt_r, 130027543.32952742, 1e-13 * 1.3e8);
  EXPECT_DOUBLE_EQ(c.damp_n, thornton_damping_ratio(0.9));
  EXPECT_DOUBLE_EQ(c.ratio_t, c.damp_n);
}

TEST(YadeLaw, TangentialVelocityScalesTheTranslationAndUsesFullRadii) {
  // Spin only: the surfaces move at r w x n, whatever the overlap.
  const double n[3] = {1, 0, 0}, still[3] = {0, 0, 0}, wi[3] = {0, 0, 2.0}, wj[3] = {0, 0, 3.0};
  double vt[3];
  tangential_velocity(still, n, wi, wj, 0.01, 0.02, 1e-4, vt);
  EXPECT_DOUBLE_EQ(vt[1], -(0.01 * 2.0 + 0.02 * 3.0));  // -(r_i w_i + r_j w_j) x n, y part
  EXPECT_DOUBLE_EQ(vt[0], 0.0);
  // Translation only: the tangential part of v_r, times (r_i + r_j)/(r_i + r_j - delta).
  const double vr[3] = {-1.0, 0.5, 0.25}, overlap = 3e-4;
  const double alpha = 0.03 / (0.03 - overlap);
  tangential_velocity(vr, n, still, still, 0.01, 0.02, overlap, vt);
  EXPECT_DOUBLE_EQ(vt[0], 0.0);
  EXPECT_NEAR(vt[1], alpha * 0.5, 1e-15);
  EXPECT_NEAR(vt[2], alpha * 0.25, 1e-15);
  EXPECT_GT(vt[1], 0.5);
}

TEST(YadeLaw, NormalForceIsHertzWithCriticalFractionDampingClampedAtZero) {
  const law::HertzCoefficients c = coefficients(2e9, 8e8, 0.7);
  const double reff = 0.005, meff = 0.01, overlap = 1e-5;
  const double kno = c.kn * std::sqrt(reff);
  const double kn_tangent = 1.5 * kno * std::sqrt(overlap);
  const double cn = 2.0 * c.damp_n * std::sqrt(meff * kn_tangent);
  // Separating at v_clamp, the viscous term equals the elastic one.
  const double v_clamp = kno * std::pow(overlap, 1.5) / cn;
  for (double vn : {-1.0, 0.0, 0.5 * v_clamp}) {
    const NormalForce f = normal(c, reff, meff, overlap, vn);
    const double expected = kno * std::pow(overlap, 1.5) - cn * vn;
    EXPECT_NEAR(f.fn, expected, 1e-12 * std::fabs(expected)) << vn;
    EXPECT_FALSE(f.clamped);
    EXPECT_NEAR(f.ks, c.kt * std::sqrt(reff * overlap), 1e-12 * f.ks);
    EXPECT_NEAR(f.cs, 2.0 * c.ratio_t * std::sqrt(meff * f.ks), 1e-12 * f.cs);
  }
  // Separating faster, the sum would attract: it is zero instead.
  const NormalForce f = normal(c, reff, meff, overlap, 2.0 * v_clamp);
  EXPECT_EQ(f.fn, 0.0);
  EXPECT_TRUE(f.clamped);
}

TEST(YadeLaw, ShearForceTurnsWithTheTwistAboutTheNormal) {
  // n fixed along z, both spheres spinning at w about z: half a step of
  // (w_i + w_j), i.e. w dt, turns F about n (to first order).
  const double n[3] = {0, 0, 1}, w[3] = {0, 0, 50.0}, dt = 1e-4;
  double f[3] = {1.0, 0.0, 0.0};
  rotate_shear_force(f, n, n, w, w, dt);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[1], w[2] * dt);
  EXPECT_DOUBLE_EQ(f[2], 0.0);
}

TEST(YadeLaw, ShearForceFollowsATiltedContactPlaneToFirstOrder) {
  const double th = 1e-3, no_spin[3] = {0, 0, 0};
  const double n_old[3] = {0, 0, 1}, n[3] = {std::sin(th), 0, std::cos(th)};
  double f[3] = {2.0, 0.0, 0.0};
  rotate_shear_force(f, n_old, n, no_spin, no_spin, 1e-4);
  // F -= F x (n_old x n) = (2, 0, -2 sin th): in the new plane up to O(th^2).
  EXPECT_DOUBLE_EQ(f[0], 2.0);
  EXPECT_DOUBLE_EQ(f[2], -2.0 * std::sin(th));
  EXPECT_LT(std::fabs(f[0] * n[0] + f[2] * n[2]), 2.0 * th * th);
  // A fresh contact (F = 0) stays at zero whatever n_old holds.
  double zero[3] = {0, 0, 0};
  rotate_shear_force(zero, n_old, n, no_spin, no_spin, 1e-4);
  EXPECT_EQ(zero[0], 0.0);
  EXPECT_EQ(zero[2], 0.0);
}

TEST(YadeLaw, TangentialSticksWithDampingAndSlidesAtCoulomb) {
  const double vt[3] = {0.1, -0.2, 0.0}, dt = 1e-5, ks = 1e6, cs = 3.0, mu = 0.3;
  double f[3] = {0, 0, 0}, ft[3];
  EXPECT_FALSE(tangential(f, vt, dt, ks, cs, mu, 100.0, ft));
  for (int q = 0; q < 3; ++q) {
    EXPECT_DOUBLE_EQ(f[q], -ks * vt[q] * dt);
    EXPECT_DOUBLE_EQ(ft[q], f[q] - cs * vt[q]);
  }
  // A small normal force: the elastic force is cut to mu F_n, along itself,
  // and no damping is added.
  double g[3] = {0, 0, 0};
  EXPECT_TRUE(tangential(g, vt, dt, ks, cs, mu, 1.0, ft));
  EXPECT_NEAR(std::hypot(ft[0], ft[1], ft[2]), mu * 1.0, 1e-15);
  EXPECT_NEAR(ft[0] / ft[1], vt[0] / vt[1], 1e-12);
  for (int q = 0; q < 3; ++q) EXPECT_DOUBLE_EQ(g[q], ft[q]);
  // With the normal force clamped to zero the elastic force is cut to zero.
  double h[3] = {5.0, 0.0, 0.0};
  EXPECT_TRUE(tangential(h, vt, dt, ks, cs, mu, 0.0, ft));
  EXPECT_EQ(h[0], 0.0);
  EXPECT_EQ(ft[0], 0.0);
}

}  // namespace
}  // namespace rdem::yade_law
