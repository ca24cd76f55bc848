// Head-on binary impacts against Hertz theory (design §9) and the nominal
// restitution, for identical and dissimilar spheres.
#include <gtest/gtest.h>

#include <cmath>

#include "rdem/contact_law.hpp"
#include "test_support.hpp"

namespace rdem::test {
namespace {

struct Pair {
  double r0, rho0, r1, rho1;
  int mat1;
};

// Head-on impact along x at relative speed v; returns the record and the
// pair's m*, R*, Y*.
struct Outcome {
  ImpactRecord rec;
  double m_eff, r_eff, y_eff, v;
};

Outcome impact(const Pair& p, double e, double v, double dt_over_tc) {
  const std::vector<Material> mats{glass(), limestone()};
  const double m0 = sphere_mass(p.r0, p.rho0), m1 = sphere_mass(p.r1, p.rho1);
  Outcome o;
  o.m_eff = m0 * m1 / (m0 + m1);
  o.r_eff = p.r0 * p.r1 / (p.r0 + p.r1);
  o.y_eff = law::effective_youngs(mats[0].youngs, mats[0].poisson, mats[static_cast<std::size_t>(p.mat1)].youngs,
                                  mats[static_cast<std::size_t>(p.mat1)].poisson);
  o.v = v;
  const double tc = hertz_theory(o.m_eff, o.r_eff, o.y_eff, v).t_c;
  const double gap = 1e-6;
  // Momentum-free frame: velocities split so the centre of mass rests.
  std::vector<Body> b{
      {p.r0, p.rho0, 0, {0.0, 0.0, 0.0}, {v * m1 / (m0 + m1), 0.0, 0.0}},
      {p.r1, p.rho1, p.mat1, {p.r0 + p.r1 + gap, 0.0, 0.0}, {-v * m0 / (m0 + m1), 0.0, 0.0}}};
  Simulation sim = make_sim(b, mats, e, tc * dt_over_tc, 0.2 * std::min(p.r0, p.r1));
  o.rec = run_impact(sim, static_cast<long long>(20.0 / dt_over_tc + gap / v / (tc * dt_over_tc)));
  return o;
}

// Independent reference: RK4 integration of m* d'' = -(k_n d + g_n d') with
// the same law, on a far finer step than the engine.
struct OdeResult {
  double t_c, e;
};
OdeResult integrate_normal_ode(double m, double r, double y, double e, double v) {
  const double beta = law::damping_beta(e);
  auto accel = [&](double d, double dd) {
    if (d <= 0.0) return 0.0;
    const double s = std::sqrt(r * d);
    const double gn = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * y * s * m);
    return -((4.0 / 3.0) * y * s * d + gn * dd) / m;
  };
  const double h = hertz_theory(m, r, y, v).t_c * 1e-5;
  double d = 0.0, dd = v, t = 0.0;
  do {
    const double k1d = dd, k1v = accel(d, dd);
    const double k2d = dd + 0.5 * h * k1v, k2v = accel(d + 0.5 * h * k1d, dd + 0.5 * h * k1v);
    const double k3d = dd + 0.5 * h * k2v, k3v = accel(d + 0.5 * h * k2d, dd + 0.5 * h * k2v);
    const double k4d = dd + h * k3v, k4v = accel(d + h * k3d, dd + h * k3v);
    d += h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
    dd += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
  } while (d > 0.0);
  return {t, -dd / v};
}

const Pair kIdentical{0.01, kGlassDensity, 0.01, kGlassDensity, 0};
const Pair kDissimilar{0.01, kGlassDensity, 0.006, kLimestoneDensity, 1};

TEST(HeadOnImpact, ElasticMatchesHertzTheory) {
  for (const Pair& p : {kIdentical, kDissimilar}) {
    const Outcome o = impact(p, 1.0, 20.0, 1e-3);
    const Hertz h = hertz_theory(o.m_eff, o.r_eff, o.y_eff, o.v);
    EXPECT_NEAR(o.rec.contact_time / h.t_c, 1.0, 0.01);
    EXPECT_NEAR(o.rec.max_overlap / h.delta_max, 1.0, 0.01);
    EXPECT_NEAR(o.rec.max_force / h.f_max, 1.0, 0.01);
    const double rebound = o.rec.v1_after[0] - o.rec.v0_after[0];
    EXPECT_NEAR(rebound / o.v, 1.0, 1e-4);
  }
}

TEST(HeadOnImpact, RestitutionEqualsNominal) {
  for (const Pair& p : {kIdentical, kDissimilar})
    for (const double e : {0.3, 0.5, 0.7, 0.9}) {
      const Outcome o = impact(p, e, 5.0, 2e-3);
      const double measured = (o.rec.v1_after[0] - o.rec.v0_after[0]) / o.v;
      EXPECT_NEAR(measured / e, 1.0, 0.005) << "e = " << e;
    }
}

TEST(HeadOnImpact, ContactTimeWithAttractiveTail) {
  // Expected ratios to Hertz: about 1.09 at e = 0.5 and 1.011 at e = 0.9,
  // because the normal force may turn attractive before the overlap ends.
  const struct {
    double e, ratio;
  } cases[] = {{0.5, 1.09}, {0.9, 1.011}};
  for (const auto& c : cases) {
    const Outcome o = impact(kIdentical, c.e, 5.0, 1e-3);
    const Hertz h = hertz_theory(o.m_eff, o.r_eff, o.y_eff, o.v);
    const OdeResult ode = integrate_normal_ode(o.m_eff, o.r_eff, o.y_eff, c.e, o.v);
    EXPECT_NEAR(o.rec.contact_time / ode.t_c, 1.0, 0.003) << "e = " << c.e;
    EXPECT_NEAR(ode.e / c.e, 1.0, 0.005);
    EXPECT_NEAR(o.rec.contact_time / h.t_c, c.ratio, 0.01) << "e = " << c.e;
  }
}

}  // namespace
}  // namespace rdem::test
