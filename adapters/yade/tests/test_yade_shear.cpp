// cases/shear_quick.toml end to end through YADE from the shared state of
// dembench::prepare_shear_state, with the strains shortened so the run takes
// well under a minute: YADE's output becomes a valid common trajectory (frame
// and wall-sample counts, positions in the box, contacts that match the
// leapfrog's positions). The shear-cell claims every engine meets are in
// adapters/tests/test_engine_shear.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <optional>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/reference_prepare.hpp"
#include "dembench/trajectory.hpp"
#include "dembench/run_plan.hpp"
#include "state_cache.hpp"

namespace {

namespace fs = std::filesystem;
using dembench::ParticleKind;

constexpr double kPreshearStrain = 0.5;  // the case says 5: shortened for the test
constexpr double kMaxStrain = 1.5;       // the case says 20

struct ShearRun {
  dembench::Case c;
  dembench::State state;
  dembench::RunResult result;
  dembench::Trajectory traj;
  dembench::WallPlanes planes;
  double preshear_end = 0.0;
  std::string error;
};

// The shared state depends only on the case's geometry and protocol seed, not
// on the strains shortened here (state_cache.hpp).
dembench::State shared_state(const dembench::Case& c) { return dembench::testing::cached_shared_state(c, c.name); }

ShearRun& shear_run() {
  static ShearRun run = [] {
    ShearRun r;
    try {
      r.c = dembench::load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
      r.state = shared_state(r.c);
      r.c.shear.protocol.preshear_strain = kPreshearStrain;
      r.c.shear.protocol.max_strain = kMaxStrain;
      r.c.source_text += "\n# YADE adapter test: preshear_strain = 0.5, max_strain = 1.5\n";
      r.planes = dembench::measure_wall_planes(r.state);
      const double h = r.planes.y_top - r.planes.y_bottom;
      r.preshear_end = kPreshearStrain * h / r.c.shear.driving.top_velocity;
      const auto dir = fs::temp_directory_path() / ("dembench_yade_shear_" + std::to_string(::getpid()));
      fs::create_directories(dir);
      dembench::RunOptions o;
      o.work_dir = dir / "run";
      o.timeout = std::chrono::seconds(400);
      r.result = dembench::make_engine("yade")->run(r.c, r.state, dir / "traj.h5", o);
      r.traj = dembench::read_trajectory(dir / "traj.h5");
      const auto& t = r.result.timing;
      std::printf("shear_quick (shortened) on YADE: %zu particles, %lld steps, loop %.2f s, %.3g particle-steps/s, "
                  "%.3g ms/step\n",
                  r.state.particles.size(), static_cast<long long>(t.steps), t.loop_seconds,
                  static_cast<double>(t.steps) * static_cast<double>(r.state.particles.size()) / t.loop_seconds,
                  1e3 * t.loop_seconds / static_cast<double>(t.steps));
      if (std::getenv("DEMBENCH_KEEP_TEST_FILES") == nullptr) fs::remove_all(dir);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    return r;
  }();
  return run;
}

void check_TrajectoryValidates(const ShearRun& r) {
  const auto& t = r.traj;
  EXPECT_EQ(t.header.engine, "yade");
  EXPECT_FALSE(t.header.engine_version.empty());
  EXPECT_EQ(t.header.case_sha256, r.c.sha256());
  const auto n = r.state.particles.size();
  ASSERT_EQ(t.particles.size(), n);
  // Output in production only, at the case's intervals counted from its
  // start; the production lasts (max - pre-shear strain) h / U, h measured.
  const double dt = r.result.timing.dt;
  const double strain_time = (r.planes.y_top - r.planes.y_bottom) / r.c.shear.driving.top_velocity;
  const auto prod_steps = std::llround((kMaxStrain - kPreshearStrain) * strain_time / dt);
  const auto frame_every = std::llround(r.c.shear.output.frame_interval / dt);
  const auto wall_every = std::llround(r.c.shear.output.wall_interval / dt);
  EXPECT_EQ(static_cast<long long>(t.frames.size()), prod_steps / frame_every);
  EXPECT_EQ(static_cast<long long>(t.walls.size()), prod_steps / wall_every);
  EXPECT_NEAR(t.frames.front().time, r.preshear_end + static_cast<double>(frame_every) * dt, 2 * dt);
  ASSERT_EQ(t.contacts.size(), t.frames.size());
  for (const auto& f : t.frames) {
    double top = -1.0;  // the top wall rises as the bed dilates under shear
    for (std::size_t i = 0; i < n; ++i)
      if (t.particles.kind[i] == ParticleKind::wall_top) top = std::max(top, f.position[i].y());
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = f.position[i];
      ASSERT_TRUE(p.allFinite());
      EXPECT_GE(p.x(), 0.0);
      EXPECT_LT(p.x(), t.box.lx);
      EXPECT_GE(p.z(), 0.0);
      EXPECT_LT(p.z(), t.box.lz);
      const auto k = t.particles.kind[i];
      if (k == ParticleKind::bed || k == ParticleKind::intruder) {
        EXPECT_GT(p.y(), r.planes.y_bottom);
        EXPECT_LT(p.y(), top);
      }
    }
  }
  // Contacts join real overlapping pairs and push them apart. YADE computes
  // contacts before it moves the bodies (leapfrog: x += v(t + dt/2) dt), so a
  // frame's overlaps belong to the positions one step earlier: x - v dt.
  const auto& cl = t.contacts.back();
  ASSERT_GT(cl.size(), n / 10);
  const auto& f = t.frames.back();
  for (std::size_t c = 0; c < cl.size(); ++c) {
    const auto a = static_cast<std::size_t>(cl.pair[c][0]), b = static_cast<std::size_t>(cl.pair[c][1]);
    EXPECT_GT(cl.overlap[c], 0.0);
    dembench::Vec3 d = f.position[a] - f.position[b] - (f.velocity[a] - f.velocity[b]) * dt;
    d.x() -= t.box.lx * std::round(d.x() / t.box.lx);  // minimum image in x and z
    d.z() -= t.box.lz * std::round(d.z() / t.box.lz);
    EXPECT_NEAR(t.particles.radius[a] + t.particles.radius[b] - d.norm(), cl.overlap[c], 1e-9);
    EXPECT_GE(cl.force_normal[c].dot(d), 0.0);
  }
  EXPECT_GT(r.result.timing.steps, 0);
  EXPECT_GT(r.result.timing.loop_seconds, 0.0);
}

// One test, one run: ctest starts every TEST in its own process, and the
// YADE run is the expensive part.
TEST(YadeShearQuick, EndToEndFromTheSharedState) {
  const auto& r = shear_run();
  ASSERT_TRUE(r.error.empty()) << r.error;
  {
    SCOPED_TRACE("TrajectoryValidates");
    check_TrajectoryValidates(r);
  }
}

}  // namespace
