#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"

namespace fs = std::filesystem;
using namespace dembench;

TEST(Subprocess, RunsAnArgumentVectorIntoItsLog) {
  const fs::path dir = fs::temp_directory_path() / "dembench_subprocess";
  fs::remove_all(dir);
  ProcessSpec spec;
  spec.argv = {"sh", "-c", "echo \"$0 $DEMBENCH_X\"; pwd; exit 3", "a b"};  // "a b" stays one argument
  spec.work_dir = dir / "run";
  spec.log = dir / "run" / "log.txt";
  spec.env = {{"DEMBENCH_X", "y"}};
  const auto r = run_process(spec);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(r.timed_out);
  const auto log = tail_lines(spec.log, 5);
  EXPECT_NE(log.find("a b y"), std::string::npos) << log;
  EXPECT_NE(log.find((dir / "run").string()), std::string::npos) << log;
}

TEST(Subprocess, TimeoutKillsTheProcessGroup) {
  ProcessSpec spec;
  spec.argv = {"sh", "-c", "sleep 30 & sleep 30"};
  spec.timeout = std::chrono::seconds(1);
  const auto r = run_process(spec);
  EXPECT_TRUE(r.timed_out);
  EXPECT_LT(r.wall_seconds, 5.0);
}

TEST(Subprocess, MissingExecutableIsAnEngineError) {
  ProcessSpec spec;
  spec.argv = {"dembench-no-such-program"};
  EXPECT_THROW(run_process(spec), EngineError);
  EXPECT_FALSE(capture_output({"dembench-no-such-program"}).has_value());
  EXPECT_TRUE(find_executable("dembench-no-such-program").empty());
  EXPECT_FALSE(find_executable("sh").empty());
}

TEST(Subprocess, CaptureOutput) {
  const auto out = capture_output({"sh", "-c", "echo hello; echo err >&2"});
  ASSERT_TRUE(out.has_value());
  EXPECT_NE(out->find("hello"), std::string::npos);
  EXPECT_NE(out->find("err"), std::string::npos);
}
