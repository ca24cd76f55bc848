// Result files (output_file.hpp): what may be replaced, what may not, and
// writers that never share a temporary file (issue #17 items 1, 3, 5).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dembench/case.hpp"
#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/trajectory.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dembench_output_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal(const fs::path& out, const std::vector<fs::path>& inputs = {}) {
  try {
    check_output_path(out, inputs, "-o");
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

Trajectory tiny(double marker) {
  Trajectory t;
  t.header.engine = "test";
  t.header.case_text = "[case]\nname = \"tiny\"\n";
  Case c;
  c.source_text = t.header.case_text;
  t.header.case_sha256 = c.sha256();
  t.box = {1.0, 1.0, true, true, 0.0, 1.0};
  t.particles.material_names = {"m"};
  t.particles.id = {0};
  t.particles.kind = {ParticleKind::bed};
  t.particles.radius = {0.1};
  t.particles.density = {1000.0};
  t.particles.material = {0};
  Frame f;
  f.time = marker;
  f.position = {Vec3(0.5, 0.5, 0.5)};
  f.velocity = {Vec3::Zero()};
  f.angular_velocity = {Vec3::Zero()};
  t.frames = {f};
  return t;
}

}  // namespace

TEST(OutputFile, RegularOrAbsentFilesMayBeReplaced) {
  const fs::path d = scratch("ok");
  EXPECT_EQ(refusal(d / "new.h5"), "");
  EXPECT_EQ(refusal(d / "deeper/folder/new.h5"), "");
  std::ofstream(d / "old.json") << "{}";
  EXPECT_EQ(refusal(d / "old.json"), "");
  fs::create_symlink("old.json", d / "link.json");
  EXPECT_EQ(refusal(d / "link.json"), "");
}

TEST(OutputFile, DevicesFifosFoldersLoopsAndEmptyPathsAreRefused) {
  const fs::path d = scratch("bad");
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0644), 0);
  fs::create_symlink("pipe", d / "to_pipe");
  fs::create_symlink("loop_b", d / "loop_a");
  fs::create_symlink("loop_a", d / "loop_b");
  std::ofstream(d / "plain") << "x";
  EXPECT_NE(refusal("/dev/null").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal(d / "pipe").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal(d / "to_pipe").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal(d / "not_yet/../pipe").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal(d / "loop_a").find("symbolic link loop"), std::string::npos);
  EXPECT_NE(refusal(d).find("is a folder, not a file"), std::string::npos);
  EXPECT_NE(refusal(d / ".").find("names a folder"), std::string::npos);
  EXPECT_NE(refusal("").find("the output path is empty"), std::string::npos);
  EXPECT_NE(refusal(d / "plain/inside.h5").find("is not a folder"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(d / "pipe"));
}

TEST(OutputFile, AnInputIsNeverAnOutputWhateverItsSpelling) {
  const fs::path d = scratch("inputs");
  std::ofstream(d / "case.toml") << "[case]\n";
  fs::create_directories(d / "sub");
  fs::create_symlink("case.toml", d / "alias.toml");
  for (const fs::path& spelling : {d / "case.toml", d / "sub/../case.toml", d / "alias.toml", d / "./case.toml",
                               d / "not_yet/../case.toml"})
    EXPECT_NE(refusal(spelling, {d / "case.toml"}).find("is also an input"), std::string::npos) << spelling;
  EXPECT_EQ(refusal(d / "other.toml", {d / "case.toml", ""}), "");
}

TEST(OutputFile, PartialFilesAreUniqueAndCommitRefusesANonRegularTarget) {
  const fs::path d = scratch("partials");
  const fs::path a = create_partial_file(d / "r.json");
  const fs::path b = create_partial_file(d / "r.json");
  EXPECT_NE(a, b);
  EXPECT_EQ(partial_files_of(d / "r.json").size(), 2U);
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0644), 0);
  EXPECT_THROW(commit_partial_file(a, d / "pipe"), Error);
  EXPECT_TRUE(fs::is_fifo(d / "pipe"));
  EXPECT_FALSE(fs::exists(a));
  commit_partial_file(b, d / "r.json");
  EXPECT_TRUE(fs::is_regular_file(d / "r.json"));
  EXPECT_TRUE(partial_files_of(d / "r.json").empty());
}

TEST(OutputFile, AtomicTextWriteNeverTouchesADevice) {
  EXPECT_THROW(write_text_file_atomically("/dev/full", "x"), Error);
  EXPECT_TRUE(partial_files_of("/dev/full").empty());
}

// 5: two runs with the same -o shared NAME.partial; the first to finish
// renamed the other's half-written file and the other then failed.
TEST(OutputFile, TwoWritersOfOnePathEachFinishWithAWholeFile) {
  const fs::path d = scratch("race");
  const fs::path out = d / "traj.h5";
  const Trajectory ta = tiny(1.0), tb = tiny(2.0);
  TrajectoryWriter wa(out, ta.header, ta.box, ta.particles);
  TrajectoryWriter wb(out, tb.header, tb.box, tb.particles);
  wa.append_frame(ta.frames[0]);
  wb.append_frame(tb.frames[0]);
  wa.close();
  EXPECT_DOUBLE_EQ(read_trajectory(out).frames.at(0).time, 1.0);
  wb.close();
  const Trajectory last = read_trajectory(out);
  ASSERT_EQ(last.frames.size(), 1U);
  EXPECT_DOUBLE_EQ(last.frames[0].time, 2.0);
  EXPECT_TRUE(partial_files_of(out).empty());
}
