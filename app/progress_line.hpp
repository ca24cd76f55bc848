#pragma once
// Progress of the long commands, on stderr. On a terminal, one live line
// rewritten in place, with an ETA; elsewhere (a log, a pipe, a campaign's
// job log) lines that read well in a file: a line as each stage starts and
// ends, and one every kHeartbeat in between so a long stage shows it is alive
// (the campaign's live display reads a job's last "STAGE t = X / Y s").
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <utility>

#include "dembench/engine.hpp"

namespace dembench::cli {

inline bool is_terminal(std::FILE* out) { return isatty(fileno(out)) != 0; }

// Seconds left at the rate so far; "-" until there is a rate.
inline std::string eta_text(double done, double total, double wall_seconds) {
  if (!(total > done && done > 0.0 && wall_seconds > 0.0)) return "-";
  return fmt::format("{:.0f} s", (total - done) * wall_seconds / done);
}

// Engine progress (stage, simulated time): `prepare`, `run`, `bench`.
class ProgressLine {
 public:
  static constexpr std::chrono::seconds kHeartbeat{30};
  explicit ProgressLine(std::FILE* out = stderr) : ProgressLine(out, is_terminal(out)) {}
  ProgressLine(std::FILE* out, bool live) : out_(out), live_(live) {}
  // A run that throws leaves the live line ended, so the error starts a line.
  ~ProgressLine() {
    if (live_ && !stage_.empty()) std::fputc('\n', out_);
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void operator()(const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.stage != stage_) {
      end_stage(now);
      stage_ = p.stage;
      t0_ = last_line_ = now;
      sim0_ = p.sim_time;
      if (!live_ && stage_ != "done") line(p, "started");
    }
    last_ = p;
    if (live_) {
      const double wall = std::chrono::duration<double>(now - t0_).count();
      fmt::print(out_, "\r{:<12} t = {:.4g} / {:.4g} s   {:.3g} steps/s   ETA {}      ", p.stage,
                 p.sim_time, p.sim_time_end, p.steps_per_second,
                 eta_text(p.sim_time - sim0_, p.sim_time_end - sim0_, wall));
      std::fflush(out_);
    } else if (now - last_line_ >= kHeartbeat && stage_ != "done") {
      last_line_ = now;
      line(p, fmt::format("{:.3g} steps/s", p.steps_per_second));
    }
  }

  void finish() {
    end_stage(std::chrono::steady_clock::now());
    stage_.clear();
  }

 private:
  void line(const Progress& p, const std::string& note) {
    fmt::print(out_, "{:<12} t = {:.4g} / {:.4g} s   {}\n", p.stage, p.sim_time, p.sim_time_end, note);
    std::fflush(out_);
  }
  void end_stage(std::chrono::steady_clock::time_point now) {
    if (stage_.empty()) return;
    if (live_) {
      std::fputc('\n', out_);
    } else if (stage_ != "done") {
      line(last_, fmt::format("done in {:.1f} s", std::chrono::duration<double>(now - t0_).count()));
    }
  }

  std::FILE* out_;
  bool live_;
  std::string stage_;
  Progress last_;
  std::chrono::steady_clock::time_point t0_, last_line_;
  double sim0_ = 0.0;
};

// Progress over a known number of runs (`verify`, `bench`): on a terminal a
// live "[k/N] what ... ETA" line, elsewhere one line per finished run.
class RunCounter {
 public:
  explicit RunCounter(std::string command, std::FILE* out = stderr)
      : RunCounter(std::move(command), out, is_terminal(out)) {}
  RunCounter(std::string command, std::FILE* out, bool live)
      : command_(std::move(command)), out_(out), live_(live), t0_(std::chrono::steady_clock::now()) {}
  ~RunCounter() { finish(); }
  RunCounter(const RunCounter&) = delete;
  RunCounter& operator=(const RunCounter&) = delete;

  void set_total(std::size_t total) { total_ = total; }
  void start(const std::string& what) {
    if (live_) draw(fmt::format("running {}", what));
  }
  void done(const std::string& result) {
    ++done_;
    if (live_) draw(result);
    else fmt::print(out_, "{}: [{}/{}] {}\n", command_, done_, total_, result);
    std::fflush(out_);
  }
  void finish() {
    if (live_ && drawn_) std::fputc('\n', out_);
    drawn_ = false;
  }

 private:
  void draw(const std::string& what) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const std::string text = fmt::format("{}: [{}/{}] {}   ETA {}", command_, done_, total_, what,
                                         eta_text(static_cast<double>(done_), static_cast<double>(total_), wall));
    fmt::print(out_, "\r{:<110.110}", text);
    std::fflush(out_);
    drawn_ = true;
  }

  std::string command_;
  std::FILE* out_;
  bool live_;
  std::chrono::steady_clock::time_point t0_;
  std::size_t total_ = 0, done_ = 0;
  bool drawn_ = false;
};

}  // namespace dembench::cli
