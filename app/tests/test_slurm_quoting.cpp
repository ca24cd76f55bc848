// Issue #17: `--emit slurm` quotes every path it writes. The campaign is
// emitted into a folder whose name holds spaces, ';', '$(...)', backticks,
// quotes and '&', with a dembench stand-in whose path is as hostile; then
// every generated script is really run by bash (the array scripts once per
// task, submit.sh with an sbatch stand-in), and nothing but the stand-ins
// may have run: no marker file appears, and each stand-in received the paths
// intact as single arguments.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_layout.hpp"
#include "campaign_runner.hpp"
#include "dembench/error.hpp"
#include "dembench/subprocess.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

// Each marker is what one kind of injection would create, in whatever
// folder the shell runs in.
const char* kHostile = "sl urm;touch PWNED1;$(touch PWNED2)`touch PWNED3`'q'\"d\"&touch PWNED4&x";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_script(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  fs::permissions(p, fs::perms::owner_all);
}

std::vector<std::string> markers_under(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().rfind("PWNED", 0) == 0) found.push_back(e.path().string());
  return found;
}

std::size_t count_lines(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

struct SlurmFixture : ::testing::Test {
  fs::path top = fs::temp_directory_path() / ("dembench_slurm_quoting_" + std::to_string(::getpid()));
  fs::path root = top / kHostile;
  fs::path args_log = top / "args.log";
  fs::path fake_bin = top / "bin";
  void SetUp() override {
    fs::remove_all(top);
    fs::create_directories(root / "in");
    fs::create_directories(fake_bin);
    fs::copy_file(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml", root / "in" / "base.toml");
    std::ofstream(root / "in" / "c.toml") << "[campaign]\nname = \"q\"\nbase = \"base.toml\"\n[[sweep]]\n"
                                             "name = \"s\"\n[sweep.vary]\n\"driving.top_velocity\" = [1.0, 2.0]\n";
    // The stand-ins log one argument a line and run nothing.
    const std::string logger = "#!/bin/bash\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> \"$ARGS_LOG\"\n";
    write_script(root / "fake dembench", logger);
    write_script(fake_bin / "sbatch", logger + "echo 42\n");
  }
  void TearDown() override { fs::remove_all(top); }

  cli::CampaignOptions options() const {
    cli::CampaignOptions o;
    o.file = root / "in" / "c.toml";
    o.engines = {"reference", "liggghts"};
    o.out = root / "out";
    o.executable = root / "fake dembench";
    return o;
  }

  // Runs `script` with bash in `cwd`; returns its exit code.
  int run_bash(const fs::path& script, const fs::path& cwd, std::map<std::string, std::string> env = {}) const {
    ProcessSpec spec;
    spec.argv = {"/bin/bash", script.string()};
    spec.work_dir = cwd;
    spec.log = top / "bash.log";
    spec.env = std::move(env);
    spec.env["ARGS_LOG"] = args_log.string();
    spec.env["PATH"] = fake_bin.string() + ":" + (std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    return run_process(spec).exit_code;
  }
};

}  // namespace

TEST_F(SlurmFixture, EveryGeneratedLineRunsWithItsPathsIntactAndNothingElse) {
  const fs::path submit = cli::emit_slurm(options());
  const fs::path dir = submit.parent_path();
  const fs::path probe = top / "cwd";
  fs::create_directories(probe);
  for (const char* s : {"states.sbatch", "runs.sbatch", "report.sbatch", "submit.sh"}) {
    ProcessSpec check;
    check.argv = {"/bin/bash", "-n", (dir / s).string()};
    check.log = top / "bash_n.log";
    EXPECT_EQ(run_process(check).exit_code, 0) << s << ":\n" << slurp(dir / s) << slurp(check.log);
  }
  const std::size_t n_states = count_lines(dir / "states.txt"), n_runs = count_lines(dir / "runs.txt");
  ASSERT_EQ(n_states, 1u);
  ASSERT_EQ(n_runs, 4u);  // 2 jobs x 2 engines
  for (std::size_t i = 1; i <= n_states; ++i)
    EXPECT_EQ(run_bash(dir / "states.sbatch", probe, {{"SLURM_ARRAY_TASK_ID", std::to_string(i)}}), 0)
        << slurp(top / "bash.log");
  for (std::size_t i = 1; i <= n_runs; ++i)
    EXPECT_EQ(run_bash(dir / "runs.sbatch", probe, {{"SLURM_ARRAY_TASK_ID", std::to_string(i)}}), 0)
        << slurp(top / "bash.log");
  EXPECT_EQ(run_bash(dir / "report.sbatch", probe), 0) << slurp(top / "bash.log");
  EXPECT_EQ(run_bash(submit, probe), 0) << slurp(top / "bash.log");

  EXPECT_TRUE(markers_under(top).empty()) << markers_under(top).front();
  EXPECT_TRUE(markers_under(fs::current_path()).empty());
  // Each path reached its program as one argument, unchanged.
  const std::string args = slurp(args_log);
  const cli::CampaignLayout layout{fs::absolute(root / "out")};
  for (const fs::path& p : {layout.job_case("s-000"), layout.job_case("s-001"), layout.root / "campaign.toml",
                            layout.job("s-001", "liggghts").trajectory, layout.job("s-000", "reference").work})
    EXPECT_NE(args.find("\n" + p.string() + "\n"), std::string::npos) << p << " not among:\n" << args;
  EXPECT_NE(args.find("--output=" + (dir / "runs-%a.out").string() + "\n"), std::string::npos) << args;
  // The redirections went to the job's own log, at its hostile path.
  EXPECT_TRUE(fs::exists(layout.job("s-000", "reference").log));
  EXPECT_TRUE(fs::exists(layout.job("s-001", "liggghts").log));
}

TEST_F(SlurmFixture, AnOutputFolderWithALineBreakIsRefused) {
  auto o = options();
  o.out = root / "out\nrm -rf x";
  EXPECT_THROW((void)cli::emit_slurm(o), Error);
}
