// The campaign runner as a user drives it: the real dembench executable on a
// tiny campaign with the reference engine — killed mid-job and resumed, and
// with a job whose engine fails.
#include <gtest/gtest.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "dembench/subprocess.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

const fs::path kData = fs::path(DEMBENCH_SOURCE_DIR) / "app/tests/data";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dembench_campaign_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

std::vector<std::string> campaign_argv(const fs::path& campaign, const fs::path& out) {
  return {DEMBENCH_EXE, "campaign", campaign.string(), "--engines", "reference", "-j", "1",
          "-o", out.string(), "--no-figures", "--timeout", "300"};
}

int count_done(const fs::path& out) {
  int n = 0;
  if (!fs::exists(out / "jobs")) return 0;
  for (const auto& e : fs::recursive_directory_iterator(out / "jobs"))
    if (e.path().filename() == "status.json") {
      std::ifstream in(e.path());
      n += nlohmann::json::parse(in).value("status", "") == "done" ? 1 : 0;
    }
  return n;
}

}  // namespace

TEST(CampaignRunner, KilledMidJobResumesExactlyTheMissingJobs) {
  const fs::path out = fresh_dir("kill");
  const auto argv = campaign_argv(kData / "tiny_campaign.toml", out);
  // Start the campaign and SIGKILL it once one job is done and the next runs.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execv(a[0], a.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  bool killed = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (count_done(out) >= 1) {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the next job
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(killed) << "the campaign finished or stalled before it could be killed";
  const int done_before = count_done(out);
  ASSERT_GE(done_before, 1);
  ASSERT_LT(done_before, 4);
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  ProcessSpec spec;
  spec.argv = argv;
  spec.log = out / "rerun.log";
  spec.timeout = std::chrono::seconds(600);
  const auto r = run_process(spec);
  ASSERT_FALSE(r.timed_out);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << tail_lines(spec.log, 30);
  const auto s = summary(out);
  std::map<std::string, int> seen;
  int skipped = 0, done = 0;
  for (const auto& j : s["jobs"]) {
    seen[j["job"].get<std::string>() + "/" + j["engine"].get<std::string>()]++;
    skipped += j["status"] == "skipped" ? 1 : 0;
    done += j["status"] == "done" ? 1 : 0;
  }
  EXPECT_EQ(seen.size(), 4u);
  for (const auto& [k, n] : seen) EXPECT_EQ(n, 1) << k;
  EXPECT_EQ(skipped, done_before);
  EXPECT_EQ(done, 4 - done_before);
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".partial") << e.path();
}

TEST(CampaignRunner, AFailingJobIsReportedAndTheOthersFinish) {
  const fs::path out = fresh_dir("fail");
  ProcessSpec spec;
  spec.argv = campaign_argv(kData / "failing_campaign.toml", out);
  spec.log = fresh_dir("fail_log") / "campaign.log";
  spec.timeout = std::chrono::seconds(600);
  const auto r = run_process(spec);
  EXPECT_EQ(r.exit_code, 4) << tail_lines(spec.log, 30);
  const auto s = summary(out);
  std::map<std::string, nlohmann::json> by_job;
  for (const auto& j : s["jobs"]) by_job[j["job"].get<std::string>()] = j;
  ASSERT_EQ(by_job.size(), 2u);
  EXPECT_EQ(by_job["good-000"]["status"], "done");
  EXPECT_EQ(by_job["soft-000"]["status"], "failed");
  EXPECT_FALSE(by_job["soft-000"]["reason"].get<std::string>().empty());
  const std::string log = tail_lines(spec.log, 50);
  EXPECT_NE(log.find("failed soft-000/reference"), std::string::npos) << log;
}

TEST(CampaignRunner, EmitsSlurmArraysWithOneTaskPerJob) {
  const fs::path out = fresh_dir("slurm");
  ProcessSpec spec;
  spec.argv = {DEMBENCH_EXE, "campaign", (fs::path(DEMBENCH_SOURCE_DIR) / "cases/campaigns/paper.toml").string(),
               "--engines", "reference,liggghts", "--ranks", "4", "-o", out.string(), "--emit", "slurm"};
  spec.log = out.string() + ".log";
  ASSERT_EQ(run_process(spec).exit_code, 0) << tail_lines(spec.log);
  std::ifstream runs(out / "slurm/runs.txt");
  int lines = 0, ranked = 0;
  for (std::string l; std::getline(runs, l);) {
    ++lines;
    ranked += l.find("--engine liggghts") != std::string::npos && l.find("--ranks 4") != std::string::npos;
  }
  EXPECT_EQ(lines, 2 * 101);
  EXPECT_EQ(ranked, 101);
  std::stringstream sb;
  sb << std::ifstream(out / "slurm/runs.sbatch").rdbuf();
  EXPECT_NE(sb.str().find("#SBATCH --array=1-202"), std::string::npos) << sb.str();
  EXPECT_TRUE(fs::exists(out / "slurm/submit.sh"));
}

// The automatic extension (docs/design.md §7) end to end: the first attempt
// is still dilating, so the job is run once more with the pre-shear
// lengthened by one production length, keeps the settling attempt's
// observables, and a rerun of the campaign skips the finished job.
TEST(CampaignRunner, ASettlingRunIsExtendedOnceAndResumes) {
  const fs::path out = fresh_dir("settling");
  ProcessSpec spec;
  spec.argv = campaign_argv(kData / "settling_campaign.toml", out);
  spec.log = out.string() + ".log";
  ASSERT_TRUE(run_process(spec).exit_code != 4) << tail_lines(spec.log, 30);
  const fs::path job = out / "jobs/u-000/reference";
  std::ifstream st(job / "status.json");
  const auto status = nlohmann::json::parse(st);
  EXPECT_EQ(status["status"], "done");
  EXPECT_EQ(status["extensions"], 1);
  EXPECT_DOUBLE_EQ(status["preshear_strain"].get<double>(), 1.5);
  EXPECT_NE(status["case_sha256"], status["run_case_sha256"]);
  std::ifstream first(job / "obs_attempt_1.json");
  const auto settling = nlohmann::json::parse(first);
  EXPECT_TRUE(settling["health"]["settling"].get<bool>());
  EXPECT_FALSE(settling["health"]["healthy"].get<bool>());
  ASSERT_TRUE(fs::exists(job / "case_extended_1.toml"));
  std::ifstream last(job / "obs.json");
  EXPECT_FALSE(nlohmann::json::parse(last)["health"]["settling"].get<bool>());
  EXPECT_EQ(summary(out)["jobs"][0]["extensions"], 1);

  ASSERT_TRUE(run_process(spec).exit_code != 4) << tail_lines(spec.log, 30);
  EXPECT_EQ(summary(out)["jobs"][0]["status"], "skipped");
}
