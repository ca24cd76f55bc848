// The command line as a hostile but fair user drives it (issue #17): the
// real dembench executable, each case one reproduction of a defect. Every
// run here is refused before any simulation, so each takes milliseconds.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dembench/subprocess.hpp"
#include "wait_policy.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

const fs::path kSource = DEMBENCH_SOURCE_DIR;
const fs::path kCollision = kSource / "cases/collisions/head_on_glass.toml";

struct Outcome {
  int status = -1;
  std::string output;
};

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dembench_cli_hostile_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Outcome run_cli(const std::vector<std::string>& args, const fs::path& dir) {
  ProcessSpec spec;
  spec.argv = {DEMBENCH_EXE};
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  spec.work_dir = dir;
  spec.log = dir / "dembench.log";
  fs::remove(spec.log);
  spec.timeout = std::chrono::seconds(120);
  const ProcessResult r = run_process(spec);
  std::ifstream in(spec.log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {r.timed_out || r.signalled ? -1 : r.exit_code, ss.str()};
}

std::string text_of(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool no_partials(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".partial") return false;
  return true;
}

}  // namespace

// 1: `-o /dev/null` used to replace the device with a regular file. A FIFO
// stands in for the device, so a regression cannot harm the machine.
TEST(CliHostile, OutputThatIsNotARegularFileIsRefusedBeforeTheRun) {
  const fs::path d = scratch("fifo");
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0644), 0);
  const auto o = run_cli({"run", kCollision.string(), "--engine", "reference", "-o", "pipe"}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("not a regular file"), std::string::npos) << o.output;
  EXPECT_TRUE(fs::is_fifo(d / "pipe"));
  EXPECT_TRUE(no_partials(d));
}

// 13: a folder as -o failed only after the whole run; -o "" left ./.partial.
TEST(CliHostile, FolderOrEmptyOutputIsRefusedBeforeTheRun) {
  const fs::path d = scratch("folder");
  fs::create_directories(d / "out");
  auto o = run_cli({"run", kCollision.string(), "--engine", "reference", "-o", "out"}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("is a folder, not a file"), std::string::npos) << o.output;
  o = run_cli({"run", kCollision.string(), "--engine", "reference", "-o", ""}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("the output path is empty"), std::string::npos) << o.output;
  EXPECT_TRUE(no_partials(d));
}

// 3: `run self.toml -o self.toml` overwrote the case.
TEST(CliHostile, OutputThatIsAnInputIsRefused) {
  const fs::path d = scratch("self");
  fs::copy_file(kCollision, d / "self.toml");
  const std::string before = text_of(d / "self.toml");
  const auto o = run_cli({"run", "self.toml", "--engine", "reference", "-o", "./sub/../self.toml"}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("is also an input"), std::string::npos) << o.output;
  EXPECT_EQ(text_of(d / "self.toml"), before);
}

// 3: `extract t.h5 -o t.h5` replaced the trajectory with JSON.
TEST(CliHostile, ExtractOverItsOwnTrajectoryIsRefused) {
  const fs::path d = scratch("extract_self");
  ASSERT_EQ(run_cli({"run", kCollision.string(), "--engine", "reference", "-o", "t.h5"}, d).status, 0);
  const std::string before = text_of(d / "t.h5");
  const auto o = run_cli({"extract", "t.h5", "-o", "t.h5"}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("is also an input"), std::string::npos) << o.output;
  EXPECT_EQ(text_of(d / "t.h5"), before);
}

// 13: an unknown subcommand printed "A subcommand is required"; CLI11's
// exit codes 105 and 106 were undocumented; ranges read "Value 0 not in
// range 0.000000 to 1797...".
TEST(CliHostile, UsageErrorsNameTheirCauseAndExitWithTwo) {
  const fs::path d = scratch("usage");
  auto o = run_cli({"frobnicate"}, d);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("'frobnicate' is not a dembench command"), std::string::npos) << o.output;
  o = run_cli({"bench", "--steps", "0"}, d);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("must be greater than 0, not 0"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("1797"), std::string::npos) << o.output;
  o = run_cli({"run", kCollision.string(), "--engine", "reference", "-o", "x.h5", "--timeout", "-1"}, d);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("must be 0 or more"), std::string::npos) << o.output;
}

// #20's closing note: a bad `early-stop --target` exited 1, as a failure of
// the suite, not 2, as a wrong command line.
TEST(CliHostile, EarlyStopTargetsAreCheckedWhereRead) {
  const fs::path d = scratch("targets");
  for (const std::string bad :
       {"mu_eff", "mu_eff=0", "mu_eff=-0.1", "mu_eff=0.05x", "speed=0.05", "packing_fraction=nan"}) {
    const auto o = run_cli({"early-stop", d.string(), "--target", bad}, d);
    EXPECT_EQ(o.status, 2) << bad << ": " << o.output;
    EXPECT_NE(o.output.find("must be NAME=REL"), std::string::npos) << bad << ": " << o.output;
  }
}

// 12: `bench --sizes 0` and `--sizes -5` were ignored.
TEST(CliHostile, BenchSizesMustBePositive) {
  const fs::path d = scratch("sizes");
  for (const std::string bad : {"0", "-5", "1e3x"}) {
    const auto o = run_cli({"bench", "--engines", "reference", "--sizes", "1000," + bad}, d);
    EXPECT_EQ(o.status, 2) << bad << ": " << o.output;
    EXPECT_NE(o.output.find("--sizes"), std::string::npos) << o.output;
  }
}

// 12: `verify --tests 99` printed "0 of 0 checks pass" with exit 0.
TEST(CliHostile, VerifyRefusesATestTheSuiteDoesNotHave) {
  const fs::path d = scratch("verify");
  const auto o = run_cli({"verify", "--engines", "reference", "--tests", "99", "-o", (d / "v").string()}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("has no test 99"), std::string::npos) << o.output;
}

// 13: a symbolic link loop was reported as "does not exist".
TEST(CliHostile, InputLinkLoopIsCalledALoop) {
  const fs::path d = scratch("loop");
  fs::create_symlink("b.toml", d / "a.toml");
  fs::create_symlink("a.toml", d / "b.toml");
  const auto o = run_cli({"check-case", "a.toml"}, d);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("symbolic link loop"), std::string::npos) << o.output;
}

// 13: `bench --check` on broken JSON said "internal error: [json.exception...]".
TEST(CliHostile, BrokenJsonIsNamed) {
  const fs::path d = scratch("json");
  std::ofstream(d / "broken.json") << "{\"schema\": ";
  const auto o = run_cli({"bench", "--from", "broken.json"}, d);
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("broken.json: not valid JSON"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("internal error"), std::string::npos) << o.output;
}

// 10: the wait policy follows the free cores (the restart itself is
// exercised by every threaded run of the executable).
TEST(WaitPolicy, PassiveWhenThreadsOutnumberTheFreeCores) {
  EXPECT_EQ(dembench::cli::wanted_wait_policy(1, 0), "");
  EXPECT_EQ(dembench::cli::wanted_wait_policy(2, 2), "");
  EXPECT_EQ(dembench::cli::wanted_wait_policy(2, 1), "passive");
  EXPECT_EQ(dembench::cli::wanted_wait_policy(4, 2), "passive");
  EXPECT_EQ(dembench::cli::wanted_wait_policy(8, 13), "");
  const char* argv[] = {"dembench", "campaign", "x.toml", "--threads", "3", "--threads=5", "--threads", "junk"};
  EXPECT_EQ(dembench::cli::requested_threads(8, argv), 5);
  const char* none[] = {"dembench", "run"};
  EXPECT_EQ(dembench::cli::requested_threads(2, none), 1);
}
