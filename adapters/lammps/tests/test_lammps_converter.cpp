// The converter against small dumps written here by hand in LAMMPS's
// formats: values land on the right particle rows, neighbour pairs that do
// not touch are dropped, and damaged output is refused without leaving a
// trajectory behind. The log reader finds errors, lost atoms and loop times.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "lammps_output.hpp"

namespace dembench::lammps {
namespace {

namespace fs = std::filesystem;

class LammpsConverter : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dembench_lammps_converter_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    plan_.particles.id = {10, 11, 12};
    plan_.particles.kind = {ParticleKind::wall_bottom, ParticleKind::bed, ParticleKind::wall_top};
    plan_.particles.radius = {0.005, 0.004, 0.005};
    plan_.particles.density = {1300.0, 1300.0, 5000.0};
    plan_.particles.material = {0, 0, 0};
    plan_.particles.material_names = {"acetate"};
    plan_.dt = 1e-3;
    plan_.frame_every = 10;
    plan_.contacts = true;
    header_.engine = "lammps";
    header_.case_name = "converter_test";
    box_.lx = 0.1;
    box_.lz = 0.05;
    box_.y_max = 0.03;
    timing_.steps = 20;
    timing_.dt = plan_.dt;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

  // Atom k at x = k/100, v = (k + step, 0, 0); written in the order 3, 1, 2.
  static std::string particle_block(long long step, int atoms = 3) {
    std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) +
                    "\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp fm pp\n0 0.1\n-0.005 0.06\n0 "
                    "0.05\nITEM: ATOMS id x y z vx vy vz omegax omegay omegaz\n";
    const int order[] = {3, 1, 2};
    for (int n = 0; n < atoms; ++n) {
      const int k = order[n];
      char line[256];
      std::snprintf(line, sizeof line, "%d %.17g 0.01 0 %.17g 0 0 0 0 %d\n", k, k / 100.0,
                    static_cast<double>(k + step), k);
      s += line;
    }
    return s;
  }

  // Atoms 2 and 1 (radii 0.004 + 0.005) 0.0089 apart: touching, overlap
  // 1e-4; atoms 2 and 3 0.0095 apart: neighbours that do not touch.
  static std::string contact_block(long long step) {
    std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) +
                    "\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS pp fm pp\n0 0.1\n-0.005 0.06\n0 "
                    "0.05\nITEM: ENTRIES c_cpi[1] c_cpi[2] c_cpl[1] c_cpl[2] c_cpl[3] c_cpl[4] c_cpl[5] c_cpl[6] "
                    "c_cpl[7]\n";
    s += "2 1 0.0089 0 2.5 0 0.1 0 0\n2 3 0.0095 0 0 0 0 0 0\n";
    return s;
  }

  void convert() { convert_output(dir_, plan_, header_, box_, timing_, 20, dir_ / "traj.h5"); }

  fs::path dir_;
  Deck plan_;
  TrajectoryHeader header_;
  Box box_;
  Timing timing_;
};

TEST_F(LammpsConverter, KeepsTouchingPairsOnTheirParticleRows) {
  write(dir_ / kParticleDump, particle_block(0) + particle_block(10) + particle_block(20));
  write(dir_ / kContactDump, contact_block(0) + contact_block(10) + contact_block(20));
  convert();
  const Trajectory t = read_trajectory(dir_ / "traj.h5");
  ASSERT_EQ(t.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(t.frames[1].velocity[2].x(), 13.0);
  EXPECT_DOUBLE_EQ(t.frames[1].position[0].x(), 0.01);
  ASSERT_EQ(t.contacts[2].size(), 1u) << "the pair that does not touch is not a contact";
  EXPECT_EQ(t.contacts[2].pair[0], (std::array<std::int64_t, 2>{1, 0}));
  EXPECT_NEAR(t.contacts[2].overlap[0], 1e-4, 1e-15);
  EXPECT_DOUBLE_EQ(t.contacts[2].force_normal[0].y(), 2.5);
  EXPECT_DOUBLE_EQ(t.contacts[2].force_tangential[0].x(), 0.1);
}

TEST_F(LammpsConverter, RefusesATruncatedDumpAndLeavesNoFile) {
  write(dir_ / kParticleDump, particle_block(0) + particle_block(10) + particle_block(20, 2));
  write(dir_ / kContactDump, contact_block(0) + contact_block(10) + contact_block(20));
  EXPECT_THROW(convert(), EngineError);
  EXPECT_FALSE(fs::exists(dir_ / "traj.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "traj.h5.partial"));
}

TEST_F(LammpsConverter, RefusesADumpThatEndsBeforeTheRun) {
  write(dir_ / kParticleDump, particle_block(0) + particle_block(10));
  write(dir_ / kContactDump, contact_block(0) + contact_block(10));
  EXPECT_THROW(convert(), EngineError);
  EXPECT_FALSE(fs::exists(dir_ / "traj.h5"));
}

// LAMMPS's fix print writes its title line and also prints at the run's
// set-up (step 0); the samples are the interval means at k >= 1 only.
TEST_F(LammpsConverter, WallSamplesSkipTheTitleAndTheSetUpRow) {
  plan_.frame_every = 0;
  plan_.contacts = false;
  plan_.walls = true;
  plan_.wall_every = 10;
  plan_.output_offset = 5;
  write(dir_ / kWallFile,
        "# dembench walls\n0 0.05 0.031 0.025 0 0 0 0 0 0\n"
        "10 0.05 0.031 0.025 1.5 7.8 0.01 -1.5 -7.9 0.02\n15 0.06 0.032 0.025 1.6 7.7 0 -1.6 -7.7 0\n");
  convert_output(dir_, plan_, header_, box_, timing_, 25, dir_ / "traj.h5");
  const Trajectory t = read_trajectory(dir_ / "traj.h5");
  ASSERT_EQ(t.walls.size(), 2u);
  EXPECT_DOUBLE_EQ(t.walls[0].time, 15 * plan_.dt);
  EXPECT_DOUBLE_EQ(t.walls[0].top_force.y(), 7.8);
  EXPECT_DOUBLE_EQ(t.walls[1].bottom_force.x(), -1.6);
}

TEST(LammpsLog, FindsVersionLoopTimesErrorsAndLostAtoms) {
  const LogSummary ok = parse_log_text(
      "LAMMPS (29 Sep 2021 - Update 2)\nLoop time of 1.5 on 1 procs for 100 steps with 2 atoms\n"
      "Dangerous builds = 0\nLoop time of 0.5 on 1 procs for 50 steps with 2 atoms\nDangerous builds = 2\n");
  EXPECT_EQ(ok.version, "29 Sep 2021 - Update 2");
  EXPECT_EQ(ok.runs, 2);
  EXPECT_EQ(ok.steps, 150);
  EXPECT_DOUBLE_EQ(ok.loop_seconds, 2.0);
  EXPECT_EQ(ok.dangerous_builds, 2);
  EXPECT_FALSE(ok.lost_atoms);
  const LogSummary bad = parse_log_text("LAMMPS (29 Sep 2021)\nERROR: Lost atoms: original 3 current 2 (../thermo.cpp:481)\n");
  EXPECT_TRUE(bad.lost_atoms);
  ASSERT_EQ(bad.errors.size(), 1u);
}

TEST(LammpsLog, ProgressFollowsThermoRowsAndTheProductionMarker) {
  auto p = parse_log_progress("  100 3 0.5\n  200 3 0.4\n", false);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->step, 200);
  EXPECT_FALSE(p->production);
  p = parse_log_progress("  200 3 0.4\n# production\nreset_timestep 0\n   30 3 0.1\n", false);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->production);
  EXPECT_EQ(p->step, 30);
  EXPECT_FALSE(parse_log_progress("no rows here\n", false));
}

}  // namespace
}  // namespace dembench::lammps
