// `dembench extract` streams (issue #18, part 4): its peak memory must not
// grow with the trajectory's length. The command runs as a child process on
// a short and a long synthetic run of the same cell, and the difference of
// the children's peak resident sets (wait4's ru_maxrss) is bounded: the long
// run's frames and contacts, held whole, would exceed the bound many times.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/trajectory.hpp"
#include "synthetic.hpp"

extern char** environ;

namespace fs = std::filesystem;
namespace dv = dembench::validation;

namespace {

constexpr long kBoundKiB = 16 * 1024;

// Peak resident set (KiB) of `dembench extract FILE -q -o OUT`; fails the
// test unless the command succeeds.
long extract_peak_kib(const fs::path& file) {
  const std::string exe = DEMBENCH_EXE;
  std::vector<std::string> args{exe, "extract", file.string(), "-q", "-o",
                                fs::path(file).replace_extension(".obs.json").string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int started = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(started, 0) << exe;
  if (started != 0) return -1;
  int status = 0;
  rusage usage{};
  EXPECT_EQ(wait4(pid, &status, 0, &usage), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "dembench extract " << file;
  return usage.ru_maxrss;
}

// `frames` frames that cycle through base's (times running on), with its
// contacts and its wall samples likewise, written as an engine writes them:
// one frame at a time, so this process never holds the long run either.
// Returns the bytes its frames and contacts take in memory.
double write_cycled(const fs::path& file, const dembench::Trajectory& base, std::size_t frames) {
  dembench::TrajectoryWriter w(file, base.header, base.box, base.particles);
  const std::size_t k = base.frames.size();
  const double dt = base.frames[1].time - base.frames[0].time;
  const double period = dt * static_cast<double>(k);
  const std::size_t walls_per_frame = base.walls.size() / k;
  double bytes = 0.0;
  for (std::size_t j = 0; j < frames; ++j) {
    const double shift = period * static_cast<double>(j / k);
    dembench::Frame f = base.frames[j % k];
    f.time += shift;
    w.append_frame(f, &base.contacts[j % k]);
    for (std::size_t m = 0; m < walls_per_frame; ++m) {
      dembench::WallSample s = base.walls[(j % k) * walls_per_frame + m];
      s.time += shift;
      w.append_walls(s);
    }
    bytes += 72.0 * static_cast<double>(f.position.size() + base.contacts[j % k].size());
  }
  w.set_timing(base.timing);
  w.close();
  return bytes;
}

}  // namespace

TEST(ExtractMemory, PeakMemoryDoesNotGrowWithTheTrajectory) {
  const fs::path dir = fs::path(DEMBENCH_BINARY_DIR) / ("extract_memory_tmp_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const dembench::Case c = dembench::load_case(fs::path(DEMBENCH_SOURCE_DIR) / "cases" / "shear_quick.toml");
  dv::testing::SyntheticShear s;
  s.t0 = dembench::derive(c).preshear_time;
  s.frames = 12;
  s.frame_dt = 0.01;
  s.bed_particles = 800;
  s.contacts = true;
  s.rho_heavy = 7900.0;
  auto base = dv::testing::make_shear_trajectory(s);
  base.header.case_text = c.source_text;
  base.header.case_name = c.name;
  base.header.case_sha256 = c.sha256();

  const double short_bytes = write_cycled(dir / "short.h5", base, s.frames);
  const double long_bytes = write_cycled(dir / "long.h5", base, 300);
  base = {};
  // The test means something only if the long run, held whole, is far
  // beyond the bound.
  ASSERT_GT(long_bytes - short_bytes, 4.0 * 1024.0 * static_cast<double>(kBoundKiB));
  const long short_peak = extract_peak_kib(dir / "short.h5");
  const long long_peak = extract_peak_kib(dir / "long.h5");
  EXPECT_LT(long_peak - short_peak, kBoundKiB)
      << "peak " << long_peak << " KiB on 300 frames against " << short_peak << " KiB on "
      << s.frames << "; the 300 frames hold " << long_bytes / 1024.0 << " KiB";
  fs::remove_all(dir);
}
