// What is particular to YADE's own contact law in a binary collision: the
// normal force clamped at zero, and its force contact time against Hertz's
// and reference_dem's (README.md, "Measured differences"). The claims every
// engine meets on every collision case are in
// adapters/tests/test_engine_collision.cpp; Chung & Ooi's tests, including
// gross sliding, in verification/.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "collision_support.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"

namespace {

namespace fs = std::filesystem;
using dembench::yade_test::CollisionSpec;

// YADE's force-based contact time over Hertz's at e = 0.9 (README.md,
// "Measured differences"): Thornton's damping and the clamp at zero force.
constexpr double kYadeHertzRatio09 = 0.9695;
// The common law (LIGGGHTS hertz, unclamped) gives 1.011 x Hertz at e = 0.9.
constexpr double kCommonLawHertzRatio09 = 1.011;

class YadeCollision : public ::testing::Test {
 protected:
  void SetUp() override {
    engine_ = dembench::make_engine("yade");
    const auto a = engine_->probe();
    if (!a.found) GTEST_FAIL() << "YADE is required for the engine tests: " << a.reason;
    dir_ = fs::temp_directory_path() /
           ("dembench_yade_collision_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (std::getenv("DEMBENCH_KEEP_TEST_FILES") == nullptr) fs::remove_all(dir_);
  }

  dembench::Trajectory run(dembench::Engine& engine, const dembench::Case& c, const std::string& tag) {
    dembench::RunOptions o;
    o.work_dir = dir_ / tag;
    o.timeout = std::chrono::seconds(120);
    const auto out = dir_ / (tag + ".h5");
    engine.run(c, dembench::make_collision_state(c), out, o);
    return dembench::read_trajectory(out);
  }

  std::unique_ptr<dembench::Engine> engine_;
  fs::path dir_;
};

void expect_nominal_restitution_and_contact_time(const dembench::Case& c,
                                                 const dembench::yade_test::CollisionMeasure& m) {
  EXPECT_NEAR(m.restitution, c.contact.restitution, 0.005 * c.contact.restitution) << c.name;
  const double ratio = m.force_contact_time / dembench::yade_test::hertz_time(c);
  ::testing::Test::RecordProperty("contact_time_ratio", std::to_string(ratio));
  std::printf("%s: e = %.6f, t_force/t_Hertz = %.5f, t_overlap/t_Hertz = %.5f\n", c.name.c_str(), m.restitution,
              ratio, m.overlap_contact_time / dembench::yade_test::hertz_time(c));
  EXPECT_NEAR(ratio, kYadeHertzRatio09, 0.01) << c.name;
}

TEST_F(YadeCollision, NormalForceIsClampedAtZeroAndTheContactTimeIsYadesOwn) {
  const auto c = dembench::yade_test::collision_case({});
  const auto t = run(*engine_, c, "identical");
  const auto m = dembench::yade_test::measure_collision(t);
  expect_nominal_restitution_and_contact_time(c, m);
  // The force on pair[0] (body a, at the origin) pushes it back along -x,
  // and is never attractive: YADE clamps it at zero while the spheres still
  // overlap at the end of the rebound, which the common law does not.
  long long pushing = 0, clamped = 0;
  for (const auto& cl : t.contacts) {
    if (cl.size() != 1) continue;
    EXPECT_EQ(cl.pair[0][0], 0);
    EXPECT_LE(cl.force_normal[0].x(), 0.0);
    if (cl.force_normal[0].x() < 0.0) ++pushing;
    if (cl.overlap[0] > 0.0 && cl.force_normal[0].norm() == 0.0) ++clamped;
  }
  EXPECT_GT(pushing, 100);
  EXPECT_GT(clamped, 0);
}

// YADE against reference_dem on the same case: the contact time ratio is the
// one documented from the two engines' ratios to Hertz.
TEST_F(YadeCollision, ContactTimeRatioToReferenceDemIsTheDocumentedOne) {
  std::unique_ptr<dembench::Engine> reference;
  try {
    reference = dembench::make_engine("reference");
  } catch (const dembench::EngineError&) {
    GTEST_SKIP() << "reference_dem is not registered in this build.";
  }
  if (!reference->probe().runnable) GTEST_SKIP() << "reference_dem is not runnable in this build yet.";
  const auto c = dembench::yade_test::collision_case({});
  const auto y = dembench::yade_test::measure_collision(run(*engine_, c, "yade"));
  const auto r = dembench::yade_test::measure_collision(run(*reference, c, "reference"));
  EXPECT_NEAR(r.restitution, c.contact.restitution, 0.005 * c.contact.restitution);
  const double th = dembench::yade_test::hertz_time(c);
  std::printf("contact time / Hertz: yade %.4f, reference_dem %.4f, ratio %.4f; e: yade %.6f, reference %.6f\n",
              y.force_contact_time / th, r.force_contact_time / th, y.force_contact_time / r.force_contact_time,
              y.restitution, r.restitution);
  EXPECT_NEAR(y.force_contact_time / r.force_contact_time, kYadeHertzRatio09 / kCommonLawHertzRatio09, 0.01);
}

// The measurements behind README.md's tables (not part of CI: run with
// --gtest_also_run_disabled_tests). Restitution and contact time against e,
// and the oblique impact on a wall against reference_dem at several angles.
TEST_F(YadeCollision, DISABLED_MeasureResidualDifferences) {
  std::unique_ptr<dembench::Engine> reference = dembench::make_engine("reference");
  const bool with_reference = reference->probe().runnable;
  for (const double e : {0.5, 0.7, 0.9, 0.99}) {
    CollisionSpec s;
    s.restitution = e;
    const auto c = dembench::yade_test::collision_case(s);
    const auto y = dembench::yade_test::measure_collision(run(*engine_, c, fmt::format("e{}", e)));
    const double th = dembench::yade_test::hertz_time(c);
    double re = 0, rt = 0;
    if (with_reference) {
      const auto r = dembench::yade_test::measure_collision(run(*reference, c, fmt::format("re{}", e)));
      re = r.restitution;
      rt = r.force_contact_time / th;
    }
    std::printf("| %.2f | %.5f | %.4f | %.4f | %.5f | %.4f |\n", e, y.restitution, y.force_contact_time / th,
                y.overlap_contact_time / th, re, rt);
  }
  const double mu = 0.3, v = 3.0, r_a = 0.010;
  for (const double deg : {5.0, 15.0, 30.0, 45.0, 60.0, 75.0}) {
    CollisionSpec s;
    s.wall = true;
    const double th = deg * 3.14159265358979323846 / 180.0;
    s.va = dembench::Vec3(v * std::cos(th), v * std::sin(th), 0);
    const auto c = dembench::yade_test::collision_case(s);
    const auto y = dembench::yade_test::measure_collision(run(*engine_, c, fmt::format("o{}", deg)));
    double rvt = 0, rw = 0;
    if (with_reference) {
      const auto r = dembench::yade_test::measure_collision(run(*reference, c, fmt::format("ro{}", deg)));
      rvt = r.final_velocity_a.y() / (v * std::sin(th));
      rw = r.final_angular_velocity_a.z() * r_a / (v * std::sin(th));
    }
    std::printf("| %.0f | %.3f | %.5f | %.5f | %.5f | %.5f |\n", deg, std::tan(th) / (3.5 * mu * 1.9),
                y.final_velocity_a.y() / (v * std::sin(th)), rvt,
                y.final_angular_velocity_a.z() * r_a / (v * std::sin(th)), rw);
  }
}

TEST_F(YadeCollision, BenchmarkModeWritesNoTrajectory) {
  const auto c = dembench::yade_test::collision_case({});
  dembench::RunOptions o;
  o.work_dir = dir_ / "bench";
  o.write_output = false;
  o.max_steps = 200;
  const auto r = engine_->run(c, dembench::make_collision_state(c), dir_ / "none.h5", o);
  EXPECT_EQ(r.timing.steps, 200);
  EXPECT_GT(r.timing.loop_seconds, 0.0);
  EXPECT_FALSE(fs::exists(dir_ / "none.h5"));
}

}  // namespace
