// Hostile trajectories (issue #17 item 11): files the project's writer
// produces from bad data, or good files patched afterwards with the HDF5 C
// API, as a hostile or corrupted file would be. The reader refuses each with
// a SchemaError that names the file and the dataset.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/trajectory.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dembench_hostile_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string digest_of(const std::string& text) {
  Case c;
  c.source_text = text;
  return c.sha256();
}

// Every value plausible: the reader must accept it (checked below).
Trajectory good(std::size_t n = 4, std::size_t frames = 3) {
  Trajectory t;
  t.header.engine = "test";
  t.header.engine_version = "1";
  t.header.case_name = "hostile";
  t.header.case_text = "[case]\nname = \"hostile\"\n";
  t.header.case_sha256 = digest_of(t.header.case_text);
  t.box = {0.09, 0.054, true, true, -0.001, 0.2};
  t.particles.material_names = {"acetate", "steel"};
  for (std::size_t i = 0; i < n; ++i) {
    t.particles.id.push_back(static_cast<std::int64_t>(i));
    t.particles.kind.push_back(static_cast<ParticleKind>(i % 4));
    t.particles.radius.push_back(0.004);
    t.particles.density.push_back(1300.0);
    t.particles.material.push_back(static_cast<std::int32_t>(i % 2));
  }
  for (std::size_t f = 0; f < frames; ++f) {
    Frame fr;
    fr.time = 0.1 * static_cast<double>(f);
    for (std::size_t i = 0; i < n; ++i) {
      fr.position.emplace_back(0.01 * static_cast<double>(i), 0.02, 0.0);
      fr.velocity.emplace_back(0.1, 0.0, 0.0);
      fr.angular_velocity.emplace_back(0.0, 0.0, 1.0);
    }
    t.frames.push_back(fr);
    ContactList c;
    c.pair.push_back({0, 1});
    c.overlap.push_back(1e-5);
    c.force_normal.emplace_back(0.0, 1.0, 0.0);
    c.force_tangential.emplace_back(0.1, 0.0, 0.0);
    t.contacts.push_back(c);
  }
  for (int s = 0; s < 4; ++s)
    t.walls.push_back({0.05 * s, Vec3(0, 0.15, 0), Vec3(0.1, -1.0, 0), Vec3(-0.1, 1.1, 0)});
  t.timing = {1000, 1e-5, 2.5, 0.6, 1, 1};
  return t;
}

fs::path written(const std::string& name, const Trajectory& t) {
  const auto p = scratch(name);
  write_trajectory(p, t);
  return p;
}

std::string error_of(const fs::path& p) {
  try {
    (void)read_trajectory(p);
  } catch (const SchemaError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const fs::path& p, const std::string& dataset) {
  const auto msg = error_of(p);
  EXPECT_NE(msg.find(p.string()), std::string::npos) << "no file name in: " << msg;
  EXPECT_NE(msg.find(dataset), std::string::npos) << "no '" << dataset << "' in: " << msg;
}

void patch(const fs::path& p, const std::function<void(hid_t)>& edit) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}

// Sets element `index` (row-major over the whole dataset) of a numeric dataset.
template <class T>
void set_element(hid_t f, const char* name, hid_t mem_type, hsize_t index, T value) {
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  v.at(index) = value;
  H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
}

// Replaces a dataset by one of zeros of another shape.
void replace_dataset(hid_t f, const char* name, std::vector<hsize_t> dims) {
  H5Ldelete(f, name, H5P_DEFAULT);
  hsize_t count = 1;
  for (auto d : dims) count *= d;
  const std::vector<double> zeros(count, 0.0);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d = H5Dcreate2(f, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
  H5Dclose(d);
  H5Sclose(space);
}

void set_case_text(hid_t f, const std::string& text) {
  H5Ldelete(f, "case", H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t d = H5Dcreate2(f, "case", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Tclose(type);
}

}  // namespace

TEST(TrajectoryHostile, GoodFileIsRead) {
  const auto p = written("good.h5", good());
  EXPECT_EQ(error_of(p), "");
}

TEST(TrajectoryHostile, CaseDigestMismatchNamesBothDigests) {
  auto t = good();
  const std::string claimed(64, 'a');
  t.header.case_sha256 = claimed;
  const auto p = written("digest.h5", t);
  const auto msg = error_of(p);
  EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("case_sha256"), std::string::npos) << msg;
  EXPECT_NE(msg.find(claimed), std::string::npos) << msg;
  EXPECT_NE(msg.find(digest_of(t.header.case_text)), std::string::npos) << msg;
}

TEST(TrajectoryHostile, CaseTextEditedAfterWritingIsRefused) {
  const auto p = written("case_edited.h5", good());
  patch(p, [](hid_t f) { set_case_text(f, "[case]\nname = \"other\"\n"); });
  expect_refused(p, "/case");
}

// No digest is no claim: consumers hash the case text themselves.
TEST(TrajectoryHostile, EmptyDigestIsAccepted) {
  auto t = good();
  t.header.case_sha256.clear();
  EXPECT_EQ(error_of(written("no_digest.h5", t)), "");
}

TEST(TrajectoryHostile, NonIncreasingFrameTimesAreRefused) {
  auto reversed = good();
  std::reverse(reversed.frames.begin(), reversed.frames.end());
  expect_refused(written("reversed.h5", reversed), "/frames/time");
  auto repeated = good();
  repeated.frames[2].time = repeated.frames[1].time;
  expect_refused(written("repeated.h5", repeated), "/frames/time");
}

TEST(TrajectoryHostile, NonFiniteFrameTimeIsRefused) {
  auto t = good();
  t.frames[1].time = kNaN;
  expect_refused(written("time_nan.h5", t), "/frames/time");
}

TEST(TrajectoryHostile, NonPositiveOrNonFiniteRadiusIsRefused) {
  for (const double r : {0.0, -0.004, kNaN, kInf}) {
    auto t = good();
    t.particles.radius[2] = r;
    expect_refused(written("radius.h5", t), "/particles/radius");
  }
}

TEST(TrajectoryHostile, NonPositiveOrNonFiniteDensityIsRefused) {
  for (const double rho : {0.0, -1300.0, kNaN}) {
    auto t = good();
    t.particles.density[1] = rho;
    expect_refused(written("density.h5", t), "/particles/density");
  }
}

TEST(TrajectoryHostile, NonFiniteFrameValuesAreRefused) {
  auto pos = good();
  pos.frames[2].position[3].y() = kNaN;
  expect_refused(written("pos_nan.h5", pos), "/frames/position");
  auto vel = good();
  vel.frames[0].velocity[1].x() = kInf;
  expect_refused(written("vel_inf.h5", vel), "/frames/velocity");
  auto ang = good();
  ang.frames[1].angular_velocity[0].z() = -kInf;
  expect_refused(written("ang_inf.h5", ang), "/frames/angular_velocity");
}

TEST(TrajectoryHostile, NonFiniteOrUnorderedWallSamplesAreRefused) {
  auto force = good();
  force.walls[2].top_force.y() = kNaN;
  expect_refused(written("wall_force.h5", force), "/walls/top_force");
  auto bottom = good();
  bottom.walls[0].bottom_force.x() = kInf;
  expect_refused(written("wall_bottom.h5", bottom), "/walls/bottom_force");
  auto top = good();
  top.walls[1].top_position.y() = kNaN;
  expect_refused(written("wall_top.h5", top), "/walls/top_position");
  auto time = good();
  std::swap(time.walls[1].time, time.walls[2].time);
  expect_refused(written("wall_time.h5", time), "/walls/time");
}

TEST(TrajectoryHostile, NonFiniteContactValuesAreRefused) {
  auto overlap = good();
  overlap.contacts[1].overlap[0] = kNaN;
  expect_refused(written("overlap.h5", overlap), "/contacts/overlap");
  auto force = good();
  force.contacts[2].force_normal[0].y() = kInf;
  expect_refused(written("contact_force.h5", force), "/contacts/force_normal");
}

TEST(TrajectoryHostile, NonFiniteBoxIsRefused) {
  auto t = good();
  t.box.lx = kNaN;
  expect_refused(written("box.h5", t), "/box");
  auto y = good();
  y.box.y_max = kInf;
  expect_refused(written("box_y.h5", y), "/box");
}

// Guards: the reader checked these before issue #17; a hostile file reaches
// them only by patching, since the writer's types and checks keep them out.
TEST(TrajectoryHostile, PatchedKindMaterialAndShapesAreRefused) {
  const auto kind = written("kind.h5", good());
  patch(kind, [](hid_t f) { set_element<signed char>(f, "particles/kind", H5T_NATIVE_SCHAR, 1, 9); });
  expect_refused(kind, "/particles/kind");
  const auto material = written("material.h5", good());
  patch(material, [](hid_t f) { set_element<int>(f, "particles/material", H5T_NATIVE_INT, 0, 5); });
  expect_refused(material, "/particles/material");
  const auto frames = written("frame_shape.h5", good());
  patch(frames, [](hid_t f) { replace_dataset(f, "frames/velocity", {2, 4, 3}); });
  expect_refused(frames, "frames/velocity");
  const auto walls = written("wall_shape.h5", good());
  patch(walls, [](hid_t f) { replace_dataset(f, "walls/bottom_force", {3, 3}); });
  expect_refused(walls, "walls/bottom_force");
}

TEST(TrajectoryHostile, PatchedContactOffsetsAndPairsAreRefused) {
  const auto decreasing = written("offset_down.h5", good());
  patch(decreasing, [](hid_t f) { set_element<long long>(f, "contacts/offset", H5T_NATIVE_LLONG, 2, 0); });
  expect_refused(decreasing, "/contacts/offset");
  const auto past_end = written("offset_past.h5", good());
  patch(past_end, [](hid_t f) { set_element<long long>(f, "contacts/offset", H5T_NATIVE_LLONG, 3, 9); });
  expect_refused(past_end, "/contacts/offset");
  const auto pair = written("pair.h5", good());
  patch(pair, [](hid_t f) { set_element<long long>(f, "contacts/pair", H5T_NATIVE_LLONG, 1, 40); });
  expect_refused(pair, "/contacts/pair");
}
