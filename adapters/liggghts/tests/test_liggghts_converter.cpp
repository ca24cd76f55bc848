// The converter against small dumps written here by hand in LIGGGHTS's
// formats: every value must land on the right particle row, frame and axis,
// and damaged output must be refused without leaving a trajectory behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "liggghts_output.hpp"

namespace dembench::liggghts {
namespace {

namespace fs = std::filesystem;

class ConverterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dembench_liggghts_converter_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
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
    plan_.wall_every = 10;
    plan_.contacts = true;
    plan_.walls = true;
    header_.engine = "liggghts";
    header_.engine_version = "3.8.0";
    header_.case_name = "converter_test";
    box_.lx = 0.1;
    box_.lz = 0.05;
    box_.y_min = 0.0;
    box_.y_max = 0.03;
    timing_.steps = 20;
    timing_.dt = plan_.dt;
    timing_.loop_seconds = 0.5;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

  // Particle id k sits at x = k/100, y = 0.01 k + step/1000 (y is vertical),
  // z = -k/1000, with v = (k, 2k, 3k) + step and omega = (-k, 0, k).
  static std::string particle_block(long long step, bool truncated = false) {
    std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) +
                    "\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp ff pp\n0 0.1\n-0.005 0.06\n0 "
                    "0.05\nITEM: ATOMS id x y z vx vy vz omegax omegay omegaz \n";
    const int order[] = {3, 1, 2};  // LIGGGHTS writes atoms in any order
    for (int n = 0; n < (truncated ? 2 : 3); ++n) {
      const int k = order[n];
      const double st = static_cast<double>(step);
      char line[512];
      std::snprintf(line, sizeof line, "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", k,
                    k / 100.0, 0.01 * k + st / 1000.0, -k / 1000.0, k + st, 2.0 * k + st,
                    3.0 * k + st, -1.0 * k, 0.0, 1.0 * k);
      s += line;
    }
    return s;
  }

  // One contact per frame between atoms 2 and 1 (bed on bottom wall), with
  // force on atom 2 = (0.1, 2 + step, 0) split into normal (0, 2 + step, 0)
  // and tangential (0.1, 0, 0), overlap 1e-5 * (1 + step).
  static std::string contact_block(long long step) {
    std::string s = "ITEM: TIMESTEP\n" + std::to_string(step) +
                    "\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp ff pp\n0 0.1\n-0.005 0.06\n0 "
                    "0.05\nITEM: ENTRIES";
    for (int k = 1; k <= 19; ++k) s += " c_cpl[" + std::to_string(k) + "]";
    s += "\n";
    const double st = static_cast<double>(step);
    char line[512];
    std::snprintf(line, sizeof line,
                  "0.02 0.02 -0.002 0.01 0.01 -0.001 2 1 0 0.1 %.17g 0 0 %.17g 0 0.1 0 0 %.17g\n",
                  2.0 + st, 2.0 + st, 1e-5 * (1.0 + st));
    s += line;
    return s;
  }

  void write_good_output() {
    // Step 10 appears twice, as at the boundary of two `run ... pre no`.
    write(dir_ / kParticleDump, particle_block(0) + particle_block(10) + particle_block(10) + particle_block(20));
    write(dir_ / kContactDump, contact_block(0) + contact_block(10) + contact_block(10) + contact_block(20));
    write(dir_ / kWallFile,
          "10 0.05 0.031 0.025 1.5 7.8 0.01 -1.5 -7.9 0.02\n"
          "20 0.06 0.032 0.025 1.6 7.7 0.0 -1.6 -7.7 0.0\n");
  }

  void convert() { convert_output(dir_, plan_, header_, box_, timing_, 20, out()); }
  fs::path out() const { return dir_ / "traj.h5"; }

  fs::path dir_;
  Deck plan_;
  TrajectoryHeader header_;
  Box box_;
  Timing timing_;
};

TEST_F(ConverterTest, MapsIdsFramesContactsAndWallsOntoTheSuiteLayout) {
  write_good_output();
  convert();
  TrajectoryReader r(out());
  EXPECT_EQ(r.header().engine, "liggghts");
  EXPECT_EQ(r.particles().id, plan_.particles.id);
  EXPECT_DOUBLE_EQ(r.box().lx, 0.1);
  ASSERT_EQ(r.frame_count(), 3u);
  const long long steps[] = {0, 10, 20};
  for (std::size_t f = 0; f < 3; ++f) {
    const Frame fr = r.frame(f);
    const double st = static_cast<double>(steps[f]);
    EXPECT_NEAR(fr.time, st * 1e-3, 1e-15);
    ASSERT_EQ(fr.position.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const double k = static_cast<double>(i + 1);  // row i is atom id i + 1
      EXPECT_DOUBLE_EQ(fr.position[i].x(), k / 100.0);
      EXPECT_DOUBLE_EQ(fr.position[i].y(), 0.01 * k + st / 1000.0);  // vertical stays y
      EXPECT_DOUBLE_EQ(fr.position[i].z(), -k / 1000.0);
      EXPECT_DOUBLE_EQ(fr.velocity[i].x(), k + st);
      EXPECT_DOUBLE_EQ(fr.velocity[i].y(), 2.0 * k + st);
      EXPECT_DOUBLE_EQ(fr.velocity[i].z(), 3.0 * k + st);
      EXPECT_DOUBLE_EQ(fr.angular_velocity[i].x(), -k);
      EXPECT_DOUBLE_EQ(fr.angular_velocity[i].z(), k);
    }
    const ContactList c = r.contacts(f);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c.pair[0][0], 1);  // atom 2
    EXPECT_EQ(c.pair[0][1], 0);  // atom 1
    EXPECT_DOUBLE_EQ(c.overlap[0], 1e-5 * (1.0 + st));
    EXPECT_DOUBLE_EQ(c.force_normal[0].y(), 2.0 + st);
    EXPECT_DOUBLE_EQ(c.force_normal[0].x(), 0.0);
    EXPECT_DOUBLE_EQ(c.force_tangential[0].x(), 0.1);
    EXPECT_DOUBLE_EQ(c.force_tangential[0].y(), 0.0);
  }
  const auto walls = r.walls();
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_NEAR(walls[0].time, 0.010, 1e-15);
  EXPECT_NEAR(walls[1].time, 0.020, 1e-15);
  EXPECT_DOUBLE_EQ(walls[0].top_position.y(), 0.031);
  EXPECT_DOUBLE_EQ(walls[0].top_force.x(), 1.5);
  EXPECT_DOUBLE_EQ(walls[0].top_force.y(), 7.8);
  EXPECT_DOUBLE_EQ(walls[0].bottom_force.y(), -7.9);
  EXPECT_DOUBLE_EQ(walls[1].top_position.x(), 0.06);
  EXPECT_EQ(r.timing().steps, 20);
  EXPECT_DOUBLE_EQ(r.timing().loop_seconds, 0.5);
}

TEST_F(ConverterTest, OutputStepsCountFromTheProductionStart) {
  write_good_output();
  plan_.output_offset = 1000;  // steps of pre-shear run before the output began
  convert_output(dir_, plan_, header_, box_, timing_, 1020, out());
  TrajectoryReader r(out());
  ASSERT_EQ(r.frame_count(), 3u);
  EXPECT_NEAR(r.frame_times()[0], 1.000, 1e-12);
  EXPECT_NEAR(r.frame_times()[2], 1.020, 1e-12);
  ASSERT_EQ(r.walls().size(), 2u);
  EXPECT_NEAR(r.walls()[0].time, 1.010, 1e-12);
}

TEST_F(ConverterTest, RefusesATruncatedParticleDump) {
  write_good_output();
  write(dir_ / kParticleDump, particle_block(0) + particle_block(10) + particle_block(20, true));
  EXPECT_THROW(convert(), EngineError);
  EXPECT_FALSE(fs::exists(out()));
  EXPECT_FALSE(fs::exists(out().string() + ".partial"));
}

TEST_F(ConverterTest, RefusesADumpThatStopsBeforeTheLastStep) {
  write_good_output();
  write(dir_ / kParticleDump, particle_block(0) + particle_block(10));
  EXPECT_THROW(convert(), EngineError);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(ConverterTest, RefusesMissingContactAndWallOutput) {
  write_good_output();
  fs::remove(dir_ / kContactDump);
  EXPECT_THROW(convert(), EngineError);
  write_good_output();
  write(dir_ / kWallFile, "10 0.05 0.031 0.025 1.5 7.8 0.01 -1.5 -7.9 0.02\n20 0.06 0.032\n");
  EXPECT_THROW(convert(), EngineError);
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(ConverterTest, LogSummarySumsEveryRunAndFlagsDangerousBuilds) {
  write(dir_ / kLogFile,
        "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26-19:42:32 by buildd, git commit unknown)\n"
        "Loop time of 1.25 on 1 procs for 1000 steps with 600 atoms, finish time Sun Dec 13 2026\n"
        "Dangerous builds = 0\n"
        "Loop time of 0.75 on 2 procs for 500 steps with 600 atoms, finish time Sun Dec 13 2026\n"
        "Dangerous builds = 3\n");
  const auto s = parse_log(dir_ / kLogFile);
  EXPECT_EQ(s.version, "3.8.0");
  EXPECT_DOUBLE_EQ(s.loop_seconds, 2.0);
  EXPECT_EQ(s.steps, 1500);
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.dangerous_builds, 3);
  EXPECT_FALSE(s.lost_atoms);
  write(dir_ / kLogFile, "ERROR: Lost atoms: original 600 current 599 (../thermo.cpp:398)\n");
  const auto lost = parse_log(dir_ / kLogFile);
  EXPECT_TRUE(lost.lost_atoms);
  ASSERT_EQ(lost.errors.size(), 1u);
}

}  // namespace
}  // namespace dembench::liggghts
