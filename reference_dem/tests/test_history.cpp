// Shear history: Coulomb saturation while sliding, and the history carried
// unchanged through neighbour rebuilds, reorderings and periodic crossings.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace rdem::test {
namespace {

constexpr double kR = 0.01, kRw = 0.1, kMu = 0.4;

struct Resting {
  Config cfg;
  std::vector<ParticleInit> p;
};

// A sphere resting under gravity on a large frozen sphere centred at x0.
Resting sphere_on_sphere(double x0, double vx, bool periodic,
                         ContactLaw law = ContactLaw::liggghts) {
  Resting s;
  s.cfg.law = law;
  Material m = glass();
  m.youngs = 1e8;
  m.friction = kMu;
  s.cfg.materials = {m};
  s.cfg.periodic_x = periodic;
  s.cfg.periodic_z = false;
  s.cfg.lx = 0.5;
  s.cfg.restitution = 0.5;
  s.cfg.gravity = Gravity{9.81, 9.81};
  s.cfg.skin = 0.1 * kR;
  const double mass = sphere_mass(kR, kGlassDensity);
  const double y_eff = law::effective_youngs(m.youngs, m.poisson, m.youngs, m.poisson);
  const double r_eff = kR * kRw / (kR + kRw);
  const double overlap = std::pow(mass * 9.81 / (4.0 / 3.0 * y_eff * std::sqrt(r_eff)), 2.0 / 3.0);
  s.cfg.dt = hertz_theory(mass, r_eff, y_eff, 0.1).t_c / 100.0;
  ParticleInit wall;
  wall.x = {x0, 0.0, 0.0};
  wall.radius = kRw;
  wall.density = kGlassDensity;
  wall.group = Group::frozen;
  ParticleInit ball;
  ball.x = {x0, kRw + kR - overlap, 0.0};
  ball.v = {vx, 0.0, 0.0};
  ball.radius = kR;
  ball.density = kGlassDensity;
  s.p = {ball, wall};
  return s;
}

TEST(ShearHistory, SlidingContactSaturatesAtCoulombThenRolls) {
  const double v0 = 0.3;
  Resting s = sphere_on_sphere(0.0, v0, false);
  s.cfg.skin = 0.5 * kR;
  // A wide frozen sphere approximates a plane over the short sliding path.
  s.p[1].radius = 50.0;
  const Material& m = s.cfg.materials[0];
  const double y_eff = law::effective_youngs(m.youngs, m.poisson, m.youngs, m.poisson);
  const double weight = sphere_mass(kR, kGlassDensity) * 9.81;
  s.p[0].x[1] = 50.0 + kR - std::pow(weight / (4.0 / 3.0 * y_eff * std::sqrt(kR * 50.0 / (kR + 50.0))), 2.0 / 3.0);
  Simulation sim(s.cfg, s.p);
  sim.setup();
  int sliding_steps = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step(true);
    ASSERT_EQ(sim.contacts().size(), 1u);
    const auto& c = sim.contacts()[0];
    const double fn = std::hypot(c.fn[0], c.fn[1], c.fn[2]);
    const double ft = std::hypot(c.ft[0], c.ft[1], c.ft[2]);
    ASSERT_LE(ft, kMu * fn * (1.0 + 1e-12));
    const auto v = sim.velocities()[0];
    const auto w = sim.angular_velocities()[0];
    if (v[0] + w[2] * kR > 0.05 * v0) {  // gross slip (not the elastic micro-slip after)
      EXPECT_NEAR(ft / (kMu * fn), 1.0, 1e-9) << "step " << k << " slip " << v[0] + w[2] * kR;
      ++sliding_steps;
    }
  }
  EXPECT_GT(sliding_steps, 100);
  // After sliding ends the sphere rolls at 5/7 of its initial speed.
  EXPECT_NEAR(sim.velocities()[0][0] / v0, 5.0 / 7.0, 0.01);
}

struct Final {
  std::array<double, 3> v, w, shear;
};

Final run_stuck(double x0, bool periodic, bool rebuild_every_step, int steps,
                ContactLaw law = ContactLaw::liggghts) {
  // A small push: the contact sticks and the tangential spring oscillates.
  Resting s = sphere_on_sphere(x0, -2e-4, periodic, law);
  Simulation sim(s.cfg, s.p);
  sim.setup();
  double max_shear = 0.0;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    if (rebuild_every_step) sim.rebuild();
    max_shear = std::max(max_shear, std::fabs(sim.shear_history(0, 1)[0]));
  }
  EXPECT_GT(max_shear, 0.0);
  return {sim.velocities()[0], sim.angular_velocities()[0], sim.shear_history(0, 1)};
}

void expect_same(const Final& a, const Final& b, double rel) {
  const double sv = std::fabs(a.v[0]) + 1e-12, sw = std::fabs(a.w[2]) + 1e-12,
               ss = std::fabs(a.shear[0]) + 1e-18;
  EXPECT_NEAR(a.v[0], b.v[0], rel * sv);
  EXPECT_NEAR(a.w[2], b.w[2], rel * sw);
  EXPECT_NEAR(a.shear[0], b.shear[0], rel * ss);
}

TEST(ShearHistory, SurvivesRebuildsAndReordering) {
  const Final plain = run_stuck(0.25, false, false, 3000);
  const Final rebuilt = run_stuck(0.25, false, true, 3000);
  EXPECT_NE(plain.shear[0], 0.0);
  expect_same(plain, rebuilt, 1e-12);
}

TEST(ShearHistory, SurvivesAPeriodicCrossing) {
  // The contact straddles x = 0 of the periodic box and the ball oscillates
  // across it; translated to the middle of the box nothing may change.
  const Final middle = run_stuck(0.25, true, true, 3000);
  const Final edge = run_stuck(0.0, true, true, 3000);
  EXPECT_NE(middle.shear[0], 0.0);
  expect_same(middle, edge, 1e-6);
}

// YADE's law keeps a force and the last normal instead of a displacement;
// both must cross rebuilds, reorderings and the periodic seam as unchanged.
TEST(ShearHistory, YadeLawHistorySurvivesRebuildsAndAPeriodicCrossing) {
  const Final plain = run_stuck(0.25, false, false, 3000, ContactLaw::yade);
  const Final rebuilt = run_stuck(0.25, false, true, 3000, ContactLaw::yade);
  EXPECT_NE(plain.shear[0], 0.0);
  expect_same(plain, rebuilt, 1e-12);
  const Final edge = run_stuck(0.0, true, true, 3000, ContactLaw::yade);
  expect_same(rebuilt, edge, 1e-6);
}

}  // namespace
}  // namespace rdem::test
