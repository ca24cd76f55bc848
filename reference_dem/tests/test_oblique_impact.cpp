// Oblique impact on a fixed wall particle (Chung & Ooi test 6 style): in the
// gross-sliding regime, rigid-body theory with Coulomb friction predicts the
// tangential restitution and the rebound spin.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace rdem::test {
namespace {

struct Oblique {
  double et, spin_r, vn_ratio, abs_impulse;  // abs_impulse = integral of |F_n| dt
};

Oblique oblique_impact(double e, double mu, double vn, double tan_theta) {
  const double r = 0.01, rw = 10.0;
  Material m = glass();
  m.friction = mu;
  const double vt = vn * tan_theta;
  std::vector<Body> b{
      {r, kGlassDensity, 0, {0.0, rw + r + 1e-7, 0.0}, {vt, -vn, 0.0}},
      {rw, kGlassDensity, 0, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, Group::frozen}};
  const double m0 = sphere_mass(r, kGlassDensity);
  const double y = law::effective_youngs(m.youngs, m.poisson, m.youngs, m.poisson);
  const double dt = hertz_theory(m0, r * rw / (r + rw), y, vn).t_c / 2000.0;
  Simulation sim = make_sim(b, {m}, e, dt, 0.2 * r);
  sim.setup();
  double impulse = 0.0;
  bool touched = false;
  for (int k = 0; k < 40000; ++k) {
    sim.step(true);
    if (sim.contacts().empty()) {
      if (touched) break;
      continue;
    }
    touched = true;
    const auto& f = sim.contacts()[0].fn;
    impulse += std::hypot(f[0], f[1], f[2]) * dt;
  }
  const auto v = sim.velocities()[0];
  const auto w = sim.angular_velocities()[0];
  return {v[0] / vt, w[2] * r, v[1] / vn, impulse / m0};
}

TEST(ObliqueImpact, SlidingRegimeFollowsRigidBodyTheory) {
  // Rigid-body theory needs the friction impulse mu (1+e) m v_n, which the
  // law gives exactly at e = 1; below, the attractive end of the normal force
  // adds mu |F_n| friction (checked through the measured |F_n| impulse).
  const double mu = 0.3, vn = 3.0;
  for (const double e : {1.0, 0.9, 0.5}) {
    const double threshold = 3.5 * mu * (1.0 + e);  // gross sliding above this tan(theta)
    for (const double factor : {1.5, 2.5, 4.0}) {
      const double tan_theta = factor * threshold;
      const Oblique o = oblique_impact(e, mu, vn, tan_theta);
      EXPECT_NEAR(o.vn_ratio, e, 0.005 * e);
      if (e == 1.0) {
        // Without tangential damping the friction impulse is mu times the
        // |F_n| impulse exactly; the lever arm R - delta/2 costs ~0.3 % spin.
        EXPECT_NEAR(o.et, 1.0 - mu * o.abs_impulse / (vn * tan_theta), 1e-4);
        EXPECT_NEAR(o.spin_r / (-2.5 * mu * o.abs_impulse), 1.0, 5e-3);
      }
      if (e > 0.85) {
        const double et_theory = 1.0 - mu * (1.0 + e) / tan_theta;
        const double spin_theory = -2.5 * mu * (1.0 + e) * vn;
        const double tol = e == 1.0 ? 0.005 : 0.03;
        EXPECT_NEAR(o.et / et_theory, 1.0, tol) << "e = " << e << ", tan(theta) = " << tan_theta;
        EXPECT_NEAR(o.spin_r / spin_theory, 1.0, tol) << "e = " << e << ", tan(theta) = " << tan_theta;
      }
    }
  }
}

}  // namespace
}  // namespace rdem::test
