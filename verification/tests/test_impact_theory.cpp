// The theory and measurement of one impact, against independent results:
// Hertz's energy balance, the sliding threshold tan(theta) = (7/2) mu (1+e),
// momentum conservation, and a synthetic trajectory with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unistd.h>

#include "dembench/error.hpp"

#include "dembench/verification/impact.hpp"
#include "dembench/verification/suite.hpp"

namespace fs = std::filesystem;
using namespace dembench;
using namespace dembench::verification;

namespace {
const fs::path kSource = DEMBENCH_SOURCE_DIR;

Case job_of(const std::string& file, std::size_t index) {
  const auto suite = load_suite(kSource / "verification/criteria.toml", kSource);
  for (const auto& t : suite.tests)
    for (const auto& f : t.files)
      if (f.filename() == file) {
        TestSpec one = t;
        one.files = {f};
        return expand_jobs(one).at(index).spec;
      }
  throw std::runtime_error("no such file in the suite: " + file);
}
}  // namespace

TEST(ImpactTheory, HertzMaximumOverlapStoresTheKineticEnergy) {
  const auto c = load_case(kSource / "cases/verification/test1_glass.toml");
  const auto t = impact_theory(c);
  // Work of F = (4/3) Y* sqrt(R*) d^1.5 up to delta_max equals (1/2) m* v^2.
  const double work = 0.4 * 4.0 / 3.0 * t.y_eff * std::sqrt(t.r_eff) * std::pow(t.delta_max, 2.5);
  EXPECT_NEAR(work, 0.5 * t.m_eff * t.v_n0 * t.v_n0, 1e-9 * work);
  EXPECT_DOUBLE_EQ(t.v_n0, 20.0);
  EXPECT_DOUBLE_EQ(t.r_eff, 0.005);
  // Glass-glass: Y* = E / (2 (1 - nu^2)).
  EXPECT_NEAR(t.y_eff, 48e9 / (2 * (1 - 0.04)), 1.0);
}

TEST(ImpactTheory, SlidingThresholdIsSevenHalvesMuOnePlusE) {
  const auto suite = load_suite(kSource / "verification/criteria.toml", kSource);
  const auto jobs = expand_jobs(suite.tests.at(3));  // test 4, angle sweep
  ASSERT_EQ(jobs.size(), 5u);
  for (const auto& j : jobs) {
    const auto t = impact_theory(j.spec);
    const double tan_theta = t.slip0 / t.v_n0;
    // The wall's finite mass shifts the threshold by m/m_wall only.
    EXPECT_NEAR(t.sliding_ratio, tan_theta / (3.5 * 0.092 * 1.98), 1e-6) << j.name;
  }
}

TEST(ImpactTheory, SlidingImpulseConservesMomentumAndAngularMomentumAboutContact) {
  const auto c = job_of("test8_unequal_spheres.toml", 3);
  const auto t = impact_theory(c);
  ASSERT_GT(t.sliding_ratio, 1.0);
  // Linear momentum along y.
  EXPECT_NEAR(t.m_a * t.v_ay + t.m_b * t.v_by, t.m_a * c.collision.a.velocity.y() + t.m_b * c.collision.b.velocity.y(),
              1e-12 * t.m_a);
  // Angular momentum of a about its contact point: I w + m R v_y is unchanged
  // (the impulse acts at that point), with R v_y of sign set by the geometry.
  const double before = t.i_a * c.collision.a.angular_velocity.z() - t.m_a * t.r_a * c.collision.a.velocity.y();
  const double after = t.i_a * t.w_az - t.m_a * t.r_a * t.v_ay;
  EXPECT_NEAR(after, before, 1e-12 * std::abs(before) + 1e-15);
  // Slip falls by exactly (7/2) mu (1 + e) v_n.
  EXPECT_NEAR(t.slip0 - t.slip_after, 3.5 * t.maw_scale, 1e-12);
}

TEST(ImpactMeasurement, ReadsASyntheticImpact) {
  // Two unit-mass bodies: overlap d(t) = A sin(pi (t - t0) / T) inside the
  // contact, with a tangential kick afterwards; the measurement must return T,
  // A and the final velocities.
  Trajectory tr;
  tr.particles.id = {0, 1};
  tr.particles.radius = {0.01, 0.02};
  tr.particles.density = {1000, 1000};
  tr.particles.kind = {ParticleKind::bed, ParticleKind::bed};
  tr.particles.material = {0, 0};
  tr.particles.material_names = {"m"};
  const double a = 1e-4, t_c = 1e-3, t0 = 2e-4, dt = 7e-6;
  const double slope = a * std::numbers::pi / t_c;  // velocity continuous at contact, as in a real impact
  for (int i = 0; i * dt < 2e-3; ++i) {
    const double time = i * dt;
    const double tau = time - t0;
    const double d = tau > 0 && tau < t_c ? a * std::sin(std::numbers::pi * tau / t_c) : (tau <= 0 ? tau * slope : -(tau - t_c) * slope);
    Frame f;
    f.time = time;
    f.position = {Vec3::Zero(), Vec3(0.03 - d, 0, 0)};
    const bool after = tau >= t_c;
    f.velocity = {Vec3(after ? -0.05 : 0.1, after ? 0.02 : 0.0, 0), Vec3::Zero()};
    f.angular_velocity = {Vec3(0, 0, after ? 3.0 : 0.0), Vec3::Zero()};
    tr.frames.push_back(f);
    ContactList cl;
    if (d > 0) {
      cl.pair = {{0, 1}};
      cl.overlap = {d};
      cl.force_normal = {Vec3(-d * 1e6, 0, 0)};
      cl.force_tangential = {Vec3::Zero()};
    }
    tr.contacts.push_back(cl);
  }
  const auto m = measure_impact(tr);
  EXPECT_NEAR(m.contact_time, t_c, 1e-3 * t_c);
  EXPECT_NEAR(m.max_overlap, a, 1e-3 * a);
  EXPECT_NEAR(m.max_force, a * 1e6, 1e-3 * a * 1e6);
  EXPECT_DOUBLE_EQ(m.restitution, 0.5);
  EXPECT_TRUE(m.separated);
  EXPECT_NEAR(m.slip_after, 0.02 + 0.01 * 3.0, 1e-12);
}

TEST(Suite, EveryTestHasItsCasesAndEveryCriterionItsSource) {
  const auto suite = load_suite(kSource / "verification/criteria.toml", kSource);
  ASSERT_EQ(suite.tests.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(suite.tests[static_cast<std::size_t>(i)].number, i + 1);
    EXPECT_FALSE(expand_jobs(suite.tests[static_cast<std::size_t>(i)]).empty());
  }
  for (const auto& c : suite.criteria) {
    EXPECT_FALSE(c.source.empty()) << c.name;
    EXPECT_GT(c.tolerance, 0.0) << c.name;
  }
}

namespace {
std::string suite_error(const std::string& from, const std::string& to) {
  std::ifstream in(kSource / "verification/criteria.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto at = text.find(from);
  if (at == std::string::npos) return "the edit did not apply";
  text.replace(at, from.size(), to);
  const fs::path file = fs::temp_directory_path() / ("dembench_suite_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << text;
  std::string what = "no error";
  try {
    load_suite(file, kSource);
  } catch (const CaseError& e) {
    what = e.what();
  }
  fs::remove(file);
  return what;
}
}  // namespace

// The suite's criteria go through the one typed reader: a misspelt key names
// its line and the key it was meant to be; a value outside its choices names
// them.
TEST(SuiteFile, UnknownKeysAndBadChoicesAreRejectedByLine) {
  const auto typo = suite_error("tolerance = 0.015\nnote", "tolerence = 0.015\nnote");
  EXPECT_NE(typo.find("key 'criterion.engine.yade.tolerence': is not a known key here; did you mean 'tolerance'?"),
            std::string::npos)
      << typo;
  EXPECT_NE(typo.find("criterion.engine.yade.tolerance': is required but missing."), std::string::npos) << typo;
  const auto choice = suite_error("sweep = \"restitution\"", "sweep = \"restitutions\"");
  EXPECT_NE(choice.find("key 'test.sweep': 'restitutions' is not one of 'restitution', 'incidence'."),
            std::string::npos)
      << choice;
  EXPECT_EQ(suite_error("", ""), "no error");
}
