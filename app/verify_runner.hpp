#pragma once
// Runs the Chung & Ooi suite (dembench/verification/suite.hpp) on engines
// from the registry: `dembench verify` and the engine tests use it.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dembench/verification/suite.hpp"

namespace dembench::verification {

struct RunSettings {
  std::filesystem::path out_dir;
  int timeout_seconds = 120;
  std::vector<int> only_tests;  // empty: all
  std::string law;              // [contact] law of every job; empty: each engine's own
  // Each may be empty: the number of runs once known, then for each run a
  // line as it starts and one with its result.
  std::function<void(std::size_t runs)> planned;
  std::function<void(const std::string&)> starting;
  std::function<void(const std::string&)> progress;
  // --verbose: given each run's engine log once the run ends.
  std::function<void(const std::filesystem::path&)> engine_log;
};

// Runs every job of every test on every engine (in that order) and judges
// them. Throws EngineError when an engine fails to run.
SuiteResult run_suite(const Suite& suite, const std::vector<std::string>& engines, const RunSettings& settings);

}  // namespace dembench::verification
