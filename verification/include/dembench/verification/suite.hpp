#pragma once
// The Chung & Ooi (2011) test suite as data (criteria.toml): its tests, the
// case files of each, and the criteria with their tolerances and sources;
// judging measured results. Running it on engines is the app's
// (app/verify_runner.hpp).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dembench/case.hpp"
#include "dembench/verification/impact.hpp"

namespace dembench::verification {

struct TestSpec {
  int number = 0;
  std::string title;
  std::vector<std::filesystem::path> files;  // absolute
  std::string sweep;                         // "", "restitution" or "incidence"
};

struct EngineOverride {
  double tolerance = 0;
  std::string note;
};

struct Criterion {
  std::string name;
  std::vector<int> tests;
  std::string quantity;
  std::string error;    // "relative" | "maw"
  std::string applies;  // "all" | "sliding" | "sticking"
  double tolerance = 0;
  std::string source;
  std::map<std::string, EngineOverride> engine;
  [[nodiscard]] double tolerance_for(const std::string& engine_name) const;
  [[nodiscard]] std::string note_for(const std::string& engine_name) const;
};

// Points at or above this sliding_ratio are judged by gross-sliding theory:
// margin over 1 because tangential compliance delays the end of sticking.
inline constexpr double kSlidingMargin = 1.3;

struct Suite {
  std::filesystem::path file;
  std::vector<TestSpec> tests;
  std::vector<Criterion> criteria;
};

// Throws CaseError naming the file and key on any problem.
Suite load_suite(const std::filesystem::path& criteria_file, const std::filesystem::path& project_root);

struct Job {
  int test = 0;
  std::string name;  // unique within the test
  Case spec;
};
std::vector<Job> expand_jobs(const TestSpec& test);  // cases and campaign jobs

struct JobResult {
  std::string engine;
  int test = 0;
  std::string job;
  std::string case_name;
  ImpactTheory theory;
  ImpactMeasurement measured;
  std::filesystem::path trajectory;
  double wall_seconds = 0;
};

struct CheckRow {
  std::string engine;
  int test = 0;
  std::string job;
  std::string criterion;
  std::string quantity;
  double measured = 0;
  double theory = 0;
  double error = 0;      // as defined by the criterion
  double tolerance = 0;
  bool pass = false;
  std::string note;      // the engine's documented deviation, if any
};

struct SuiteResult {
  std::vector<std::string> engines;
  std::string baseline;  // the engine *_vs_reference criteria compare with (the registry's reference)
  // The [contact] law every job ran with; empty: each engine's own. An
  // engine override of a criterion describes a law, so under a named law the
  // override of that name applies to every engine (docs/contact_laws.md).
  std::string law;
  std::vector<JobResult> jobs;
  std::vector<CheckRow> checks;
  [[nodiscard]] bool all_pass() const;
  [[nodiscard]] const JobResult* find(const std::string& engine, int test, const std::string& job) const;
};

// The criteria applied to results measured (the app's run_suite,
// app/verify_runner.hpp, runs the jobs and calls this).
std::vector<CheckRow> judge(const Suite& suite, const SuiteResult& results);

// JSON of the whole result, written atomically (NAME.partial, then renamed).
void write_results_json(const std::filesystem::path& file, const Suite& suite, const SuiteResult& results);

// Plain-text table: engine, test, job, criterion, measured, theory, error, tolerance, verdict.
std::string format_table(const SuiteResult& results);

}  // namespace dembench::verification

namespace dembench::verification {

// Plots of the sweeps (tests 3-8) with every engine overlaid, drawn by
// plot_verification.py (Debian's python3-matplotlib) from the results JSON.
// Returns the PNG files written; throws Error naming the log when it fails.
std::vector<std::filesystem::path> make_plots(const std::filesystem::path& results_json,
                                              const std::filesystem::path& out_dir,
                                              const std::filesystem::path& project_root);

}  // namespace dembench::verification
