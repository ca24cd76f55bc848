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

#include "campaign_layout.hpp"
#include "dembench/validation/observables.hpp"
#include "dembench/campaign.hpp"
#include "dembench/engine.hpp"
#include "dembench/error.hpp"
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

// The last "t = X / Y s" a job's progress line wrote, for the live display.
std::string progress_of(const fs::path& log) {
  std::error_code ec;
  const auto size = fs::file_size(log, ec);
  if (ec || size == 0) return "starting";
  std::ifstream in(log, std::ios::binary);
  const std::streamoff tail = std::min<std::streamoff>(static_cast<std::streamoff>(size), 400);
  in.seekg(-tail, std::ios::end);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.read(text.data(), tail);
  static const std::regex re(R"(([A-Za-z-]+) +t = ([0-9.eE+-]+) / ([0-9.eE+-]+) s)");
  std::string last;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    last = fmt::format("{} {}/{} s", (*it)[1].str(), (*it)[2].str(), (*it)[3].str());
  return last.empty() ? "running" : last;
}

std::string last_error_line(const fs::path& log) {
  const std::string tail = tail_lines(log, 40);
  // The last dembench line says that the job failed; the engine's own error
  // line (LIGGGHTS "ERROR: ...", a Python "...Error: ...") says why.
  std::string found, cause;
  for (std::size_t start = 0; start < tail.size();) {
    const auto end = std::min(tail.find('\n', start), tail.size());
    const std::string line = tail.substr(start, end - start);
    if (const auto at = line.find("dembench:"); at != std::string::npos)
      found = line.substr(at);
    else if (line.rfind("ERROR", 0) == 0 || line.find("Error:") != std::string::npos)
      cause = line;
    start = end + 1;
  }
  if (!found.empty()) {
    // EngineError's first line ends where its log tail begins.
    const std::string lead = "; its last lines:";
    if (found.size() >= lead.size() && found.compare(found.size() - lead.size(), lead.size(), lead) == 0)
      found.replace(found.size() - lead.size(), lead.size(), ".");
    return cause.empty() || found.find(cause) != std::string::npos ? found : found + " — " + cause;
  }
  if (!cause.empty()) return cause;
  const auto lines = tail_lines(log, 3);
  return lines.empty() ? "no output" : lines;
}

std::string describe_exit(const ProcessResult& r, int timeout) {
  if (r.timed_out) return fmt::format("timed out after {} s", timeout);
  if (r.signalled) return fmt::format("killed by signal {}", r.signal);
  return fmt::format("exit status {}", r.exit_code);
}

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
      md += r == nullptr ? " - |" : fmt::format(" {} ({:.0f} s) |", r->status, r->wall_seconds);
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

CampaignSummary run_campaign(const CampaignOptions& o) {
  const Campaign camp = load_campaign(o.file);
  check_engines(o.engines);
  // A sweep's declared subset must name registered engines: a typo there
  // would silently drop its jobs.
  for (const auto& job : camp.jobs)
    for (const auto& name : job.engines) (void)make_engine(name);
  FolderLock folder_lock(o.out);
  const CampaignLayout layout{o.out};
  validation::write_text_atomically(o.out / "campaign.toml", read_file(o.file));

  // Shared states: one per distinct state-defining case.
  std::map<std::string, std::string> state_text;  // key -> case text
  std::map<std::string, std::string> job_state;   // job -> key
  for (const auto& job : camp.jobs) {
    const fs::path case_file = layout.job_case(job.name);
    if (!fs::exists(case_file) || read_file(case_file) != job.spec.source_text)
      validation::write_text_atomically(case_file, job.spec.source_text);
    const std::string text = state_case_text(job);
    const std::string key = state_key(text);
    state_text[key] = text;
    job_state[job.name] = key;
  }
  const std::string exe = o.executable.string();
  std::map<std::string, std::string> state_failure;
  if (o.run) {
    std::vector<Task> prepare;
    for (const auto& [key, text] : state_text) {
      const fs::path dir = layout.state_dir(key);
      if (fs::exists(dir / "state.h5")) continue;
      validation::write_text_atomically(dir / "case.toml", text);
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
        return fmt::format("preparing the state {}: {}", describe_exit(r, o.timeout_seconds), last_error_line(spec.log));
      };
      prepare.push_back(std::move(t));
    }
    for (const auto& [label, reason] : Pool(std::move(prepare), o.parallel_jobs, "states").run())
      if (!reason.empty()) state_failure[label.substr(6)] = reason;
  }

  std::vector<JobRecord> records;
  std::vector<Task> runs;
  std::mutex records_mutex;
  for (const auto& job : camp.jobs)
    for (const auto& engine : o.engines) {
      if (!job.runs_on(engine)) continue;  // outside the sweep's declared subset
      const JobPaths p = layout.job(job.name, engine);
      const std::string sha = job.spec.sha256();
      if (is_complete(p, sha)) {
        records.push_back({job.name, engine, "skipped", "complete from an earlier run", 0.0});
        continue;
      }
      const std::string key = job_state[job.name];
      if (!o.run) {
        records.push_back({job.name, engine, "missing", "not run (--no-run)", 0.0});
        continue;
      }
      if (state_failure.count(key) != 0) {
        records.push_back({job.name, engine, "failed", state_failure[key], 0.0});
        write_status(p, "failed", sha, state_failure[key], 0.0);
        continue;
      }
      Task t;
      t.label = job.name + "/" + engine;
      t.log = p.log;
      t.job = job.name;
      t.engine = engine;
      const fs::path state = layout.state_dir(key) / "state.h5";
      const fs::path case_file = layout.job_case(job.name);
      t.run = [=, &records, &records_mutex] {
        // Redo from scratch: nothing of an interrupted attempt is reused.
        for (const auto& f : {p.trajectory, p.observables, p.status, p.log}) fs::remove(f);
        fs::remove(fs::path(p.trajectory.string() + ".partial"));
        fs::remove_all(p.work);
        fs::create_directories(p.dir);
        const auto start = std::chrono::steady_clock::now();
        ProcessSpec spec;
        spec.argv = {exe, "run", case_file.string(), "--engine", engine, "--state", state.string(),
                     "-o", p.trajectory.string(), "--work-dir", p.work.string(),
                     "--threads", std::to_string(o.threads), "--timeout", std::to_string(o.timeout_seconds)};
        if (engine == "liggghts" && o.ranks > 1) {
          spec.argv.push_back("--ranks");
          spec.argv.push_back(std::to_string(o.ranks));
        }
        spec.log = p.log;
        spec.timeout = std::chrono::seconds(o.timeout_seconds + 60);
        std::string reason;
        try {
          auto r = run_process(spec);
          if (r.exit_code != 0 || r.timed_out || r.signalled) {
            reason = fmt::format("{}: {}", describe_exit(r, o.timeout_seconds), last_error_line(p.log));
          } else {
            ProcessSpec ex;
            ex.argv = {exe, "extract", p.trajectory.string(), "-o", p.observables.string()};
            ex.log = p.log;
            ex.timeout = std::chrono::seconds(600);
            r = run_process(ex);
            if (r.exit_code != 0 || r.timed_out || r.signalled)
              reason = fmt::format("extraction {}: {}", describe_exit(r, 600), last_error_line(p.log));
          }
        } catch (const std::exception& e) {
          reason = e.what();
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        write_status(p, reason.empty() ? "done" : "failed", sha, reason, wall);
        std::lock_guard lock(records_mutex);
        records.push_back({job.name, engine, reason.empty() ? "done" : "failed", reason, wall});
        return reason;
      };
      runs.push_back(std::move(t));
    }
  Pool(std::move(runs), o.parallel_jobs, "jobs").run();

  CampaignSummary s;
  std::sort(records.begin(), records.end(), [](const JobRecord& a, const JobRecord& b) {
    return std::tie(a.job, a.engine) < std::tie(b.job, b.engine);
  });
  s.records = records;
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : records) {
    if (r.status == "failed") ++s.failed;
    j.push_back({{"job", r.job}, {"engine", r.engine}, {"status", r.status}, {"reason", r.reason},
                 {"wall_seconds", r.wall_seconds}});
  }
  validation::write_text_atomically(o.out / "summary.json",
                        nlohmann::json{{"campaign", camp.name}, {"jobs", j}}.dump(2) + "\n");
  validation::write_text_atomically(o.out / "summary.md", summary_markdown(camp, records, o.engines));

  if (!validation::find_observables(o.out).empty()) {
    validation::ReportOptions ro;
    ro.dir = o.out;
    ro.html = o.out / "report.html";
    ro.figures = o.figures;
    const auto outcome = validation::write_report(ro);
    s.claims_failed = outcome.claims_failed();
    s.report = outcome.html;
  }
  return s;
}

}  // namespace dembench::cli
