// reference_dem running an engine's own contact law reproduces that engine
// on every Chung & Ooi (2011) impact (verification/criteria.toml's tests,
// sweeps expanded): the rebound velocities and spins to
// collision.same_law_velocity of the impact speed and the contact time to
// collision.same_law_steps steps (adapters/tests/data/conformance.toml).
// For LIGGGHTS that is the common law; for YADE it is reference_dem's
// emulation of YADE's Hertz-Mindlin (docs/contact_laws.md), so what remains
// of a difference between the engines is the integration, not the law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "conformance.hpp"
#include "dembench/engine.hpp"
#include "dembench/verification/impact.hpp"
#include "dembench/verification/suite.hpp"
#include "engine_cell.hpp"

namespace dembench::enginetest {
namespace {

namespace fs = std::filesystem;
using verification::ImpactMeasurement;

const verification::Suite& suite() {
  static const verification::Suite s =
      verification::load_suite(fs::path(DEMBENCH_SOURCE_DIR) / "verification/criteria.toml", DEMBENCH_SOURCE_DIR);
  return s;
}

ImpactMeasurement impact(const std::string& engine, const Case& c, const std::string& tag) {
  return verification::measure_impact(run(engine, c, make_collision_state(c), tag));
}

class LawEmulation : public ::testing::TestWithParam<std::string> {};

TEST_P(LawEmulation, ReferenceRunningTheEngineLawReproducesEveryChungOoiImpact) {
  const std::string engine = GetParam(), reference = reference_engine_name();
  if (const auto why = unavailable(engine); !why.empty()) GTEST_SKIP() << why;
  if (const auto why = unavailable(reference); !why.empty()) GTEST_SKIP() << why;
  const std::string law = engine_capabilities(engine).own_law();
  if (engine == reference) GTEST_SKIP() << "it is the reference";
  if (!engine_capabilities(reference).runs_law(law))
    GTEST_SKIP() << reference << " does not run " << engine << "'s law '" << law << "'";
  const double tol_v = tolerance("collision", "same_law_velocity", engine);
  const double tol_steps = tolerance("collision", "same_law_steps", engine);
  std::printf("%s\n", rationale("collision", "same_law_velocity", engine).c_str());
  int jobs = 0;
  double worst_v = 0.0, worst_steps = 0.0;
  for (const auto& test : suite().tests)
    for (const auto& job : verification::expand_jobs(test)) {
      Case as_engine = job.spec;
      as_engine.contact.law = law;
      const std::string tag = "emulation_t" + std::to_string(test.number) + "_" + job.name;
      const ImpactMeasurement e = impact(engine, job.spec, tag + "_" + engine);
      const ImpactMeasurement r = impact(reference, as_engine, tag + "_reference");
      const State s = make_collision_state(job.spec);
      const double speed = std::max(s.frames[0].velocity[0].norm(), s.frames[0].velocity[1].norm());
      const double ra = s.particles.radius[0], rb = s.particles.radius[1];
      const double dv = std::max({(e.v_a - r.v_a).norm(), (e.v_b - r.v_b).norm(), ra * (e.w_a - r.w_a).norm(),
                                  rb * (e.w_b - r.w_b).norm()}) /
                        speed;
      const double steps = std::abs(e.contact_time - r.contact_time) / derive(job.spec).dt;
      worst_v = std::max(worst_v, dv);
      worst_steps = std::max(worst_steps, steps);
      ++jobs;
      EXPECT_LE(dv, tol_v) << "test " << test.number << " " << job.name;
      EXPECT_LE(steps, tol_steps) << "test " << test.number << " " << job.name;
    }
  std::printf("%s against reference with law '%s': %d impacts; largest velocity or spin difference %.2e of the "
              "impact speed, largest contact-time difference %.3f steps\n",
              engine.c_str(), law.c_str(), jobs, worst_v, worst_steps);
  EXPECT_GT(jobs, 8);
}

INSTANTIATE_TEST_SUITE_P(Engines, LawEmulation, ::testing::ValuesIn(engine_names()),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace dembench::enginetest
