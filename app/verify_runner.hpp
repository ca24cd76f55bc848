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
  std::function<void(const std::string&)> progress;  // one line per run; may be empty
};

// Runs every job of every test on every engine (in that order) and judges
// them. Throws EngineError when an engine fails to run.
SuiteResult run_suite(const Suite& suite, const std::vector<std::string>& engines, const RunSettings& settings);

}  // namespace dembench::verification
