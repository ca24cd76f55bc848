// Each piece of the contact law against its formula, written independently
// (special cases and inverse relations rather than the same expression).
#include <gtest/gtest.h>

#include <cmath>

#include "rdem/contact_law.hpp"

namespace rdem::law {
namespace {

TEST(ContactLaw, EffectiveModuliOfIdenticalMaterials) {
  const double e = 48e9, nu = 0.2;
  EXPECT_NEAR(effective_youngs(e, nu, e, nu), e / (2.0 * (1.0 - nu * nu)), 1e-6 * e);
  EXPECT_NEAR(effective_shear(e, nu, e, nu), e / (4.0 * (2.0 - nu) * (1.0 + nu)), 1e-6 * e);
}

TEST(ContactLaw, EffectiveModuliAreSymmetricHarmonicSums) {
  const double e1 = 48e9, n1 = 0.2, e2 = 20e9, n2 = 0.25;
  const double y = effective_youngs(e1, n1, e2, n2);
  EXPECT_DOUBLE_EQ(y, effective_youngs(e2, n2, e1, n1));
  // 1/Y* is the sum of each body's compliance.
  EXPECT_NEAR(1.0 / y, (1 - n1 * n1) / e1 + (1 - n2 * n2) / e2, 1e-15 / y);
  // G = E/(2(1+nu)) per body; the Mindlin compliance is (2-nu)/G_i summed.
  const double g1 = e1 / (2 * (1 + n1)), g2 = e2 / (2 * (1 + n2));
  EXPECT_NEAR(1.0 / effective_shear(e1, n1, e2, n2), (2 - n1) / g1 + (2 - n2) / g2, 1e-22);
}

TEST(ContactLaw, BetaInvertsToRestitution) {
  EXPECT_DOUBLE_EQ(damping_beta(1.0), 0.0);
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double b = damping_beta(e);
    EXPECT_LT(b, 0.0);
    // ln e = pi beta / sqrt(1 - beta^2)
    EXPECT_NEAR(std::exp(kPi * b / std::sqrt(1.0 - b * b)), e, 1e-12);
  }
}

TEST(ContactLaw, EffectiveRadiusAndMass) {
  EXPECT_DOUBLE_EQ(effective_radius(2.0, 2.0), 1.0);
  EXPECT_NEAR(1.0 / effective_radius(1.0, 3.0), 1.0 + 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(effective_mass(2.0, 6.0, false, false), 1.5, 1e-15);
  EXPECT_DOUBLE_EQ(effective_mass(2.0, 6.0, false, true), 2.0);
  EXPECT_DOUBLE_EQ(effective_mass(2.0, 6.0, true, false), 6.0);
  EXPECT_DOUBLE_EQ(contact_radius(1.0, 0.02), 0.99);
}

TEST(ContactLaw, InverseMassFormMatchesTheFrozenRule) {
  EXPECT_NEAR(effective_mass_from_inverse(1.0 / 2.0, 1.0 / 6.0), effective_mass(2.0, 6.0, false, false), 1e-15);
  EXPECT_DOUBLE_EQ(effective_mass_from_inverse(1.0 / 2.0, 0.0), effective_mass(2.0, 6.0, false, true));
}

TEST(ContactLaw, KernelCoefficientsGiveTheSameLaw) {
  const double y = 2.6e10, g = 1.1e10, r = 5e-3, m = 0.01, beta = damping_beta(0.7);
  const HertzCoefficients c = hertz_coefficients(y, g, beta);
  for (const double d : {1e-7, 1e-5, 3e-4})
    for (const double vn : {-2.0, 0.0, 0.5}) {
      const NormalForce a = hertz_normal(y, g, beta, r, m, d, vn);
      const NormalForce b = hertz_normal(c, r, m, d, vn);
      EXPECT_NEAR(b.fn, a.fn, 1e-13 * (std::fabs(a.fn) + a.kn * d));
      EXPECT_NEAR(b.kt, a.kt, 1e-13 * a.kt);
      EXPECT_NEAR(b.gamma_n, a.gamma_n, 1e-13 * a.gamma_n);
      EXPECT_NEAR(b.gamma_t, a.gamma_t, 1e-13 * a.gamma_t);
    }
}

TEST(ContactLaw, HertzNormalElasticPart) {
  const double y = 2.6e10, g = 1.1e10, r = 5e-3, m = 0.01, d = 1e-5;
  const auto f = hertz_normal(y, g, -0.2, r, m, d, 0.0);
  EXPECT_NEAR(f.fn, 4.0 / 3.0 * y * std::sqrt(r) * std::pow(d, 1.5), 1e-12 * f.fn);
  EXPECT_NEAR(f.kt, 8.0 * g * std::sqrt(r * d), 1e-12 * f.kt);
  // k_n is the secant stiffness: F/delta
  EXPECT_NEAR(f.kn, f.fn / d, 1e-12 * f.kn);
}

TEST(ContactLaw, HertzNormalDampingIsLinearInVelocity) {
  const double y = 2.6e10, g = 1.1e10, r = 5e-3, m = 0.01, d = 1e-5, beta = damping_beta(0.5);
  const auto f0 = hertz_normal(y, g, beta, r, m, d, 0.0);
  const auto f1 = hertz_normal(y, g, beta, r, m, d, -0.3);
  const double sn = 2.0 * y * std::sqrt(r * d);
  const double gn = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(beta) * std::sqrt(sn * m);
  EXPECT_NEAR(f1.fn - f0.fn, gn * 0.3, 1e-9 * gn);  // approaching adds repulsion
  const double st = 8.0 * g * std::sqrt(r * d);
  EXPECT_NEAR(f0.gamma_t, 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(beta) * std::sqrt(st * m),
              1e-9 * f0.gamma_t);
  // Receding fast enough, the force turns attractive (not clamped).
  EXPECT_LT(hertz_normal(y, g, beta, r, m, d, 10.0).fn, 0.0);
}

TEST(ContactLaw, TangentialSpringBelowTheCap) {
  double shear[3] = {0, 0, 0};
  const double n[3] = {0, 1, 0}, vt[3] = {0.2, 0, -0.1};
  double ft[3];
  const bool sliding = tangential_history(shear, n, vt, 1e-6, 1e6, 3.0, 0.5, 100.0, true, ft);
  EXPECT_FALSE(sliding);
  EXPECT_DOUBLE_EQ(shear[0], 0.2e-6);
  EXPECT_DOUBLE_EQ(shear[2], -0.1e-6);
  EXPECT_NEAR(ft[0], -1e6 * 0.2e-6 - 3.0 * 0.2, 1e-12);
  EXPECT_NEAR(ft[2], -1e6 * -0.1e-6 - 3.0 * -0.1, 1e-12);
}

TEST(ContactLaw, TangentialHistoryIsProjectedNotRescaled) {
  double shear[3] = {1e-6, 2e-6, 0.0};  // has a component along the new normal
  const double n[3] = {0, 1, 0}, vt[3] = {0, 0, 0};
  double ft[3];
  tangential_history(shear, n, vt, 1e-6, 1.0, 0.0, 1.0, 1.0, true, ft);
  EXPECT_DOUBLE_EQ(shear[0], 1e-6);
  EXPECT_DOUBLE_EQ(shear[1], 0.0);
}

TEST(ContactLaw, TangentialCapAtCoulomb) {
  double shear[3] = {1e-3, 0, 0};
  const double n[3] = {0, 0, 1}, vt[3] = {0.5, 0, 0};
  double ft[3];
  const double kt = 1e6, mu = 0.3, fn = -50.0;  // |F_n| enters the cap
  const bool sliding = tangential_history(shear, n, vt, 1e-6, kt, 7.0, mu, fn, true, ft);
  EXPECT_TRUE(sliding);
  EXPECT_NEAR(std::hypot(ft[0], ft[1], ft[2]), mu * 50.0, 1e-12);
  EXPECT_LT(ft[0], 0.0);
  // The spring is rescaled to sit exactly on the cap, and no damping is added.
  EXPECT_NEAR(kt * shear[0], mu * 50.0, 1e-9);
}

TEST(ContactLaw, ContactVelocityOfARotatingSphere) {
  // i at +x of j (n = +x), i spinning about z: its contact point at -c n
  // moves at w x (-c n) = -c w y.
  const double vr[3] = {0, 0, 0}, n[3] = {1, 0, 0}, wi[3] = {0, 0, 2.0}, wj[3] = {0, 0, 0};
  double vt[3], vn;
  contact_tangential_velocity(vr, n, wi, wj, 0.5, 0.5, vt, &vn);
  EXPECT_DOUBLE_EQ(vn, 0.0);
  EXPECT_DOUBLE_EQ(vt[0], 0.0);
  EXPECT_DOUBLE_EQ(vt[1], -1.0);
  EXPECT_DOUBLE_EQ(vt[2], 0.0);
  // Normal relative velocity is stripped from the tangential part.
  const double vr2[3] = {-3.0, 1.0, 0.0};
  contact_tangential_velocity(vr2, n, wj, wj, 0.5, 0.5, vt, &vn);
  EXPECT_DOUBLE_EQ(vn, -3.0);
  EXPECT_DOUBLE_EQ(vt[0], 0.0);
  EXPECT_DOUBLE_EQ(vt[1], 1.0);
}

TEST(ContactLaw, TorqueIsLeverArmCrossForce) {
  // Force +y applied at the contact point -c n (n = +x): r x F = -c f z.
  const double n[3] = {1, 0, 0}, ft[3] = {0, 4.0, 0};
  double t[3];
  contact_torque(0.5, n, ft, t);
  EXPECT_DOUBLE_EQ(t[2], -2.0);
  EXPECT_DOUBLE_EQ(t[0], 0.0);
}

}  // namespace
}  // namespace rdem::law
