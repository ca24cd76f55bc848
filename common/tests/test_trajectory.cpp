// Round trip of every dataset of the common trajectory, and the clear errors
// for files that are truncated, of another version, or missing a dataset.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <random>

#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/trajectory.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

// A folder of this process's own. Emptied on first use: a process id is
// reused, and a partial file another run left there (a killed writer's, by
// design) made the partial-file counts below 2 instead of 1.
fs::path scratch(const std::string& name) {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("dembench_traj_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir / name;
}

Trajectory sample(std::size_t n = 5, std::size_t frames = 3) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  Trajectory t;
  // The digest is the case text's own: the reader refuses any other.
  t.header = {"test", "1.2.3", "sample",
              "d18fbd49020e5ca4690fddacf6145ee0cbced4374dd05daed6e237b3faf58e56",
              "[case]\nname = \"sample\"\n", ""};
  t.box = {0.09, 0.054, true, true, -0.001, 0.2};
  t.particles.material_names = {"acetate", "steel"};
  for (std::size_t i = 0; i < n; ++i) {
    t.particles.id.push_back(static_cast<std::int64_t>(100 + i));
    t.particles.kind.push_back(static_cast<ParticleKind>(i % 4));
    t.particles.radius.push_back(0.004 + 0.0001 * static_cast<double>(i));
    t.particles.density.push_back(i % 2 == 0 ? 1300.0 : 7900.0);
    t.particles.material.push_back(static_cast<std::int32_t>(i % 2));
  }
  for (std::size_t f = 0; f < frames; ++f) {
    Frame fr;
    fr.time = 0.1 * static_cast<double>(f);
    for (std::size_t i = 0; i < n; ++i) {
      fr.position.emplace_back(u(rng), u(rng), u(rng));
      fr.velocity.emplace_back(u(rng), u(rng), u(rng));
      fr.angular_velocity.emplace_back(u(rng), u(rng), u(rng));
    }
    t.frames.push_back(fr);
    ContactList c;
    for (std::size_t k = 0; k < f; ++k) {  // 0, 1, 2 contacts: an empty frame included
      c.pair.push_back({static_cast<std::int64_t>(k), static_cast<std::int64_t>(k + 1)});
      c.overlap.push_back(1e-5 * static_cast<double>(k + 1));
      c.force_normal.emplace_back(u(rng), u(rng), u(rng));
      c.force_tangential.emplace_back(u(rng), u(rng), u(rng));
    }
    t.contacts.push_back(c);
  }
  for (int s = 0; s < 4; ++s)
    t.walls.push_back({0.05 * s, Vec3(0, 0.15 + 0.001 * s, 0), Vec3(0.1 * s, -1.0, 0), Vec3(-0.1, 1.1, 0.01)});
  t.timing = {1234, 1e-5, 2.5, 0.6, 2, 1};
  return t;
}

void expect_equal(const Trajectory& a, const Trajectory& b) {
  EXPECT_EQ(a.header.engine, b.header.engine);
  EXPECT_EQ(a.header.engine_version, b.header.engine_version);
  EXPECT_EQ(a.header.case_name, b.header.case_name);
  EXPECT_EQ(a.header.case_sha256, b.header.case_sha256);
  EXPECT_EQ(a.header.case_text, b.header.case_text);
  EXPECT_FALSE(b.header.created_utc.empty());
  EXPECT_EQ(a.box.lx, b.box.lx);
  EXPECT_EQ(a.box.lz, b.box.lz);
  EXPECT_EQ(a.box.periodic_x, b.box.periodic_x);
  EXPECT_EQ(a.box.y_min, b.box.y_min);
  EXPECT_EQ(a.box.y_max, b.box.y_max);
  EXPECT_EQ(a.particles.id, b.particles.id);
  EXPECT_EQ(a.particles.kind, b.particles.kind);
  EXPECT_EQ(a.particles.radius, b.particles.radius);
  EXPECT_EQ(a.particles.density, b.particles.density);
  EXPECT_EQ(a.particles.material, b.particles.material);
  EXPECT_EQ(a.particles.material_names, b.particles.material_names);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    EXPECT_EQ(a.frames[f].time, b.frames[f].time);
    EXPECT_EQ(a.frames[f].position, b.frames[f].position);
    EXPECT_EQ(a.frames[f].velocity, b.frames[f].velocity);
    EXPECT_EQ(a.frames[f].angular_velocity, b.frames[f].angular_velocity);
    EXPECT_EQ(a.contacts[f].pair, b.contacts[f].pair);
    EXPECT_EQ(a.contacts[f].overlap, b.contacts[f].overlap);
    EXPECT_EQ(a.contacts[f].force_normal, b.contacts[f].force_normal);
    EXPECT_EQ(a.contacts[f].force_tangential, b.contacts[f].force_tangential);
  }
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t s = 0; s < a.walls.size(); ++s) {
    EXPECT_EQ(a.walls[s].time, b.walls[s].time);
    EXPECT_EQ(a.walls[s].top_position, b.walls[s].top_position);
    EXPECT_EQ(a.walls[s].top_force, b.walls[s].top_force);
    EXPECT_EQ(a.walls[s].bottom_force, b.walls[s].bottom_force);
  }
  EXPECT_EQ(a.timing.steps, b.timing.steps);
  EXPECT_EQ(a.timing.dt, b.timing.dt);
  EXPECT_EQ(a.timing.loop_seconds, b.timing.loop_seconds);
  EXPECT_EQ(a.timing.startup_seconds, b.timing.startup_seconds);
  EXPECT_EQ(a.timing.threads, b.timing.threads);
  EXPECT_EQ(a.timing.ranks, b.timing.ranks);
}

std::string error_of(const fs::path& p) {
  try {
    (void)read_trajectory(p);
  } catch (const SchemaError& e) {
    return e.what();
  }
  return "";
}

// Rewrites one root attribute or deletes one object of a good file.
void tamper(const fs::path& p, const std::function<void(hid_t)>& edit) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  edit(f);
  H5Fclose(f);
}

}  // namespace

TEST(Trajectory, RoundTripsEveryDataset) {
  const auto t = sample();
  const auto p = scratch("roundtrip.h5");
  write_trajectory(p, t);
  EXPECT_TRUE(fs::exists(p));
  EXPECT_TRUE(partial_files_of(p).empty());
  expect_equal(t, read_trajectory(p));
  TrajectoryReader r(p);
  EXPECT_EQ(r.frame_count(), 3u);
  EXPECT_EQ(r.frame_times(), (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(r.contacts(0).size(), 0u);
  EXPECT_EQ(r.contacts(2).size(), 2u);
}

TEST(Trajectory, StreamingWriterMatchesWholeWriter) {
  const auto t = sample(7, 4);
  const auto p = scratch("stream.h5");
  {
    TrajectoryWriter w(p, t.header, t.box, t.particles);
    for (std::size_t f = 0; f < t.frames.size(); ++f) {
      w.append_frame(t.frames[f], &t.contacts[f]);
      w.append_walls(t.walls[f]);
    }
    w.set_timing(t.timing);
    EXPECT_FALSE(fs::exists(p));  // not under its final name before close
    w.close();
  }
  auto back = read_trajectory(p);
  EXPECT_EQ(back.walls.size(), 4u);
  EXPECT_EQ(back.frames.back().position, t.frames.back().position);
}

TEST(Trajectory, OneFrameStateRoundTrips) {
  auto t = sample(4, 1);
  const auto p = scratch("state.h5");
  write_trajectory(p, t);
  const auto s = read_state(p);
  EXPECT_EQ(s.frames.size(), 1u);
  const auto p2 = scratch("notstate.h5");
  write_trajectory(p2, sample(4, 2));
  EXPECT_THROW((void)read_state(p2), SchemaError);
}

TEST(Trajectory, WriterKilledBeforeCloseLeavesOnlyPartial) {
  const auto p = scratch("killed.h5");
  fs::remove(p);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const auto t = sample();
    TrajectoryWriter w(p, t.header, t.box, t.particles);
    w.append_frame(t.frames[0], &t.contacts[0]);
    raise(SIGKILL);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(partial_files_of(p).size(), 1U);
  const auto msg = error_of(p);
  EXPECT_NE(msg.find("did not finish"), std::string::npos) << msg;
}

TEST(Trajectory, DestroyedWithoutCloseLeavesOnlyPartial) {
  const auto p = scratch("unclosed.h5");
  fs::remove(p);
  {
    const auto t = sample();
    TrajectoryWriter w(p, t.header, t.box, t.particles);
    w.append_frame(t.frames[0]);
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(partial_files_of(p).size(), 1U);
}

TEST(Trajectory, TruncatedFileGivesAClearError) {
  const auto p = scratch("truncated.h5");
  write_trajectory(p, sample(50, 5));
  fs::resize_file(p, fs::file_size(p) / 3);
  const auto msg = error_of(p);
  EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
  EXPECT_FALSE(msg.empty());
}

TEST(Trajectory, NotHdf5GivesAClearError) {
  const auto p = scratch("text.h5");
  std::ofstream(p) << "not hdf5";
  EXPECT_NE(error_of(p).find("not a readable HDF5 file"), std::string::npos);
}

TEST(Trajectory, UnknownVersionIsRejected) {
  const auto p = scratch("version.h5");
  write_trajectory(p, sample());
  tamper(p, [](hid_t f) {
    H5Adelete(f, "schema_version");
    const hsize_t two = 2;
    const int v[2] = {2, 0};
    const hid_t space = H5Screate_simple(1, &two, nullptr);
    const hid_t a = H5Acreate2(f, "schema_version", H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT, v);
    H5Aclose(a);
    H5Sclose(space);
  });
  const auto msg = error_of(p);
  EXPECT_NE(msg.find("schema_version 2.0"), std::string::npos) << msg;
}

TEST(Trajectory, MissingDatasetIsNamed) {
  const auto p = scratch("missing.h5");
  write_trajectory(p, sample());
  tamper(p, [](hid_t f) { H5Ldelete(f, "frames/velocity", H5P_DEFAULT); });
  const auto msg = error_of(p);
  EXPECT_NE(msg.find("'frames/velocity' is missing"), std::string::npos) << msg;
}

TEST(Trajectory, InconsistentShapeIsNamed) {
  const auto p = scratch("shape.h5");
  write_trajectory(p, sample());
  tamper(p, [](hid_t f) {
    H5Ldelete(f, "particles/radius", H5P_DEFAULT);
    const hsize_t n = 3;
    const double r[3] = {1, 2, 3};
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, "particles/radius", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r);
    H5Dclose(d);
    H5Sclose(space);
  });
  const auto msg = error_of(p);
  EXPECT_NE(msg.find("particles/radius' has shape 3 where 5 is required"), std::string::npos) << msg;
}

TEST(Trajectory, WriterRejectsMismatchedFrames) {
  auto t = sample();
  t.frames[1].velocity.pop_back();
  EXPECT_THROW(write_trajectory(scratch("bad.h5"), t), SchemaError);
}
