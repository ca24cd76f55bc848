#pragma once
// A one-line progress display (stage, simulated time, rate, ETA) on stderr,
// rewritten in place; used by `prepare` and `run`.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "dembench/engine.hpp"

namespace dembench::cli {

class ProgressLine {
 public:
  void operator()(const Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.stage != stage_) {
      if (!stage_.empty()) std::fputc('\n', stderr);
      stage_ = p.stage;
      t0_ = now;
      sim0_ = p.sim_time;
    }
    const double wall = std::chrono::duration<double>(now - t0_).count();
    std::string eta = "-";
    if (p.sim_time_end > 0.0 && p.sim_time > sim0_ && wall > 0.0) {
      const double rate = (p.sim_time - sim0_) / wall;  // simulated s per wall s
      eta = fmt::format("{:.0f} s", (p.sim_time_end - p.sim_time) / rate);
    }
    fmt::print(stderr, "\r{:<12} t = {:.4g} / {:.4g} s   {:.3g} steps/s   ETA {}      ", p.stage,
               p.sim_time, p.sim_time_end, p.steps_per_second, eta);
    std::fflush(stderr);
  }
  void finish() {
    if (!stage_.empty()) std::fputc('\n', stderr);
    stage_.clear();
  }

 private:
  std::string stage_;
  std::chrono::steady_clock::time_point t0_;
  double sim0_ = 0.0;
};

}  // namespace dembench::cli
