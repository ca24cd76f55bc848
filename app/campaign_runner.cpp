#include "campaign_runner.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <thread>

#include "campaign_job.hpp"
#include "campaign_layout.hpp"
#include "engine_list.hpp"
#include "job_log.hpp"
#include "dembench/validation/observables.hpp"
#include "dembench/campaign.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/subprocess.hpp"
#include "dembench/validation/report.hpp"

namespace dembench::cli {

namespace fs = std::filesystem;

namespace {

// One unit of work; `run` returns the failure reason, empty on success.
struct Task {
  std::string label;            // "job/engine" or "state <key>"
  fs::path log;                 // where its progress lines appear
  std::function<std::string()> run;
  std::string job, engine;      // empty for state preparation
};

// A lock file: two campaigns writing one folder would redo each other's jobs.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) {
    fs::create_directories(dir);
    const auto path = dir / ".lock";
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
    if (fd_ < 0 || flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw Error(fmt::format("Another campaign is running in {} (it holds {}); wait for it or "
                              "choose another output folder.", dir.string(), path.string()));
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// Runs tasks on `workers` threads, redrawing one status line meanwhile.
class Pool {
 public:
  Pool(std::vector<Task> tasks, int workers, std::string phase)
      : tasks_(std::move(tasks)), workers_(std::max(1, workers)), phase_(std::move(phase)) {}

  // Returns the failure reason per task label (empty string: success).
  std::map<std::string, std::string> run() {
    std::map<std::string, std::string> results;
    if (tasks_.empty()) return results;
    start_ = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    for (int w = 0; w < workers_; ++w)
      threads.emplace_back([&] {
        for (;;) {
          Task t;
          {
            std::lock_guard lock(mutex_);
            if (next_ >= tasks_.size()) return;
            t = tasks_[next_++];
            running_[t.label] = t.log;
          }
          std::string reason;
          try {
            reason = t.run();
          } catch (const std::exception& e) {
            reason = e.what();
          }
          std::lock_guard lock(mutex_);
          running_.erase(t.label);
          results[t.label] = reason;
          (reason.empty() ? done_ : failed_)++;
          if (!reason.empty()) fmt::print(stderr, "\n{} failed: {}\n", t.label, reason);
          cv_.notify_all();
        }
      });
    const bool tty = isatty(STDERR_FILENO) != 0;
    std::unique_lock lock(mutex_);
    auto last_line = std::chrono::steady_clock::now() - std::chrono::hours(1);
    while (done_ + failed_ < tasks_.size()) {
      cv_.wait_for(lock, std::chrono::seconds(1));
      const auto now = std::chrono::steady_clock::now();
      if (!tty && now - last_line < std::chrono::seconds(15) && done_ + failed_ < tasks_.size()) continue;
      last_line = now;
      draw(tty);
    }
    lock.unlock();
    for (auto& th : threads) th.join();
    fmt::print(stderr, "\n");
    return results;
  }

 private:
  void draw(bool tty) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t finished = done_ + failed_;
    const double rate = wall > 0 ? static_cast<double>(finished) / wall : 0.0;  // tasks per s
    const std::string eta = rate > 0 ? fmt::format("{:.0f} s", static_cast<double>(tasks_.size() - finished) / rate) : "-";
    std::string running;
    for (const auto& [label, log] : running_) running += fmt::format(" [{}: {}]", label, progress_of(log));
    const std::string line = fmt::format("{}: {}/{} done, {} failed, {} running, {:.2f} jobs/min, ETA {}{}",
                                         phase_, done_, tasks_.size(), failed_, running_.size(),
                                         rate * 60.0, eta, running);
    if (tty) fmt::print(stderr, "\r{:<160.160}", line);
    else fmt::print(stderr, "{}\n", line);
    std::fflush(stderr);
  }

  std::vector<Task> tasks_;
  int workers_;
  std::string phase_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::size_t next_ = 0, done_ = 0, failed_ = 0;
  std::map<std::string, fs::path> running_;
  std::chrono::steady_clock::time_point start_;
};

void check_engines(const std::vector<std::string>& engines) {
  if (engines.empty()) throw Error("No engine selected: give --engines, e.g. --engines reference,liggghts,yade.");
  for (const auto& name : engines) {
    const auto a = make_engine(name)->probe();
    if (!a.found) throw EngineError(fmt::format("Engine '{}' cannot run this campaign: {}", name, a.reason));
    if (!a.runnable) throw EngineError(fmt::format("Engine '{}' is found but its adapter cannot run cases in this build.", name));
  }
}

std::string summary_markdown(const Campaign& camp, const std::vector<JobRecord>& records,
                             const std::vector<std::string>& engines) {
  std::map<std::string, std::map<std::string, const JobRecord*>> table;
  for (const auto& r : records) table[r.job][r.engine] = &r;
  std::string md = fmt::format("# Campaign {}\n\n| job |", camp.name);
  for (const auto& e : engines) md += fmt::format(" {} |", e);
  md += "\n|---|";
  for (std::size_t i = 0; i < engines.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& job : camp.jobs) {
    md += fmt::format("| {} |", job.name);
    for (const auto& e : engines) {
      const JobRecord* r = table[job.name][e];
      if (r == nullptr) {
        md += " - |";
        continue;
      }
      const std::string ext = r->extensions > 0 ? fmt::format(", pre-shear extended {}x", r->extensions) : "";
      md += fmt::format(" {} ({:.0f} s{}) |", r->status, r->wall_seconds, ext);
    }
    md += "\n";
  }
  bool any = false;
  for (const auto& r : records)
    if (r.status == "failed") {
      if (!any) md += "\n## Failures\n\n";
      any = true;
      md += fmt::format("- {}/{}: {}\n", r.job, r.engine, r.reason);
    }
  return md;
}

}  // namespace

namespace {

// Each job's case file, and the shared state each job starts from: one per
// distinct state-defining case. Returns job -> state key, filling `states`
// with key -> state case text.
std::map<std::string, std::string> write_job_cases(const Campaign& camp, const CampaignLayout& layout,
                                                   std::map<std::string, std::string>& states) {
  std::map<std::string, std::string> job_state;
  for (const auto& job : camp.jobs) {
    const fs::path case_file = layout.job_case(job.name);
    if (!fs::exists(case_file) || read_file(case_file) != job.spec.source_text)
      write_text_file_atomically(case_file, job.spec.source_text);
    const std::string text = state_case_text(job);
    const std::string key = state_key(text);
    states[key] = text;
    job_state[job.name] = key;
  }
  return job_state;
}

// Prepares every missing state; returns key -> failure reason.
std::map<std::string, std::string> prepare_states(const std::map<std::string, std::string>& states,
                                                  const CampaignLayout& layout, const CampaignOptions& o) {
  std::vector<Task> prepare;
  const std::string exe = o.executable.string();
  for (const auto& [key, text] : states) {
    const fs::path dir = layout.state_dir(key);
    if (fs::exists(dir / "state.h5")) continue;
    write_text_file_atomically(dir / "case.toml", text);
    Task t;
    t.label = "state " + key;
    t.log = dir / "prepare.log";
    t.run = [exe, dir, o] {
      fs::remove(dir / "prepare.log");
      ProcessSpec spec;
      spec.argv = {exe, "prepare", (dir / "case.toml").string(), "-o", (dir / "state.h5").string(),
                   "--threads", std::to_string(o.threads)};
      spec.log = dir / "prepare.log";
      spec.timeout = std::chrono::seconds(o.timeout_seconds);
      const auto r = run_process(spec);
      if (r.exit_code == 0 && !r.timed_out && !r.signalled) return std::string();
      return fmt::format("preparing the state {}: {}", describe_exit(r, o.timeout_seconds),
                         last_error_line(spec.log));
    };
    prepare.push_back(std::move(t));
  }
  std::map<std::string, std::string> failure;
  for (const auto& [label, reason] : Pool(std::move(prepare), o.parallel_jobs, "states").run())
    if (!reason.empty()) failure[label.substr(6)] = reason;
  return failure;
}

JobRecord record_of(const std::string& job, const std::string& engine, const JobStatus& s) {
  return {job, engine, s.status, s.reason, s.wall_seconds, s.extensions};
}

// Runs every (job, engine) pair not complete from an earlier run.
std::vector<JobRecord> run_jobs(const Campaign& camp, const CampaignLayout& layout,
                                const std::map<std::string, std::string>& job_state,
                                const std::map<std::string, std::string>& state_failure,
                                const CampaignOptions& o) {
  std::vector<JobRecord> records;
  std::vector<Task> runs;
  std::mutex records_mutex;
  for (const auto& job : camp.jobs)
    for (const auto& engine : o.engines) {
      if (!job.runs_on(engine)) continue;  // outside the sweep's declared subset
      const JobPaths p = layout.job(job.name, engine);
      const std::string sha = job.spec.sha256();
      const std::string& key = job_state.at(job.name);
      if (is_complete(p, sha)) {
        records.push_back({job.name, engine, "skipped", "complete from an earlier run", 0.0, 0});
      } else if (!o.run) {
        records.push_back({job.name, engine, "missing", "not run (--no-run)", 0.0, 0});
      } else if (const auto f = state_failure.find(key); f != state_failure.end()) {
        const JobStatus s{"failed", sha, sha, f->second, 0.0, 0, 0.0};
        write_status(p, s);
        records.push_back(record_of(job.name, engine, s));
      } else {
        JobRun run{o.executable, layout.job_case(job.name), layout.state_dir(key) / "state.h5", p,
                   engine, o.threads, engine_capabilities(engine).ranks_for(o.ranks), o.timeout_seconds};
        Task t;
        t.label = job.name + "/" + engine;
        t.log = p.log;
        t.job = job.name;
        t.engine = engine;
        t.run = [run, name = job.name, &records, &records_mutex] {
          const JobStatus s = run_job(run);
          write_status(run.paths, s);
          std::lock_guard lock(records_mutex);
          records.push_back(record_of(name, run.engine, s));
          return s.reason;
        };
        runs.push_back(std::move(t));
      }
    }
  Pool(std::move(runs), o.parallel_jobs, "jobs").run();
  std::sort(records.begin(), records.end(), [](const JobRecord& a, const JobRecord& b) {
    return std::tie(a.job, a.engine) < std::tie(b.job, b.engine);
  });
  return records;
}

void write_summary(const Campaign& camp, const CampaignOptions& o, CampaignSummary& s) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : s.records) {
    if (r.status == "failed") ++s.failed;
    j.push_back({{"job", r.job}, {"engine", r.engine}, {"status", r.status}, {"reason", r.reason},
                 {"wall_seconds", r.wall_seconds}, {"extensions", r.extensions}});
  }
  write_text_file_atomically(o.out / "summary.json",
                        nlohmann::json{{"campaign", camp.name}, {"jobs", j}}.dump(2) + "\n");
  write_text_file_atomically(o.out / "summary.md", summary_markdown(camp, s.records, o.engines));
}

}  // namespace

CampaignSummary run_campaign(const CampaignOptions& o) {
  const Campaign camp = load_campaign(o.file);
  check_engines(o.engines);
  // A sweep's declared subset must name registered engines: a typo there
  // would silently drop its jobs.
  for (const auto& job : camp.jobs)
    for (const auto& name : job.engines) (void)make_engine(name);
  FolderLock folder_lock(o.out);
  const CampaignLayout layout{o.out};
  write_text_file_atomically(o.out / "campaign.toml", read_file(o.file));

  std::map<std::string, std::string> states;
  const auto job_state = write_job_cases(camp, layout, states);
  const auto state_failure = o.run ? prepare_states(states, layout, o) : std::map<std::string, std::string>{};
  CampaignSummary s;
  s.records = run_jobs(camp, layout, job_state, state_failure, o);
  write_summary(camp, o, s);

  if (!validation::find_observables(o.out).empty()) {
    validation::ReportOptions ro;
    ro.dir = o.out;
    ro.html = o.out / "report.html";
    ro.figures = o.figures;
    ro.reference_engine = reference_engine_name();
    ro.own_laws = own_contact_laws();
    const auto outcome = validation::write_report(ro);
    s.claims_failed = outcome.claims_failed();
    s.report = outcome.html;
  }
  return s;
}

}  // namespace dembench::cli
