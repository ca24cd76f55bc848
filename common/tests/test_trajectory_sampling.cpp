// The /walls attribute force_sampling (docs/trajectory_schema.md): written
// from the header, read back, absent in older files (read as
// instantaneous, what every engine recorded then), and checked.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>

#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dembench_sampling_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

fs::path written(const std::string& name, WallForceSampling sampling) {
  Trajectory t;
  t.header.engine = "test";
  t.header.wall_force_sampling = sampling;
  t.box.lx = t.box.lz = 1.0;
  t.particles.id = {0};
  t.particles.kind = {ParticleKind::wall_bottom};
  t.particles.radius = {0.1};
  t.particles.density = {1000.0};
  t.particles.material = {0};
  t.particles.material_names = {"m"};
  t.frames.push_back({0.0, {Vec3::Zero()}, {Vec3::Zero()}, {Vec3::Zero()}});
  t.walls.push_back({0.1, Vec3::Zero(), Vec3(0, 1, 0), Vec3(0, -1, 0)});
  const auto p = scratch(name);
  write_trajectory(p, t);
  return p;
}

// Replaces (or, with an empty value, removes) the attribute in place.
void set_attribute(const fs::path& p, const std::string& value) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, "walls", H5P_DEFAULT);
  H5Adelete(g, "force_sampling");
  if (!value.empty()) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(g, "force_sampling", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, value.data());
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
  }
  H5Gclose(g);
  H5Fclose(f);
}

}  // namespace

TEST(WallForceSampling, RoundTripsThroughTheHeader) {
  for (const auto s : {WallForceSampling::instantaneous, WallForceSampling::interval_mean}) {
    const auto p = written(std::string(to_string(s)) + ".h5", s);
    EXPECT_EQ(TrajectoryReader(p).header().wall_force_sampling, s);
    EXPECT_EQ(read_trajectory(p).header.wall_force_sampling, s);
  }
}

TEST(WallForceSampling, OlderFilesReadAsInstantaneous) {
  const auto p = written("old.h5", WallForceSampling::interval_mean);
  set_attribute(p, "");
  EXPECT_EQ(TrajectoryReader(p).header().wall_force_sampling, WallForceSampling::instantaneous);
}

TEST(WallForceSampling, UnknownValueIsNamed) {
  const auto p = written("bad.h5", WallForceSampling::interval_mean);
  set_attribute(p, "sometimes");
  try {
    TrajectoryReader r(p);
    ADD_FAILURE() << "read without error";
  } catch (const SchemaError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("force_sampling 'sometimes'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("/walls"), std::string::npos) << msg;
  }
}
