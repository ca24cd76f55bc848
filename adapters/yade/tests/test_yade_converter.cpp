// The converter turns a small hand-written raw YADE output into the expected
// common trajectory: rows kept, YADE's force signs mapped to the suite's
// force-on-pair[0] convention, wall samples and timing carried over.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"
#include "yade_output.hpp"

namespace {

namespace fs = std::filesystem;

// HDF5's constant macros are C casts; wrapped once here for -Wold-style-cast.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
hid_t h5s_all() { return H5S_ALL; }
std::size_t h5t_variable() { return H5T_VARIABLE; }
#pragma GCC diagnostic pop

void write_dataset(hid_t file, const char* name, hid_t type, const void* data, std::vector<hsize_t> dims) {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t ds = H5Dcreate2(file, name, type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(ds, 0) << name;
  if (dims.empty() || dims[0] > 0) H5Dwrite(ds, type, h5s_all(), h5s_all(), H5P_DEFAULT, data);
  H5Dclose(ds);
  H5Pclose(lcpl);
  H5Sclose(space);
}

void write_attr(hid_t file, const char* name, hid_t type, const void* v) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, v);
  H5Aclose(a);
  H5Sclose(space);
}

void write_string_attr(hid_t file, const char* name, const char* value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, h5t_variable());
  write_attr(file, name, type, &value);
  H5Tclose(type);
}

// Three particles, two frames: one contact in frame 0, two in frame 1.
struct RawFixture {
  std::vector<double> time{0.0, 1e-3};
  std::vector<double> pos, vel, ang;
  std::vector<long long> offset{0, 1, 3};
  std::vector<long long> pair{0, 1, 1, 2, 0, 2};
  std::vector<double> depth{1e-5, 2e-5, 3e-5};
  std::vector<double> fn{1, 0, 0, 0, 2, 0, 0, 0, 3};
  std::vector<double> fsh{0, 0.1, 0, 0.2, 0, 0, 0, 0, -0.3};
  std::vector<double> wtime{0.0, 5e-4, 1e-3};
  std::vector<double> wpos{0, 1, 0, 1e-3, 1, 0, 2e-3, 1, 0};
  std::vector<double> wtop{0, 5, 0, 0.5, 6, 0, 1, 7, 0};
  std::vector<double> wbot{0, -5, 0, -0.5, -6, 0, -1, -7, 0};

  RawFixture() {
    for (int f = 0; f < 2; ++f)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
          pos.push_back(0.01 * i + 0.001 * k + f);
          vel.push_back(-0.5 * i + k + 10.0 * f);
          ang.push_back(3.0 * i - k + 100.0 * f);
        }
  }

  void write(const fs::path& path, bool break_offsets = false) const {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    write_dataset(file, "/frames/time", H5T_NATIVE_DOUBLE, time.data(), {2});
    write_dataset(file, "/frames/position", H5T_NATIVE_DOUBLE, pos.data(), {2, 3, 3});
    write_dataset(file, "/frames/velocity", H5T_NATIVE_DOUBLE, vel.data(), {2, 3, 3});
    write_dataset(file, "/frames/angular_velocity", H5T_NATIVE_DOUBLE, ang.data(), {2, 3, 3});
    auto off = offset;
    if (break_offsets) off.pop_back();
    write_dataset(file, "/contacts/offset", H5T_NATIVE_LLONG, off.data(), {off.size()});
    write_dataset(file, "/contacts/id_pair", H5T_NATIVE_LLONG, pair.data(), {3, 2});
    write_dataset(file, "/contacts/penetration_depth", H5T_NATIVE_DOUBLE, depth.data(), {3});
    write_dataset(file, "/contacts/normal_force", H5T_NATIVE_DOUBLE, fn.data(), {3, 3});
    write_dataset(file, "/contacts/shear_force", H5T_NATIVE_DOUBLE, fsh.data(), {3, 3});
    write_dataset(file, "/walls/time", H5T_NATIVE_DOUBLE, wtime.data(), {3});
    write_dataset(file, "/walls/top_position", H5T_NATIVE_DOUBLE, wpos.data(), {3, 3});
    write_dataset(file, "/walls/top_force", H5T_NATIVE_DOUBLE, wtop.data(), {3, 3});
    write_dataset(file, "/walls/bottom_force", H5T_NATIVE_DOUBLE, wbot.data(), {3, 3});
    write_string_attr(file, "yade_version", "2023.02a");
    const long long steps = 111, threads = 1;
    const double dt = 1e-5, loop = 0.25, startup = 1.5;
    write_attr(file, "steps", H5T_NATIVE_LLONG, &steps);
    write_attr(file, "threads", H5T_NATIVE_LLONG, &threads);
    write_attr(file, "dt", H5T_NATIVE_DOUBLE, &dt);
    write_attr(file, "loop_seconds", H5T_NATIVE_DOUBLE, &loop);
    write_attr(file, "startup_seconds", H5T_NATIVE_DOUBLE, &startup);
    H5Fclose(file);
  }
};

dembench::ParticleTable three_particles() {
  dembench::ParticleTable p;
  p.id = {0, 1, 2};
  p.kind = {dembench::ParticleKind::bed, dembench::ParticleKind::intruder, dembench::ParticleKind::wall_top};
  p.radius = {0.004, 0.005, 0.0045};
  p.density = {1300, 7900, 1300};
  p.material = {0, 1, 0};
  p.material_names = {"light", "steel"};
  return p;
}

class YadeConverter : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dembench_yade_converter_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(YadeConverter, MapsRawOutputOntoTheCommonTrajectory) {
  const RawFixture raw;
  raw.write(dir_ / "raw.h5");
  dembench::TrajectoryHeader h;
  h.case_name = "fixture";
  h.case_sha256 = "c99665452eec82f1a1599b9fe0cd28d280427944edba3dfde3d559b3289a598c";  // of case_text
  h.case_text = "name = 'fixture'\n";
  dembench::Box box;
  box.lx = 0.05;
  box.lz = 0.04;
  box.y_min = 0.0;
  box.y_max = 1.0;
  const auto timing = dembench::yade::convert_output(dir_ / "raw.h5", h, box, three_particles(), dir_ / "t.h5");
  EXPECT_EQ(timing.steps, 111);
  EXPECT_DOUBLE_EQ(timing.loop_seconds, 0.25);

  const dembench::TrajectoryReader r(dir_ / "t.h5");
  EXPECT_EQ(r.header().engine, "yade");
  EXPECT_EQ(r.header().engine_version, "2023.02a");
  ASSERT_EQ(r.frame_count(), 2U);
  for (std::size_t f = 0; f < 2; ++f) {
    const auto fr = r.frame(f);
    EXPECT_DOUBLE_EQ(fr.time, raw.time[f]);
    for (std::size_t i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        const std::size_t at = 9 * f + 3 * i + static_cast<std::size_t>(k);
        EXPECT_DOUBLE_EQ(fr.position[i][k], raw.pos[at]);
        EXPECT_DOUBLE_EQ(fr.velocity[i][k], raw.vel[at]);
        EXPECT_DOUBLE_EQ(fr.angular_velocity[i][k], raw.ang[at]);
      }
  }
  const auto c0 = r.contacts(0);
  const auto c1 = r.contacts(1);
  ASSERT_EQ(c0.size(), 1U);
  ASSERT_EQ(c1.size(), 2U);
  // YADE's normalForce on a repulsive contact points from id1 to id2 and
  // id1 receives -(normalForce + shearForce): the suite stores that force.
  EXPECT_EQ(c0.pair[0][0], 0);
  EXPECT_EQ(c0.pair[0][1], 1);
  EXPECT_DOUBLE_EQ(c0.overlap[0], 1e-5);
  EXPECT_DOUBLE_EQ(c0.force_normal[0].x(), -1.0);
  EXPECT_DOUBLE_EQ(c0.force_tangential[0].y(), -0.1);
  EXPECT_EQ(c1.pair[1][0], 0);
  EXPECT_EQ(c1.pair[1][1], 2);
  EXPECT_DOUBLE_EQ(c1.force_normal[1].z(), -3.0);
  EXPECT_DOUBLE_EQ(c1.force_tangential[1].z(), 0.3);
  EXPECT_DOUBLE_EQ(c1.force_tangential[0].x(), -0.2);
  const auto walls = r.walls();
  ASSERT_EQ(walls.size(), 3U);
  EXPECT_DOUBLE_EQ(walls[1].time, 5e-4);
  EXPECT_DOUBLE_EQ(walls[2].top_force.y(), 7.0);
  EXPECT_DOUBLE_EQ(walls[2].bottom_force.y(), -7.0);
  EXPECT_DOUBLE_EQ(walls[1].top_position.x(), 1e-3);
  EXPECT_EQ(r.timing().steps, 111);
  EXPECT_DOUBLE_EQ(r.timing().dt, 1e-5);
}

TEST_F(YadeConverter, RejectsInconsistentContactOffsets) {
  const RawFixture raw;
  raw.write(dir_ / "raw.h5", /*break_offsets=*/true);
  dembench::TrajectoryHeader h;
  h.case_name = "fixture";
  h.case_sha256 = std::string(64, '0');
  try {
    dembench::yade::convert_output(dir_ / "raw.h5", h, dembench::Box{}, three_particles(), dir_ / "t.h5");
    FAIL() << "an offset table one entry short was accepted";
  } catch (const dembench::EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("/contacts/offset"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "t.h5"));
}

TEST_F(YadeConverter, RejectsAFileThatIsNotHdf5) {
  { std::ofstream(dir_ / "raw.h5") << "not hdf5"; }
  EXPECT_THROW(dembench::yade::convert_output(dir_ / "raw.h5", {}, {}, three_particles(), dir_ / "t.h5"),
               dembench::EngineError);
}

}  // namespace
